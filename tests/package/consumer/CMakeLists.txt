# A tiny user of orbgpu, built two ways by tests/package/check_package.cmake:
#   installed:     -DCMAKE_PREFIX_PATH=<prefix>          find_package(orbgpu)
#   subdirectory:  -DORBGPU_SOURCE=<orbgpu checkout>     FetchContent of the checkout (which
#                                                        add_subdirectory()s it)
# -DCONSUMER_REQUIRE_CUDA=ON asks for the package's cuda component.
cmake_minimum_required(VERSION 3.24)
project(orbgpu_consumer CXX)

if(ORBGPU_SOURCE)
  include(FetchContent)
  FetchContent_Declare(orbgpu SOURCE_DIR ${ORBGPU_SOURCE})
  FetchContent_MakeAvailable(orbgpu)
elseif(CONSUMER_REQUIRE_CUDA)
  find_package(orbgpu 0.1 REQUIRED COMPONENTS cuda)
else()
  find_package(orbgpu 0.1 REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE orbgpu::orbgpu orbgpu::agree orbgpu::io)

# Installed package: each installed header compiles on its own with the installed include folder
# only, so none of them includes an internal (uninstalled) header such as orbgpu/arith/*.
if(NOT ORBGPU_SOURCE)
  get_target_property(include_dirs orbgpu::orbgpu INTERFACE_INCLUDE_DIRECTORIES)
  list(GET include_dirs 0 include_dir)
  file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/orbgpu/*.hpp)
  if(NOT headers)
    message(FATAL_ERROR "no orbgpu headers under ${include_dir}")
  endif()
  set(header_sources)
  foreach(header ${headers})
    string(MAKE_C_IDENTIFIER ${header} id)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
    file(WRITE ${source}.in "#include <${header}>\n#include <${header}>  // include guard\n")
    configure_file(${source}.in ${source} COPYONLY)
    list(APPEND header_sources ${source})
  endforeach()
  add_library(consumer_headers OBJECT ${header_sources})
  target_link_libraries(consumer_headers PRIVATE orbgpu::orbgpu orbgpu::agree orbgpu::io)
  add_dependencies(consumer consumer_headers)
endif()
