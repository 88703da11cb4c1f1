# libFuzzer harnesses for every parser of outside data and the Portable/Reference agreement
# (README.md here). scripts/fuzz.sh configures a clang build with ORBGPU_BUILD_FUZZ=ON and runs
# them; every build replays the committed corpora under GoogleTest.
option(ORBGPU_BUILD_FUZZ "Build the libFuzzer programs (clang; see scripts/fuzz.sh)" OFF)

set(ORBGPU_FUZZ_HARNESSES pgm_reader image_loader euroc_csv sensor_yaml orbslam3_settings
    golden_dump extractor_agreement trajectory_file vocabulary_file)

if(NOT TARGET orbgpu_eval)  # the trajectory readers, built with the tools when they are on
  add_subdirectory(${PROJECT_SOURCE_DIR}/src/eval ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_eval)
endif()
if(NOT TARGET orbgpu_place)  # the vocabulary readers
  add_subdirectory(${PROJECT_SOURCE_DIR}/src/place ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_place)
endif()
add_library(orbgpu_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(orbgpu_fuzz_support PUBLIC orbgpu orbgpu_io orbgpu_eval orbgpu_place)
if(TARGET orbgpu_slam)  # the map-file reader (built where Ceres is, ORBGPU_BUILD_SLAM)
  list(APPEND ORBGPU_FUZZ_HARNESSES map_file)
  target_link_libraries(orbgpu_fuzz_support PUBLIC orbgpu_slam)
  target_compile_definitions(orbgpu_fuzz_support PUBLIC ORBGPU_FUZZ_HAS_SLAM)
endif()
target_include_directories(orbgpu_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(ORBGPU_FUZZ_SOURCES)
foreach(harness ${ORBGPU_FUZZ_HARNESSES})
  list(APPEND ORBGPU_FUZZ_SOURCES ${harness}.cpp)
endforeach()
add_executable(orbgpu_fuzz_regression_tests test_corpus_replay.cpp test_findings.cpp
               ${ORBGPU_FUZZ_SOURCES})
target_link_libraries(orbgpu_fuzz_regression_tests PRIVATE orbgpu_fuzz_support GTest::gtest_main)
target_compile_definitions(orbgpu_fuzz_regression_tests PRIVATE
  ORBGPU_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
gtest_discover_tests(orbgpu_fuzz_regression_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

if(ORBGPU_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ORBGPU_BUILD_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
  endif()
  foreach(harness ${ORBGPU_FUZZ_HARNESSES})
    add_executable(fuzz_${harness} ${harness}.cpp)
    target_compile_definitions(fuzz_${harness} PRIVATE ORBGPU_FUZZ_MAIN)
    target_link_libraries(fuzz_${harness} PRIVATE orbgpu_fuzz_support)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
