horopter_add_test(NAME test_sim MODULE sim
  SOURCES test_camera.cpp test_render.cpp test_scene_file.cpp test_writer.cpp test_mesh.cpp test_objects.cpp test_actuator.cpp test_events.cpp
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

# The long tour rendered in memory (labels sim;integration; about 10-30 s in
# Release: reduced resolution, every 5th frame). Not in the sanitizer build.
if(NOT HOROPTER_SANITIZE)
  horopter_add_test(NAME test_sim_tour MODULE sim
    SOURCES test_tour.cpp lsan_suppressions.cpp
    LIBS horopter::sim)
  target_compile_definitions(test_sim_tour PRIVATE
    HOROPTER_SIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/sim/scenes")
  set_tests_properties(${test_sim_tour_TESTS} PROPERTIES LABELS "sim;integration")
endif()
