# orbgpu-evaluate (a Python 3 program): suite files, the KITTI ground-truth conversion, resuming,
# the report against orbgpu-eval, and the --quick suite end to end (what CI runs: under 3 minutes).
# The project's Python environment is used where there is one (numpy: the error-coloured figure is
# checked too), else the system's python3.
if(NOT TARGET orbgpu-evaluate OR NOT TARGET orbgpu-synth OR NOT TARGET orbgpu-slam OR NOT TARGET orbgpu-eval)
  return()
endif()
if(ORBGPU_PYTHON_ENV AND EXISTS ${ORBGPU_PYTHON_ENV}/bin/python)
  set(evaluate_python ${ORBGPU_PYTHON_ENV}/bin/python)
else()
  find_package(Python3 COMPONENTS Interpreter)
  if(NOT Python3_Interpreter_FOUND)
    message(STATUS "orbgpu-evaluate tests: no python3, not registered")
    return()
  endif()
  set(evaluate_python ${Python3_EXECUTABLE})
endif()
foreach(case suite_parsing kitti_ground_truth kitti_target stage_samples resume report_matches_eval jobs quick
             python_choice)
  add_test(NAME evaluate.${case}
           COMMAND ${evaluate_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_evaluate.py ${case}
                   ${PROJECT_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(evaluate.${case} PROPERTIES TIMEOUT 300 LABELS "evaluate;tools")
endforeach()
