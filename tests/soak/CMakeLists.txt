# orbgpu_soak: the long run of docs/reliability.md (10,000 frames by default; the lead runs it on
# the GPU machine). CTest runs a short version and checks that the growth check can fail.
find_package(CLI11 CONFIG REQUIRED)
set(ORBGPU_SOAK_SOURCES soak.cpp memory_probe.cpp)
if(NOT ORBGPU_WITH_CUDA)
  # With CUDA, orbgpu itself has device_memory_use() (src/cuda/device_memory.cpp).
  list(APPEND ORBGPU_SOAK_SOURCES ${PROJECT_SOURCE_DIR}/src/common/no_cuda_device_memory.cpp)
endif()
add_executable(orbgpu_soak ${ORBGPU_SOAK_SOURCES})
target_include_directories(orbgpu_soak PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orbgpu_soak PRIVATE orbgpu opencv_imgproc CLI11::CLI11)
set_target_properties(orbgpu_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_test(NAME soak.short_portable
         COMMAND orbgpu_soak --backend portable --frames 300 --width 320 --height 240)
set_tests_properties(soak.short_portable PROPERTIES
  PASS_REGULAR_EXPRESSION "ok: frame 0 gave identical output.*ok: host RSS changed")
# The growth check itself: 512 KiB kept per frame must be reported as growth.
add_test(NAME soak.growth_check_fails_on_a_leak
         COMMAND orbgpu_soak --backend portable --frames 100 --width 160 --height 120
                 --inject-leak-kib 512)
set_tests_properties(soak.growth_check_fails_on_a_leak PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL: host RSS grew by")
set_tests_properties(soak.short_portable soak.growth_check_fails_on_a_leak PROPERTIES
                     TIMEOUT 300 LABELS soak)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  # ASan's quarantine keeps freed memory resident by design (up to 256 MiB), which a flat-RSS
  # check would read as growth; without it freed blocks are reused as in a normal build.
  set_tests_properties(soak.short_portable soak.growth_check_fails_on_a_leak PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=quarantine_size_mb=0:detect_leaks=1:abort_on_error=1")
endif()
