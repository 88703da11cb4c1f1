# orbgpu_eval: trajectory evaluation (readers, association, alignment, ATE / RPE / KITTI error).
if(NOT DEFINED ORBGPU_SOURCE_DIR)
  get_filename_component(ORBGPU_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
add_library(orbgpu_eval STATIC
  alignment.cpp
  association.cpp
  evaluation.cpp
  ground_truth.cpp
  kitti_error.cpp
  pose_errors.cpp
  statistics.cpp
  text_rows.cpp
  trajectory.cpp
  trajectory_reader.cpp
  trajectory_writer.cpp)
add_library(orbgpu::eval ALIAS orbgpu_eval)
target_include_directories(orbgpu_eval PUBLIC ${ORBGPU_SOURCE_DIR}/include)
target_link_libraries(orbgpu_eval PUBLIC Eigen3::Eigen orbgpu_io)
target_compile_features(orbgpu_eval PUBLIC cxx_std_17)
target_compile_options(orbgpu_eval PRIVATE -Wall -Wextra)
set_target_properties(orbgpu_eval PROPERTIES POSITION_INDEPENDENT_CODE ON)
