# A minimal downstream project: finds the installed flexbeam package and
# builds in Release (CMake's -DNDEBUG), which only works because the exported
# target carries -UNDEBUG (see source/CMakeLists.txt).
cmake_minimum_required(VERSION 3.16)
project(flexbeam_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
# The beam model layer on its own: Eigen only (README, "Layout").
# [readme layers]
find_package(flexbeam REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE flexbeam::flexbeam)        # every layer
add_executable(model_consumer model_consumer.cpp)
target_link_libraries(model_consumer PRIVATE flexbeam::model)     # the beam model, no Simbody
# [/readme]
