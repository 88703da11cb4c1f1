# orbgpu_agree (orbgpu::agree): the comparison of two extraction results declared in
# include/orbgpu/agreement.hpp; used by orbgpu-agree, the tests and the Python bindings.
file(GLOB ORBGPU_AGREE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orbgpu_agree STATIC ${ORBGPU_AGREE_SOURCES})
add_library(orbgpu::agree ALIAS orbgpu_agree)
target_link_libraries(orbgpu_agree PUBLIC orbgpu)
target_compile_options(orbgpu_agree PRIVATE -Wall -Wextra)
