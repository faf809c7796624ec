# A user's project: it links the algebra core only, so it must configure
# without OpenCV or Eigen being looked up.
cmake_minimum_required(VERSION 3.25)
project(horopter_consumer LANGUAGES CXX)
find_package(horopter CONFIG REQUIRED COMPONENTS cga)
if(TARGET opencv_core OR DEFINED Eigen3_FOUND)
  message(FATAL_ERROR "the cga component must not pull in OpenCV or Eigen")
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE horopter::cga)
