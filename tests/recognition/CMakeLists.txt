# recognition: detection on the Solvay 1927 photograph (fetched from Debian's
# visp-images-data) and on a synthetic stereo pair of it with a verging rig;
# 3D landmark geometry: Monte Carlo NEES, error paths; with the sim, a poster
# rendered 2 m away.
set(_sources test_detector.cpp test_landmark3d.cpp)
set(_libs horopter::recognition)
if(TARGET horopter::sim)
  list(APPEND _sources test_landmark_sim.cpp ../sim/lsan_suppressions.cpp)
  list(APPEND _libs horopter::sim)
endif()
horopter_add_test(NAME test_recognition MODULE recognition SOURCES ${_sources} LIBS ${_libs})
horopter_eigen_gcc12_workaround(test_recognition)
target_compile_definitions(test_recognition PRIVATE
  HOROPTER_RECOGNITION_SCENE="${PROJECT_SOURCE_DIR}/examples/recognition/solvay_poster.json")
