# horopter::sim: synthetic binocular world rendered off-screen with Mesa's
# OSMesa (llvmpipe), with exact ground truth (docs/sim.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)

# OSMesa: the pkg-config module 'osmesa' (libosmesa6-dev), else a plain
# find_library. libOSMesa exports the whole OpenGL API itself, so libGL is
# NOT linked (linking both would mix two GL dispatch tables). The GL headers
# (GL/gl.h, GL/glext.h) come with mesa-common-dev / libgl-dev.
# Linked by full path (not through an imported target) so that the installed
# export of the static library needs no pkg-config step in consumers.
pkg_check_modules(OSMESA osmesa)
if(OSMESA_FOUND AND OSMESA_LINK_LIBRARIES)
  set(_horopter_osmesa_libs ${OSMESA_LINK_LIBRARIES})
  set(_horopter_osmesa_inc ${OSMESA_INCLUDE_DIRS})
else()
  find_library(HOROPTER_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
  find_path(HOROPTER_OSMESA_INCLUDE GL/osmesa.h REQUIRED)
  set(_horopter_osmesa_libs ${HOROPTER_OSMESA_LIBRARY})
  set(_horopter_osmesa_inc ${HOROPTER_OSMESA_INCLUDE})
endif()
message(STATUS "horopter sim: OSMesa ${_horopter_osmesa_libs}")

horopter_add_module(NAME sim
  SOURCES
    camera.cpp
    head.cpp
    trajectory.cpp
    motion.cpp
    lighting.cpp
    actuator.cpp
    scene.cpp
    mesh_io.cpp
    texture.cpp
    renderer.cpp
    sensor.cpp
    scene_file.cpp
    simulator.cpp
    writer.cpp
  MODULES camera
  LIBS Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc calib3d imgcodecs" "nlohmann_json 3")
# Private dependencies: OSMesa and nlohmann-json never appear in the public headers.
target_link_libraries(horopter_sim PRIVATE ${_horopter_osmesa_libs} nlohmann_json::nlohmann_json)
if(_horopter_osmesa_inc)
  target_include_directories(horopter_sim PRIVATE ${_horopter_osmesa_inc})
endif()
