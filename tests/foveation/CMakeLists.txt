find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
add_executable(test_foveation
  test_wide_narrow.cpp
  test_window.cpp
  test_tracker.cpp)
target_link_libraries(test_foveation PRIVATE GTest::gtest GTest::gtest_main horopter::foveation opencv_calib3d)
target_include_directories(test_foveation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
horopter_target_warnings(test_foveation)
horopter_discover_tests(test_foveation TIMEOUT 60 LABELS foveation)
if(TARGET horopter_support_foveation)
  add_executable(test_foveation_gaze test_gaze.cpp)
  target_link_libraries(test_foveation_gaze PRIVATE GTest::gtest GTest::gtest_main horopter_support_foveation)
  target_include_directories(test_foveation_gaze PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  horopter_target_warnings(test_foveation_gaze)
  horopter_discover_tests(test_foveation_gaze TIMEOUT 120 LABELS foveation)
endif()
if(TARGET horopter_support_foveation)
  # The closed loop on rendered frames: 4 s of the fixed scenario with both
  # laws in the default suite (about 11 s), the full 6 s with PD without
  # feed-forward as well under label foveation_long (about 30 s).
  # The sanitizer run leaves label foveation_long out (scripts/test.sh), so
  # that tree does not build its program.
  set(_loops rendered)
  if(NOT HOROPTER_SANITIZE)
    list(APPEND _loops rendered_long)
  endif()
  foreach(_t IN LISTS _loops)
    # ../sim/lsan_suppressions.cpp: OSMesa's framebuffers that it never frees (sanitizer build)
    add_executable(test_foveation_${_t} test_gaze_${_t}.cpp ../sim/lsan_suppressions.cpp)
    target_link_libraries(test_foveation_${_t} PRIVATE GTest::gtest GTest::gtest_main horopter_support_foveation)
    target_compile_definitions(test_foveation_${_t} PRIVATE HOROPTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    horopter_target_warnings(test_foveation_${_t})
  endforeach()
  horopter_discover_tests(test_foveation_rendered TIMEOUT 300 LABELS foveation COST 20)
  if(TARGET test_foveation_rendered_long)
    horopter_discover_tests(test_foveation_rendered_long TIMEOUT 600 LABELS foveation_long COST 40)
  endif()
endif()
