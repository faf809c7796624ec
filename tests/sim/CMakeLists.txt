horopter_add_test(NAME test_sim MODULE sim
  SOURCES test_camera.cpp test_render.cpp test_scene_file.cpp test_writer.cpp test_mesh.cpp test_objects.cpp test_actuator.cpp test_events.cpp
    test_sensor.cpp
    lsan_suppressions.cpp
  LIBS horopter::sim)
target_compile_definitions(test_sim PRIVATE
  HOROPTER_SIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/sim/scenes")

# The calibration the sim writes, read back by the stereo module's reader.
if(TARGET horopter_stereo)
  horopter_add_test(NAME test_sim_stereo MODULE sim
    SOURCES test_stereo_reader.cpp lsan_suppressions.cpp
    LIBS horopter::sim horopter::stereo)
endif()

# The long tour rendered in memory (labels sim;integration; about 10 s in
# Release: 320 x 240, the left camera, every 4th frame). Not in the sanitizer build.
if(NOT HOROPTER_SANITIZE)
  add_executable(test_sim_tour test_tour.cpp lsan_suppressions.cpp)
  target_link_libraries(test_sim_tour PRIVATE GTest::gtest GTest::gtest_main horopter::sim)
  target_compile_definitions(test_sim_tour PRIVATE
    HOROPTER_SIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/sim/scenes"
    HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}")
  horopter_target_warnings(test_sim_tour)
  horopter_discover_tests(test_sim_tour TIMEOUT 300 LABELS sim integration COST 15)
endif()
