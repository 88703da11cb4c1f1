# GPU tests: built wherever CUDA compiles (CI included), skipped at run time without a device.
# This binary links no image codecs so it can be bundled for the GPU machine; it reads images
# as PGM files from ORBGPU_TEST_IMAGE_DIR (tools/orbgpu-pgm-pack writes them) or, in a build
# that has them, through the decoder registered by test_cuda_images.cpp.
add_executable(orbgpu_cuda_tests
  test_cuda_golden.cpp
  test_cuda_api.cpp
  test_cuda_random.cpp
  test_cuda_stages.cpp
  test_cuda_stereo.cpp
  arith_on_device.cu
  test_arith_on_device.cpp)
target_link_libraries(orbgpu_cuda_tests PRIVATE orbgpu_test_support GTest::gtest_main CUDA::cudart_static)
target_include_directories(orbgpu_cuda_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(orbgpu_cuda_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
gtest_discover_tests(orbgpu_cuda_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
