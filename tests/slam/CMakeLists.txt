horopter_add_test(NAME test_slam MODULE slam
  SOURCES test_jacobians.cpp
  LIBS horopter::slam)
target_compile_options(test_slam PRIVATE ${HOROPTER_SLAM_GCC12_WORKAROUND})
