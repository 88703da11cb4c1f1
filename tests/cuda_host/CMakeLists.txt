# The Cuda backend's kernels run by the host executor (src/cuda/host_kernel_pipeline.hpp): the
# kernels' own logic under CI, without a GPU, against the goldens and the Reference backend.
add_executable(orbgpu_cuda_host_tests
  test_host_executor.cpp
  test_host_kernel_capacity.cpp
  test_host_kernel_goldens.cpp
  test_host_kernel_random.cpp
  test_host_kernel_stereo.cpp)
target_link_libraries(orbgpu_cuda_host_tests PRIVATE orbgpu_test_support opencv_imgcodecs GTest::gtest_main)
target_include_directories(orbgpu_cuda_host_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
gtest_discover_tests(orbgpu_cuda_host_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
