# Stereo: calibration I/O, chessboard calibration, rectification, points of
# interest, ZNCC epipolar matching, triangulation with covariance and landmark
# geometry (paper Sec. 4.3). OpenCV + Eigen.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
horopter_add_module(NAME stereo
  SOURCES
    calibration.cpp
    rectification.cpp
    features.cpp
    zncc.cpp
    triangulation.cpp
    landmark.cpp
  MODULES cga camera
  LIBS Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc calib3d imgcodecs")
