find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
horopter_add_test(NAME test_camera MODULE camera
  SOURCES
    test_pinhole.cpp
    test_rig.cpp
    test_convert.cpp
    test_stereo_calibration.cpp
  LIBS horopter::camera opencv_calib3d)

# The head frame against binocular's construction (built when binocular is).
if(TARGET horopter_binocular)
  horopter_add_test(NAME test_camera_crosscheck MODULE camera
    SOURCES test_crosscheck.cpp
    LIBS horopter::camera horopter::binocular)
endif()
