# orbgpu-evaluate: a Python 3 program (standard library; numpy and matplotlib add the error-coloured
# top view) that drives orbgpu-synth, orbgpu-slam and orbgpu-eval over a suite of sequences.
# The build tree gets the installed layout: bin/orbgpu-evaluate, share/orbgpu/evaluate/{orbgpu_evaluate,suites}.
set(ORBGPU_EVALUATE_MODULES __init__.py cli.py figures.py interpreter.py machine.py report.py results.py runs.py
    scheduler.py suite.py tools.py)
set(ORBGPU_EVALUATE_SUITES synthetic-euroc synthetic-kitti euroc tumvi kitti)
set(evaluate_share ${PROJECT_BINARY_DIR}/share/orbgpu/evaluate)
set(copied)
foreach(module ${ORBGPU_EVALUATE_MODULES})
  list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/orbgpu_evaluate/${module})
  list(APPEND copied ${evaluate_share}/orbgpu_evaluate/${module})
endforeach()
foreach(suite ${ORBGPU_EVALUATE_SUITES})
  list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/suites/${suite}.suite)
  list(APPEND copied ${evaluate_share}/suites/${suite}.suite)
endforeach()
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/bin/orbgpu-evaluate ${copied}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/bin ${evaluate_share}/orbgpu_evaluate ${evaluate_share}/suites
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/orbgpu-evaluate ${PROJECT_BINARY_DIR}/bin/orbgpu-evaluate
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/orbgpu_evaluate ${evaluate_share}/orbgpu_evaluate
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/suites ${evaluate_share}/suites
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/orbgpu-evaluate ${sources}
  COMMENT "orbgpu-evaluate into bin/ and share/orbgpu/evaluate/")
add_custom_target(orbgpu-evaluate ALL DEPENDS ${PROJECT_BINARY_DIR}/bin/orbgpu-evaluate ${copied})
# The project's Python environment (scripts/setup.sh builds it with numpy and matplotlib): the
# launcher runs under it, so the error-coloured top views are drawn (orbgpu_evaluate/interpreter.py).
set(evaluate_python_record ${evaluate_share}/python)
if(ORBGPU_PYTHON_ENV)
  file(WRITE ${evaluate_python_record} "${ORBGPU_PYTHON_ENV}/bin/python\n")
else()
  file(REMOVE ${evaluate_python_record})
endif()

if(ORBGPU_INSTALL)
  include(GNUInstallDirs)
  install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/orbgpu-evaluate DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/orbgpu_evaluate ${CMAKE_CURRENT_SOURCE_DIR}/suites
          DESTINATION ${CMAKE_INSTALL_DATADIR}/orbgpu/evaluate COMPONENT tools
          PATTERN "__pycache__" EXCLUDE)
  if(ORBGPU_PYTHON_ENV)
    install(FILES ${evaluate_python_record} DESTINATION ${CMAKE_INSTALL_DATADIR}/orbgpu/evaluate COMPONENT tools)
  endif()
endif()
