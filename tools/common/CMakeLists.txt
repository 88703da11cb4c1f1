# orbgpu_tool_common: the pieces orbgpu-extract and orbgpu-agree share (command-line parsing,
# extractor flags, image file listing, error reporting). Headers are included as "common/<name>.hpp".
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()
add_library(orbgpu_tool_common STATIC
  command_line.cpp
  extractor_flags.cpp
  image_files.cpp
  tool_main.cpp)
target_include_directories(orbgpu_tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orbgpu_tool_common PUBLIC orbgpu CLI11::CLI11)
target_compile_options(orbgpu_tool_common PRIVATE -Wall -Wextra)
