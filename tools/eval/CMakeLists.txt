# orbgpu-eval: trajectory error (ATE, RPE, KITTI t_rel / r_rel) of estimates against a ground truth.
if(NOT DEFINED ORBGPU_SOURCE_DIR)
  get_filename_component(ORBGPU_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
endif()
if(NOT TARGET orbgpu_eval)
  add_subdirectory(${ORBGPU_SOURCE_DIR}/src/eval ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_eval)
endif()
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()
if(NOT TARGET orbgpu_tool_cli)  # tests/eval builds this tool where the tools are off
  add_subdirectory(${ORBGPU_SOURCE_DIR}/tools/common ${CMAKE_CURRENT_BINARY_DIR}/tool_common)
endif()
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(orbgpu-eval
  main.cpp
  estimate_labels.cpp
  eval_options.cpp
  evaluation_run.cpp
  figures.cpp
  json_report.cpp
  markdown_report.cpp
  plot_canvas.cpp
  result_table.cpp)
# "common/tool_error.hpp" comes from tools/; orbgpu_tool_cli gives the help style and --version.
target_include_directories(orbgpu-eval PRIVATE ${ORBGPU_SOURCE_DIR}/tools)
target_link_libraries(orbgpu-eval PRIVATE orbgpu_eval orbgpu_tool_cli CLI11::CLI11 nlohmann_json::nlohmann_json
                      opencv_core opencv_imgproc)
if(ORBGPU_IMAGE_CODECS)
  target_sources(orbgpu-eval PRIVATE png_output.cpp)
  target_link_libraries(orbgpu-eval PRIVATE opencv_imgcodecs)
else()
  target_sources(orbgpu-eval PRIVATE no_png_output.cpp)  # report.md without plots
endif()
target_compile_options(orbgpu-eval PRIVATE -Wall -Wextra)
set_target_properties(orbgpu-eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
