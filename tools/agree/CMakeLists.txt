# orbgpu_agree: comparison of two extraction results (src/agree), and the orbgpu-agree tool.
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()
find_package(nlohmann_json CONFIG REQUIRED)

file(GLOB ORBGPU_AGREE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/agree/*.cpp)
add_library(orbgpu_agree STATIC ${ORBGPU_AGREE_SOURCES})
add_library(orbgpu::agree ALIAS orbgpu_agree)
target_link_libraries(orbgpu_agree PUBLIC orbgpu)
target_compile_options(orbgpu_agree PRIVATE -Wall -Wextra)

add_executable(orbgpu-agree
  main.cpp
  agree_options.cpp
  agreement_plot.cpp
  backend_side.cpp
  comparison_run.cpp
  dump_side.cpp
  euroc_frames.cpp
  image_frames.cpp
  json_report.cpp
  markdown_report.cpp
  open_frame_source.cpp
  overlay_figure.cpp
  percent_text.cpp
  progress_bar.cpp
  summary_table.cpp)
target_link_libraries(orbgpu-agree PRIVATE orbgpu_tool_common orbgpu_agree orbgpu_io CLI11::CLI11
                      nlohmann_json::nlohmann_json)
if(ORBGPU_IMAGE_CODECS)
  target_sources(orbgpu-agree PRIVATE png_files.cpp video_frames.cpp)
  target_link_libraries(orbgpu-agree PRIVATE opencv_imgcodecs opencv_videoio)
else()
  target_sources(orbgpu-agree PRIVATE no_codecs.cpp)
endif()
target_compile_options(orbgpu-agree PRIVATE -Wall -Wextra)
set_target_properties(orbgpu-agree PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
