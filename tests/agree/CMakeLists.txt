# Tests of the agreement figures (orbgpu_agree) and of the orbgpu-agree tool.
if(NOT TARGET orbgpu_agree)  # src/agree
  return()
endif()
include(GoogleTest)

add_executable(orbgpu_agree_tests comparison_test.cpp accumulator_test.cpp stereo_agreement_test.cpp)
target_link_libraries(orbgpu_agree_tests PRIVATE orbgpu_agree GTest::gtest_main)
gtest_discover_tests(orbgpu_agree_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 LABELS agree)

if(TARGET orbgpu-agree AND TARGET orbgpu-extract)
  find_package(nlohmann_json CONFIG REQUIRED)
  add_executable(orbgpu_agree_cli_tests cli_test.cpp)
  target_link_libraries(orbgpu_agree_cli_tests PRIVATE orbgpu opencv_imgcodecs nlohmann_json::nlohmann_json
                        GTest::gtest_main)
  target_compile_definitions(orbgpu_agree_cli_tests PRIVATE
    ORBGPU_AGREE_EXE="$<TARGET_FILE:orbgpu-agree>"
    ORBGPU_EXTRACT_EXE="$<TARGET_FILE:orbgpu-extract>"
    ORBGPU_TEST_IMAGE_DIR="${ORBGPU_TEST_IMAGE_DIR}")
  add_dependencies(orbgpu_agree_cli_tests orbgpu-agree orbgpu-extract)
  if(TARGET orbgpu-synth)
    target_compile_definitions(orbgpu_agree_cli_tests PRIVATE ORBGPU_SYNTH_EXE="$<TARGET_FILE:orbgpu-synth>")
    add_dependencies(orbgpu_agree_cli_tests orbgpu-synth)
  endif()
  gtest_discover_tests(orbgpu_agree_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS agree)
endif()
