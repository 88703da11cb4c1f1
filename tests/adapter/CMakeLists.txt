# Tests of the ORB-SLAM3 adapter (adapters/orbslam3), used the way ORB-SLAM3's Frame uses it.

# ORB-SLAM3 compiles its sources as C++11: the Frame stand-in proves the header is enough there.
add_library(orbgpu_orbslam3_frame_like OBJECT frame_like.cc)
set_target_properties(orbgpu_orbslam3_frame_like PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_compile_options(orbgpu_orbslam3_frame_like PRIVATE -Wall -Wextra -pedantic)
target_link_libraries(orbgpu_orbslam3_frame_like PUBLIC orbgpu_orbslam3)
find_package(Threads REQUIRED)

add_executable(orbgpu_orbslam3_tests
  register_decoder.cpp
  test_backend_choice.cpp
  test_interface.cpp
  test_mono_golden.cpp
  test_pyramid.cpp
  test_small_frames.cpp
  test_stereo_golden.cpp
  test_stereo_matches.cpp)
target_include_directories(orbgpu_orbslam3_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orbgpu_orbslam3_tests PRIVATE orbgpu_orbslam3_frame_like orbgpu_orbslam3
  orbgpu_test_support opencv_imgcodecs GTest::gtest_main Threads::Threads)
gtest_discover_tests(orbgpu_orbslam3_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

# The same tests without opencv_imgcodecs, whose library closure is too large to carry to a GPU
# machine: they read the images as PGM from ORBGPU_TEST_IMAGE_DIR (see scripts/gpu-run.sh).
# CTest runs the imgcodecs build above; this one exists for the GPU run.
add_executable(orbgpu_orbslam3_device_tests EXCLUDE_FROM_ALL
  test_backend_choice.cpp
  test_interface.cpp
  test_mono_golden.cpp
  test_pyramid.cpp
  test_small_frames.cpp
  test_stereo_golden.cpp
  test_stereo_matches.cpp)
target_include_directories(orbgpu_orbslam3_device_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orbgpu_orbslam3_device_tests PRIVATE orbgpu_orbslam3_frame_like
  orbgpu_orbslam3 orbgpu_test_support GTest::gtest_main Threads::Threads)
set_target_properties(orbgpu_orbslam3_device_tests PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The exported package, installed and used the way the README tells ORB-SLAM3 to use it.
add_test(NAME AdapterInstalledPackage
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/installed_package
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_package.cmake)
set_tests_properties(AdapterInstalledPackage PROPERTIES TIMEOUT 600)
