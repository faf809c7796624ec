horopter_add_test(NAME test_slam MODULE slam
  SOURCES test_jacobians.cpp test_consistency.cpp test_filter.cpp test_io.cpp test_active_search.cpp
    test_stereo_slam.cpp test_options.cpp test_evaluation.cpp test_gauge.cpp
  LIBS horopter::slam horopter_support_slam)
horopter_eigen_gcc12_workaround(test_slam)

# Landmarks in the filter (a small unit of its own: test_slam's are the slowest to compile).
horopter_add_test(NAME test_slam_landmarks MODULE slam
  SOURCES test_landmarks.cpp
  LIBS horopter::slam horopter_support_slam)
horopter_eigen_gcc12_workaround(test_slam_landmarks)
if(TARGET horopter::recognition)
  # A recognition landmark as the filter's measurement (the header that uses both modules).
  horopter_add_test(NAME test_slam_landmark_observation MODULE slam
    SOURCES test_landmark_observation.cpp
    LIBS horopter::slam horopter::recognition horopter_support_slam)
  horopter_eigen_gcc12_workaround(test_slam_landmark_observation)
  # The front end's landmark stage: bad input and its wiring (synthetic sensor).
  horopter_add_test(NAME test_slam_landmark_stage MODULE slam
    SOURCES test_landmark_stage.cpp
    LIBS horopter::slam horopter::recognition horopter_support_slam)
  horopter_eigen_gcc12_workaround(test_slam_landmark_stage)
endif()

if(TARGET horopter::sim)
  # The sequence reader on a folder the sim writes (a small scene: seconds).
  horopter_add_test(NAME test_slam_sequence MODULE slam
    SOURCES test_sequence.cpp ../sim/lsan_suppressions.cpp
    LIBS horopter_support_sim_slam)
  horopter_eigen_gcc12_workaround(test_slam_sequence)
endif()

# Integration tests (labels slam;integration): render the sim's corridor loop,
# room loop, fast corridor, figure-of-eight hall and Fig. 9 sequences in
# memory and run the image front end on them; the corridor loop also through
# `horopter sim` + `horopter slam` (docs/slam.md, "Tests", for the times). Not built for
# the sanitizer build (too slow there).
if(TARGET horopter::sim AND NOT HOROPTER_SANITIZE)
  add_executable(test_slam_integration test_slam_integration.cpp)
  target_link_libraries(test_slam_integration PRIVATE GTest::gtest GTest::gtest_main horopter_support_slam
    horopter_support_sim_slam)
  target_compile_definitions(test_slam_integration PRIVATE HOROPTER_SIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/sim/scenes"
    HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}")
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(test_slam_integration PRIVATE nlohmann_json::nlohmann_json)
  if(HOROPTER_BUILD_EXAMPLES)
    # The corridor loop also through the program: `horopter sim` writes the
    # folder, `horopter slam` reads it (defined after tests/, in apps/horopter/).
    target_compile_definitions(test_slam_integration PRIVATE HOROPTER_PROGRAM="$<TARGET_FILE:horopter>")
    add_dependencies(test_slam_integration horopter)
  endif()
  horopter_eigen_gcc12_workaround(test_slam_integration)
  horopter_target_warnings(test_slam_integration)
  horopter_discover_tests(test_slam_integration TIMEOUT 600 LABELS slam integration COST 200)
endif()

# The long tour with the landmark stage (labels slam;slam_long): the sim's
# long tour rendered once in memory, the front end with and without the
# poster cascade's landmarks, the kidnaps relocalised (docs/slam.md, "Tests").
# Not built for the sanitizer build (too slow there). Not part of `all`
# either: the default suite leaves slam_long out, so `scripts/test.sh --long`
# builds it (`cmake --build build --target test_slam_long`), and CI's test
# stage builds it so that it keeps compiling.
if(TARGET horopter::sim AND TARGET horopter::recognition AND NOT HOROPTER_SANITIZE)
  add_executable(test_slam_long EXCLUDE_FROM_ALL test_slam_long.cpp)
  target_link_libraries(test_slam_long PRIVATE GTest::gtest GTest::gtest_main horopter_support_sim_slam horopter::recognition)
  target_compile_definitions(test_slam_long PRIVATE HOROPTER_SIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/sim/scenes"
    HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}")
  horopter_eigen_gcc12_workaround(test_slam_long)
  horopter_target_warnings(test_slam_long)
  horopter_discover_tests(test_slam_long TIMEOUT 1800 LABELS slam slam_long COST 600 UNBUILT_LABELS slam_long)
endif()
