find_package(GTest REQUIRED)
include(GoogleTest)

# The golden dumps of the real ORB-SLAM3 extractor, unpacked at configure time.
set(ORBGPU_GOLDEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/golden)
if(NOT EXISTS ${ORBGPU_GOLDEN_DIR}/default
   OR ${CMAKE_CURRENT_SOURCE_DIR}/data/golden.tar.xz IS_NEWER_THAN ${ORBGPU_GOLDEN_DIR}/default)
  file(MAKE_DIRECTORY ${ORBGPU_GOLDEN_DIR})
  file(ARCHIVE_EXTRACT INPUT ${CMAKE_CURRENT_SOURCE_DIR}/data/golden.tar.xz
       DESTINATION ${ORBGPU_GOLDEN_DIR})
endif()
# The golden stereo matches of the real ORB-SLAM3 with their pairs and extractor dumps.
set(ORBGPU_GOLDEN_STEREO_DIR ${CMAKE_CURRENT_BINARY_DIR}/golden-stereo)
if(NOT EXISTS ${ORBGPU_GOLDEN_STEREO_DIR}/aloe_752.tsv
   OR ${CMAKE_CURRENT_SOURCE_DIR}/data/golden-stereo.tar.xz IS_NEWER_THAN ${ORBGPU_GOLDEN_STEREO_DIR}/aloe_752.tsv)
  file(MAKE_DIRECTORY ${ORBGPU_GOLDEN_STEREO_DIR})
  file(ARCHIVE_EXTRACT INPUT ${CMAKE_CURRENT_SOURCE_DIR}/data/golden-stereo.tar.xz
       DESTINATION ${ORBGPU_GOLDEN_STEREO_DIR})
endif()
set(ORBGPU_TEST_IMAGE_DIR /usr/share/doc/opencv-doc/examples/data CACHE PATH
    "Folder with the opencv-doc sample images the golden dumps were made from")

add_library(orbgpu_test_support STATIC support/test_images.cpp support/golden.cpp
            support/stereo_golden.cpp support/pipeline_stages.cpp)
target_include_directories(orbgpu_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orbgpu_test_support PUBLIC orbgpu orbgpu_io GTest::gtest)
target_compile_definitions(orbgpu_test_support PUBLIC
  ORBGPU_GOLDEN_DIR="${ORBGPU_GOLDEN_DIR}"
  ORBGPU_GOLDEN_STEREO_DIR="${ORBGPU_GOLDEN_STEREO_DIR}"
  ORBGPU_TEST_IMAGE_DIR="${ORBGPU_TEST_IMAGE_DIR}"
  ORBGPU_PATTERN_CSV="${CMAKE_CURRENT_SOURCE_DIR}/data/orb_pattern_256.csv")
# Without imgcodecs for the target (the aarch64 cross build) the tests read PGM copies only
# (support/imgcodecs_decoder.hpp).
if(TARGET opencv_imgcodecs)
  target_link_libraries(orbgpu_test_support PUBLIC opencv_imgcodecs)
  target_compile_definitions(orbgpu_test_support PUBLIC ORBGPU_TEST_IMGCODECS=1)
endif()

# CPU tests (run in CI).
add_executable(orbgpu_tests
  test_golden.cpp
  test_bad_input.cpp
  test_extraction_times.cpp
  test_scale_tables.cpp
  test_spec_vectors.cpp
  test_dump.cpp)
target_link_libraries(orbgpu_tests PRIVATE orbgpu_test_support GTest::gtest_main)
gtest_discover_tests(orbgpu_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)

file(GLOB ORBGPU_STAGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stages/*.cpp)
if(ORBGPU_STAGE_TESTS)
  add_executable(orbgpu_stage_tests ${ORBGPU_STAGE_TESTS})
  target_link_libraries(orbgpu_stage_tests PRIVATE orbgpu_test_support opencv_imgcodecs
                        opencv_features2d GTest::gtest_main)
  target_include_directories(orbgpu_stage_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  gtest_discover_tests(orbgpu_stage_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endif()

if(ORBGPU_WITH_CUDA AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cuda/CMakeLists.txt)
  add_subdirectory(cuda)
endif()
set(ORBGPU_TEST_SUBDIRS cuda_host tools adapter agree stereo fuzz threading soak io place config docs vpr)
if(ORBGPU_BUILD_EVAL)
  list(APPEND ORBGPU_TEST_SUBDIRS eval)
endif()
if(ORBGPU_BUILD_SLAM)
  list(APPEND ORBGPU_TEST_SUBDIRS slam)
endif()
if(ORBGPU_BUILD_SYNTH)
  list(APPEND ORBGPU_TEST_SUBDIRS synth datasets evaluate)
endif()
foreach(sub ${ORBGPU_TEST_SUBDIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

add_executable(orbgpu_pack_pgm support/pack_pgm.cpp)
target_link_libraries(orbgpu_pack_pgm PRIVATE opencv_core opencv_imgcodecs)
