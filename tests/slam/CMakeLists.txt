# Tests of orbgpu_slam (unit) and orbgpu-slam (integration on orbgpu-synth sequences).
if(NOT DEFINED ORBGPU_SOURCE_DIR)
  get_filename_component(ORBGPU_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()
if(NOT TARGET orbgpu_slam)
  add_subdirectory(${ORBGPU_SOURCE_DIR}/src/slam ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_slam)
endif()
include(GoogleTest)
find_package(Ceres REQUIRED)

add_executable(orbgpu_slam_tests
  test_bundle_problem.cpp
  test_cnn_loop_closing.cpp
  test_cnn_relocalization.cpp
  test_essential_graph.cpp
  test_global_bundle_adjustment.cpp
  test_imu_preintegration.cpp
  test_inertial_cost.cpp
  test_inertial_initializer.cpp
  test_inertial_local_ba.cpp
  test_keyframe_decision.cpp
  test_local_bundle_adjustment.cpp
  test_loaded_map_clock.cpp
  test_lost_frame_describer.cpp
  test_loop_closing.cpp
  test_loop_queue.cpp
  test_map.cpp
  test_map_file.cpp
  test_pose_optimizer.cpp
  test_relocalizer.cpp
  test_search_by_projection.cpp
  test_triangulation.cpp)
target_link_libraries(orbgpu_slam_tests PRIVATE orbgpu_slam Ceres::ceres GTest::gtest_main)
# The inertial tests reach the private Ceres costs and the initializer of src/slam.
target_include_directories(orbgpu_slam_tests PRIVATE ${ORBGPU_SOURCE_DIR}/src/slam)
gtest_discover_tests(orbgpu_slam_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS slam)

# orbgpu-slam's feature pipeline (tools/slam), timed in parts, against Extractor::extract_stereo.
if(TARGET orbgpu_test_support)
  add_executable(orbgpu_slam_feature_pipeline_tests test_feature_pipeline.cpp
                 ${ORBGPU_SOURCE_DIR}/tools/slam/feature_pipeline.cpp)
  target_include_directories(orbgpu_slam_feature_pipeline_tests PRIVATE ${ORBGPU_SOURCE_DIR}/tools)
  target_link_libraries(orbgpu_slam_feature_pipeline_tests PRIVATE orbgpu_test_support GTest::gtest_main)
  gtest_discover_tests(orbgpu_slam_feature_pipeline_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 LABELS slam)
endif()

if(TARGET orbgpu-slam AND TARGET orbgpu-synth AND TARGET orbgpu-eval)
  if(NOT TARGET orbgpu_eval)
    add_subdirectory(${ORBGPU_SOURCE_DIR}/src/eval ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_eval)
  endif()
  find_package(nlohmann_json CONFIG REQUIRED)
  # A test program that runs orbgpu-synth and orbgpu-slam: CTest test slam.NAME, target
  # orbgpu_slam_NAME_tests; further libraries after the timeout. Each suite shares one fixture
  # sequence, so its cases run in one process.
  function(orbgpu_slam_cli_test name source timeout)
    set(target orbgpu_slam_${name}_tests)
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE orbgpu_eval orbgpu_io nlohmann_json::nlohmann_json GTest::gtest_main ${ARGN})
    target_compile_definitions(${target} PRIVATE
      ORBGPU_SLAM_EXE="$<TARGET_FILE:orbgpu-slam>" ORBGPU_SYNTH_EXE="$<TARGET_FILE:orbgpu-synth>")
    add_dependencies(${target} orbgpu-slam orbgpu-synth)
    add_test(NAME slam.${name} COMMAND ${target})
    set_tests_properties(slam.${name} PROPERTIES TIMEOUT ${timeout} LABELS slam)
  endfunction()
  orbgpu_slam_cli_test(cli test_slam_cli.cpp 300 opencv_imgcodecs)
  target_compile_definitions(orbgpu_slam_cli_tests PRIVATE ORBGPU_EVAL_EXE="$<TARGET_FILE:orbgpu-eval>")
  add_dependencies(orbgpu_slam_cli_tests orbgpu-eval)
  orbgpu_slam_cli_test(inertial_cli test_slam_inertial_cli.cpp 300)
  orbgpu_slam_cli_test(relocalization_cli test_slam_relocalization_cli.cpp 300 opencv_imgcodecs orbgpu_vpr)
  orbgpu_slam_cli_test(map_cli test_slam_map_cli.cpp 300 orbgpu_slam opencv_imgcodecs)
  orbgpu_slam_cli_test(loop_cli test_slam_loop_cli.cpp 900)
  orbgpu_slam_cli_test(cnn_cli test_slam_cnn_cli.cpp 300 orbgpu_vpr)
endif()
