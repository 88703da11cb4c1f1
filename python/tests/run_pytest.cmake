# pip-installs orbgpu from SOURCE_DIR into SCRATCH/site and runs pytest on its tests there.
# Run with -DPYTHON= -DSOURCE_DIR= -DSCRATCH= [-DEXTRACT=] [-DIMAGE_DIR=] [-DGOLDEN_DIR=]
# [-DGOLDEN_STEREO_DIR=].
cmake_minimum_required(VERSION 3.24)
file(REMOVE_RECURSE ${SCRATCH}/site)
file(MAKE_DIRECTORY ${SCRATCH})
string(TIMESTAMP start "%s")
# build-dir keeps the CMake build between runs (rebuilds are incremental).
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env CMAKE_BUILD_PARALLEL_LEVEL=2
          ${PYTHON} -m pip install --quiet --no-build-isolation --no-deps --no-cache-dir
          --target ${SCRATCH}/site -Cbuild-dir=${SCRATCH}/build
          -Ccmake.define.ORBGPU_ENABLE_CUDA=OFF ${SOURCE_DIR}
  RESULT_VARIABLE rc)
string(TIMESTAMP built "%s")
math(EXPR seconds "${built} - ${start}")
message(STATUS "pip install: ${seconds} s")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pip install of ${SOURCE_DIR} failed (${rc})")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${SCRATCH}/site PYTHONDONTWRITEBYTECODE=1
          ORBGPU_EXTRACT=${EXTRACT} ORBGPU_TEST_IMAGE_DIR=${IMAGE_DIR} ORBGPU_GOLDEN_DIR=${GOLDEN_DIR}
          ORBGPU_GOLDEN_STEREO_DIR=${GOLDEN_STEREO_DIR}
          ${PYTHON} -m pytest -q -p no:cacheprovider --rootdir ${SOURCE_DIR}/python/tests
          ${SOURCE_DIR}/python/tests
  WORKING_DIRECTORY ${SCRATCH}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pytest failed (${rc})")
endif()
