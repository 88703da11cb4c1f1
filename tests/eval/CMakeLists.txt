# Tests of the trajectory evaluator (orbgpu_eval), of orbgpu-eval and of its agreement with evo.
if(NOT DEFINED ORBGPU_SOURCE_DIR)
  get_filename_component(ORBGPU_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()
if(NOT TARGET orbgpu-eval)  # the tools may be disabled in this build
  add_subdirectory(${ORBGPU_SOURCE_DIR}/tools/eval ${CMAKE_CURRENT_BINARY_DIR}/eval_tool)
endif()
if(ORBGPU_BUILD_SYNTH AND NOT TARGET orbgpu_synth_lib)
  add_subdirectory(${ORBGPU_SOURCE_DIR}/tools/synth ${CMAKE_CURRENT_BINARY_DIR}/synth_tool)
endif()
find_package(nlohmann_json CONFIG REQUIRED)
include(GoogleTest)

add_executable(orbgpu_eval_tests
  alignment_test.cpp
  bad_input_test.cpp
  cli_test.cpp
  estimate_labels_test.cpp
  kitti_error_test.cpp
  metrics_test.cpp
  trajectory_io_test.cpp)
# The label function of orbgpu-eval, tested on its own (estimate_labels_test.cpp).
target_sources(orbgpu_eval_tests PRIVATE ${ORBGPU_SOURCE_DIR}/tools/eval/estimate_labels.cpp)
target_link_libraries(orbgpu_eval_tests PRIVATE orbgpu_eval nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(orbgpu_eval_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${ORBGPU_SOURCE_DIR}/tools)
target_compile_definitions(orbgpu_eval_tests PRIVATE ORBGPU_EVAL_EXE="$<TARGET_FILE:orbgpu-eval>")
add_dependencies(orbgpu_eval_tests orbgpu-eval)
if(TARGET orbgpu-synth)
  target_compile_definitions(orbgpu_eval_tests PRIVATE ORBGPU_SYNTH_EXE="$<TARGET_FILE:orbgpu-synth>")
  add_dependencies(orbgpu_eval_tests orbgpu-synth)
endif()
if(ORBGPU_IMAGE_CODECS)
  target_compile_definitions(orbgpu_eval_tests PRIVATE ORBGPU_EVAL_PNG=1)  # --out-dir writes plots
endif()
target_compile_options(orbgpu_eval_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(orbgpu_eval_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS eval)

# ATE and RPE equal to evo's on the same files (evo from PyPI, in scripts/python-env.sh's venv).
if(ORBGPU_PYTHON_ENV AND EXISTS ${ORBGPU_PYTHON_ENV}/bin/python)
  add_test(NAME eval.matches_evo
           COMMAND ${ORBGPU_PYTHON_ENV}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_evo.py
                   $<TARGET_FILE:orbgpu-eval> ${CMAKE_CURRENT_BINARY_DIR}/evo_comparison)
  set_tests_properties(eval.matches_evo PROPERTIES TIMEOUT 300 LABELS "eval;python")
endif()
