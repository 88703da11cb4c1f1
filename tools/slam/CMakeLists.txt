# orbgpu-slam: stereo SLAM on orbgpu features over an EuRoC/ASL or KITTI sequence.
if(NOT DEFINED ORBGPU_SOURCE_DIR)
  get_filename_component(ORBGPU_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()
if(NOT TARGET orbgpu_slam)
  add_subdirectory(${ORBGPU_SOURCE_DIR}/src/slam ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_slam)
endif()
if(NOT TARGET orbgpu_eval)
  add_subdirectory(${ORBGPU_SOURCE_DIR}/src/eval ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_eval)
endif()
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(orbgpu-slam
  main.cpp
  ate_report.cpp
  feature_pipeline.cpp
  kitti_trajectory.cpp
  place_descriptor.cpp
  run_vocabulary.cpp
  slam_options.cpp
  slam_run.cpp
  stats_json.cpp)
target_include_directories(orbgpu-slam PRIVATE ${ORBGPU_SOURCE_DIR}/tools)
target_link_libraries(orbgpu-slam PRIVATE orbgpu_slam orbgpu_place orbgpu_vpr orbgpu_eval orbgpu_tool_common CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_options(orbgpu-slam PRIVATE -Wall -Wextra)
set_target_properties(orbgpu-slam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
