# The threading contract (docs/threading.md): one extractor per thread gives the single-thread
# results byte for byte; the in-use guard (src/common/exclusive_use.hpp) fails clearly.
find_package(Threads REQUIRED)
add_executable(orbgpu_threading_tests test_extractor_per_thread.cpp test_exclusive_use.cpp
               test_shared_extractor.cpp)
target_include_directories(orbgpu_threading_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orbgpu_threading_tests PRIVATE orbgpu opencv_imgproc GTest::gtest_main
                      Threads::Threads)
gtest_discover_tests(orbgpu_threading_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600
                     LABELS threading)
