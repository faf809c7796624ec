horopter_add_test(NAME test_slam MODULE slam
  SOURCES test_jacobians.cpp test_consistency.cpp test_filter.cpp test_io.cpp test_active_search.cpp test_stereo_slam.cpp
  LIBS horopter::slam)
target_compile_options(test_slam PRIVATE ${HOROPTER_SLAM_GCC12_WORKAROUND})
