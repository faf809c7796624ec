# A user's project. `consumer` links the algebra core only, so that component
# must configure without OpenCV or Eigen being looked up; `consumer_camera`
# (HOROPTER_CONSUMER_CAMERA) then asks for the camera component, which brings
# Eigen and OpenCV.
cmake_minimum_required(VERSION 3.25)
project(horopter_consumer LANGUAGES CXX)
find_package(horopter CONFIG REQUIRED COMPONENTS cga)
if(TARGET opencv_core OR DEFINED Eigen3_FOUND)
  message(FATAL_ERROR "the cga component must not pull in OpenCV or Eigen")
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE horopter::cga)

# Only when the build that was installed has the camera module (not with
# HOROPTER_ENABLE_MODULES=cga).
option(HOROPTER_CONSUMER_CAMERA "also build against the camera component" OFF)
if(HOROPTER_CONSUMER_CAMERA)
  find_package(horopter CONFIG REQUIRED COMPONENTS camera)
  if(NOT TARGET horopter::camera OR NOT TARGET opencv_core)
    message(FATAL_ERROR "the camera component must define horopter::camera and bring OpenCV")
  endif()
  add_executable(consumer_camera main_camera.cpp)
  target_link_libraries(consumer_camera PRIVATE horopter::camera)
endif()

# Only when the installed build has the foveation module.
option(HOROPTER_CONSUMER_FOVEATION "also build against the foveation component" OFF)
if(HOROPTER_CONSUMER_FOVEATION)
  find_package(horopter CONFIG REQUIRED COMPONENTS foveation)
  if(NOT TARGET horopter::foveation OR NOT TARGET horopter::stereo)
    message(FATAL_ERROR "the foveation component must define horopter::foveation and bring horopter::stereo")
  endif()
  add_executable(consumer_foveation main_foveation.cpp)
  target_link_libraries(consumer_foveation PRIVATE horopter::foveation)
endif()
