# orbgpu_slam: the stereo SLAM system (tracking, local mapping, local BA) on orbgpu features.
if(NOT DEFINED ORBGPU_SOURCE_DIR)
  get_filename_component(ORBGPU_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
add_library(orbgpu_slam STATIC
  bundle_problem.cpp
  essential_graph.cpp
  frame.cpp
  frame_context.cpp
  frame_features.cpp
  global_bundle_adjustment.cpp
  imu_preintegration.cpp
  inertial_ba_terms.cpp
  inertial_cost.cpp
  inertial_initializer.cpp
  inertial_mapping.cpp
  inertial_pose_terms.cpp
  keyframe.cpp
  keyframe_decision.cpp
  local_bundle_adjustment.cpp
  local_mapper.cpp
  loop_closer.cpp
  loop_correction.cpp
  loop_snapshot.cpp
  loop_verification.cpp
  lost_frame_describer.cpp
  map.cpp
  map_file.cpp
  map_point.cpp
  motion_prior.cpp
  orb_matcher.cpp
  pose_optimizer.cpp
  relocalizer.cpp
  rigid.cpp
  slam_config.cpp
  slam_system.cpp
  so3.cpp
  stereo_camera.cpp
  tracker.cpp
  trajectory_io.cpp
  triangulation.cpp)
add_library(orbgpu::slam ALIAS orbgpu_slam)
target_include_directories(orbgpu_slam PUBLIC ${ORBGPU_SOURCE_DIR}/include)
target_link_libraries(orbgpu_slam PUBLIC orbgpu orbgpu_io orbgpu_place orbgpu_vpr Eigen3::Eigen PRIVATE Ceres::ceres opencv_calib3d Threads::Threads)
target_compile_features(orbgpu_slam PUBLIC cxx_std_17)
target_compile_options(orbgpu_slam PRIVATE -Wall -Wextra)
