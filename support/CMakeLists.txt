# Code shared by the tests and the benchmarks. Not part of the library, not
# installed; include its headers by their file name.
#   horopter_support_slam: the simulated stereo head with point observations
#   and known truth (slam_point_sim.hpp, compiled once in slam_point_sim.cpp)
#   of the consistency tests and bench_slam.
#   horopter_support_sim_slam: the sim's rendered frames as the slam module
#   takes them, in memory (sim_slam.hpp).
if(TARGET horopter::slam)
  add_library(horopter_support_slam STATIC slam_point_sim.cpp)
  target_include_directories(horopter_support_slam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(horopter_support_slam PUBLIC horopter::slam)
  horopter_target_warnings(horopter_support_slam)
  horopter_eigen_gcc12_workaround(horopter_support_slam)
endif()
if(TARGET horopter::slam AND TARGET horopter::sim)
  add_library(horopter_support_sim_slam INTERFACE)
  target_include_directories(horopter_support_sim_slam INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(horopter_support_sim_slam INTERFACE horopter::slam horopter::sim)
endif()
#   horopter_support_foveation: the gaze loop of foveation on the sim's driven
#   head (foveation_loop.hpp, compiled once), for the foveation tests,
#   bench_foveation and examples/foveation.
if(TARGET horopter::foveation AND TARGET horopter::sim)
  add_library(horopter_support_foveation STATIC foveation_loop.cpp)
  target_include_directories(horopter_support_foveation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(horopter_support_foveation PUBLIC horopter::foveation horopter::sim)
  horopter_target_warnings(horopter_support_foveation)
endif()
