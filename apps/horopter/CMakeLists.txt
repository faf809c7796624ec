# The horopter program: one executable, one subcommand per perception module
# (README, "The horopter program"). A subcommand's source is compiled only
# when its module is built (HOROPTER_ENABLE_MODULES); main.cpp leaves the
# others out of --help (HOROPTER_HAVE_<MODULE>, programs.hpp, dispatch.hpp).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(horopter main.cpp)
target_link_libraries(horopter PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(horopter PRIVATE HOROPTER_VERSION="${PROJECT_VERSION}")

set(_opencv_components core)
if(TARGET horopter::sim)
  target_sources(horopter PRIVATE sim.cpp)
  target_link_libraries(horopter PRIVATE horopter::sim)
  target_compile_definitions(horopter PRIVATE HOROPTER_HAVE_SIM=1)
  # Default for ${HOROPTER_DATA_CACHE} in scene files (overridden by the
  # environment variable HOROPTER_DATA_CACHE or --data-cache).
  set_source_files_properties(sim.cpp PROPERTIES COMPILE_DEFINITIONS
    HOROPTER_DEFAULT_DATA_CACHE="${PROJECT_SOURCE_DIR}/.cache/data")
endif()
if(TARGET horopter::stereo)
  target_sources(horopter PRIVATE stereo.cpp)
  target_link_libraries(horopter PRIVATE horopter::stereo)
  target_compile_definitions(horopter PRIVATE HOROPTER_HAVE_STEREO=1)
  list(APPEND _opencv_components imgproc imgcodecs)
endif()
if(TARGET horopter::slam)
  target_sources(horopter PRIVATE slam.cpp)
  target_link_libraries(horopter PRIVATE horopter::slam)
  target_compile_definitions(horopter PRIVATE HOROPTER_HAVE_SLAM=1)
endif()
if(TARGET horopter::recognition)
  # slam.cpp: with recognition, --landmarks adds the Viola-Jones landmark stage.
  target_sources(horopter PRIVATE landmarks.cpp landmarks_locate.cpp recognize.cpp)
  target_link_libraries(horopter PRIVATE horopter::recognition)
  target_compile_definitions(horopter PRIVATE HOROPTER_HAVE_RECOGNITION=1)
  list(APPEND _opencv_components imgproc imgcodecs objdetect)
endif()
if(TARGET horopter::binocular)
  target_sources(horopter PRIVATE visual_space.cpp retina.cpp)
  target_link_libraries(horopter PRIVATE horopter::binocular)
  target_compile_definitions(horopter PRIVATE HOROPTER_HAVE_BINOCULAR=1)
  list(APPEND _opencv_components imgproc imgcodecs calib3d)
endif()
if(TARGET horopter_demo_lib)  # apps/demo: every module but stereo-only builds
  target_link_libraries(horopter PRIVATE horopter_demo_lib)
  target_compile_definitions(horopter PRIVATE HOROPTER_HAVE_DEMO=1)
endif()
if(TARGET horopter_realtime_lib)  # apps/realtime: the pipeline at frame rate
  target_link_libraries(horopter PRIVATE horopter_realtime_lib)
  target_compile_definitions(horopter PRIVATE HOROPTER_HAVE_REALTIME=1)
endif()
list(REMOVE_DUPLICATES _opencv_components)
if(NOT _opencv_components STREQUAL "core")
  find_package(OpenCV 4 REQUIRED COMPONENTS ${_opencv_components})
  foreach(c IN LISTS _opencv_components)
    target_link_libraries(horopter PRIVATE opencv_${c})
  endforeach()
endif()
horopter_target_warnings(horopter)
horopter_eigen_gcc12_workaround(horopter)
