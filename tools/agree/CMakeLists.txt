# The orbgpu-agree tool, on orbgpu_agree (the comparison library of src/agree).
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(orbgpu-agree
  main.cpp
  agree_options.cpp
  agreement_plot.cpp
  backend_side.cpp
  comparison_run.cpp
  dump_side.cpp
  euroc_frames.cpp
  euroc_stereo_calibration.cpp
  image_frames.cpp
  json_report.cpp
  markdown_report.cpp
  open_frame_source.cpp
  overlay_figure.cpp
  percent_text.cpp
  stereo_setup.cpp
  stereo_text.cpp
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
