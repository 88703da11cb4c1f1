add_executable(orbgpu-extract
  main.cpp
  extract_options.cpp
  extraction_summary.cpp
  image_inputs.cpp)
# Images are decoded through orbgpu_io, so a build with ORBGPU_IMAGE_CODECS=OFF has the tool too.
target_link_libraries(orbgpu-extract PRIVATE orbgpu_tool_common orbgpu orbgpu_io CLI11::CLI11)
target_compile_options(orbgpu-extract PRIVATE -Wall -Wextra)
set_target_properties(orbgpu-extract PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
