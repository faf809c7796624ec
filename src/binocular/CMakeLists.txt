# horopter::binocular: stereo rig, horopter spheres, Vieth–Müller circles,
# binocular (bispherical) coordinates = 3D log-polar visual space, 2D
# retinotopic maps (paper Sec. 3; docs/binocular.md).
# The geometry is header-only (include/horopter/binocular/, on horopter::cga +
# Eigen); the image parts (remap tables, disparity maps, cyclopean PNG) are
# compiled here with OpenCV.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
horopter_add_module(NAME binocular
  SOURCES
    calibration.cpp
    retinotopic_remap.cpp
    disparity.cpp
    cyclopean.cpp
  MODULES cga
  LIBS Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc calib3d imgcodecs")
