# orbgpu_orbslam3: ORB-SLAM3's ORBextractor class backed by orbgpu (see README.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(orbgpu_orbslam3 src/ORBextractor.cc src/ORBstereo.cc src/backend_choice.cc)
add_library(orbgpu::orbgpu_orbslam3 ALIAS orbgpu_orbslam3)
target_include_directories(orbgpu_orbslam3
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orbgpu_orbslam3>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The header includes <opencv2/opencv.hpp> as ORB-SLAM3's does; orbgpu stays an implementation
# detail, so consumers need neither its headers nor CUDA's.
target_link_libraries(orbgpu_orbslam3 PUBLIC opencv_core PRIVATE orbgpu)
target_compile_options(orbgpu_orbslam3 PRIVATE -Wall -Wextra)

if(NOT ORBGPU_INSTALL)
  return()
endif()
# The adapter's package builds on orbgpu's (cmake/orbgpuInstall.cmake): its config finds orbgpu
# and its export names orbgpu::orbgpu instead of carrying the library itself.
install(TARGETS orbgpu_orbslam3 EXPORT orbgpu_orbslam3Targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT orbgpu_orbslam3
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT orbgpu_orbslam3
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT orbgpu_orbslam3)
install(FILES include/ORBextractor.h include/ORBstereo.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/orbgpu_orbslam3
        COMPONENT orbgpu_orbslam3)

set(ORBGPU_ORBSLAM3_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/orbgpu_orbslam3)
install(EXPORT orbgpu_orbslam3Targets NAMESPACE orbgpu:: DESTINATION ${ORBGPU_ORBSLAM3_CMAKE_DIR}
        COMPONENT orbgpu_orbslam3)
configure_package_config_file(cmake/orbgpu_orbslam3Config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_orbslam3Config.cmake
  INSTALL_DESTINATION ${ORBGPU_ORBSLAM3_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/orbgpu_orbslam3ConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_orbslam3Config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/orbgpu_orbslam3ConfigVersion.cmake
        DESTINATION ${ORBGPU_ORBSLAM3_CMAKE_DIR} COMPONENT orbgpu_orbslam3)
