# The Python bindings' tests: `pip install` of this source tree into a scratch folder (with the
# nanobind and scikit-build-core of ORBGPU_PYTHON_ENV, no build isolation, a host-only build so
# CI compiles no CUDA twice), then pytest on python/tests. Registered by the top-level
# CMakeLists.txt only when ORBGPU_PYTHON_ENV names an existing environment.
set(ORBGPU_PYTHON_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(ORBGPU_PYTHON_EXTRACT "")
if(TARGET orbgpu-extract)
  set(ORBGPU_PYTHON_EXTRACT $<TARGET_FILE:orbgpu-extract>)
endif()
add_test(NAME PythonBindings
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${ORBGPU_PYTHON_ENV}/bin/python
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSCRATCH=${ORBGPU_PYTHON_SCRATCH}
          -DEXTRACT=${ORBGPU_PYTHON_EXTRACT} -DIMAGE_DIR=${ORBGPU_TEST_IMAGE_DIR}
          -DGOLDEN_DIR=${PROJECT_BINARY_DIR}/tests/golden
          -DGOLDEN_STEREO_DIR=${PROJECT_BINARY_DIR}/tests/golden-stereo
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.cmake)
set_tests_properties(PythonBindings PROPERTIES TIMEOUT 1200 LABELS python)
