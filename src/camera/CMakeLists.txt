# horopter::camera: the one camera model (pinhole, OpenCV distortion, skew),
# the multi-camera rig on cga::Motor and its head frame, conversions to and
# from OpenCV and Eigen, the stereo calibration file and the sequence folder's
# record files (objects, lights, commands, events; docs/camera.md).
# The model, head frame and rig are header-only (Eigen); the OpenCV
# conversions, the calibration file reader/writer and the record-file readers
# are compiled here.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
horopter_add_module(NAME camera
  SOURCES
    convert.cpp
    stereo_calibration.cpp
    sequence_files.cpp
  MODULES cga
  LIBS Eigen3::Eigen opencv_core opencv_calib3d
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core calib3d")
