find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
horopter_add_test(NAME test_camera MODULE camera
  SOURCES
    test_pinhole.cpp
    test_rig.cpp
    test_convert.cpp
    test_stereo_calibration.cpp
  LIBS horopter::camera opencv_calib3d)

# The head frame against the constructions binocular and slam had before they
# used this module (built when both modules are).
if(TARGET horopter_binocular AND TARGET horopter_slam)
  horopter_add_test(NAME test_camera_crosscheck MODULE camera
    SOURCES test_crosscheck.cpp
    LIBS horopter::camera horopter::binocular horopter::slam)
  target_compile_options(test_camera_crosscheck PRIVATE ${HOROPTER_SLAM_GCC12_WORKAROUND})
endif()
