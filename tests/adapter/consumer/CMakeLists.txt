# A stand-in for ORB-SLAM3's build: C++11 flags, its include convention, and the one link line
# the README asks for, against the installed orbgpu_orbslam3 package.
cmake_minimum_required(VERSION 3.16)
project(orbslam3_consumer CXX)
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -std=c++11")
find_package(OpenCV 4 REQUIRED)
find_package(orbgpu_orbslam3 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer ${OpenCV_LIBS} orbgpu::orbgpu_orbslam3)
