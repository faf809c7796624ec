find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(ZLIB REQUIRED)  # to read scikit-image's motorcycle_disp.npz (zip + .npy)
horopter_add_test(NAME test_stereo MODULE stereo
  SOURCES
    test_calibration.cpp
    test_zncc.cpp
    test_zncc_score.cpp
    test_middlebury.cpp
    test_triangulation.cpp
    test_landmark.cpp
  LIBS horopter::stereo ZLIB::ZLIB)
