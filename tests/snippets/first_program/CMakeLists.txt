cmake_minimum_required(VERSION 3.16)
project(first_program CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(flexbeam REQUIRED)   # installed by cmake --install build
add_executable(first_program main.cpp)
target_link_libraries(first_program PRIVATE flexbeam::flexbeam)
