add_executable(orbgpu-extract
  main.cpp
  extract_options.cpp
  extraction_summary.cpp
  image_inputs.cpp)
target_link_libraries(orbgpu-extract PRIVATE orbgpu_tool_common orbgpu opencv_imgcodecs CLI11::CLI11)
target_compile_options(orbgpu-extract PRIVATE -Wall -Wextra)
set_target_properties(orbgpu-extract PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
