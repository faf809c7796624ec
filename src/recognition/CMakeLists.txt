# recognition: Viola–Jones landmarks (paper Secs. 4.2–4.3): cascade detection
# on a stereo pair (cv::CascadeClassifier, HAAR and LBP) searched along the
# epipolar band, and the landmark's 3D geometry with covariance (stereo's
# Canny points, ZNCC, triangulation and landmark geometry). OpenCV objdetect.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d objdetect)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
horopter_add_module(NAME recognition
  SOURCES
    detector.cpp
    landmark3d.cpp
    landmark.cpp
  MODULES cga camera stereo
  LIBS Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_objdetect
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc calib3d objdetect")
# The 6x6 / 7x7 covariance products trip GCC 12's AVX-512 false positives (see HoropterModules.cmake).
horopter_eigen_gcc12_workaround(horopter_recognition)
