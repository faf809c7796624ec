# slam: MonoSLAM-style stereo EKF with the motor correction (paper Sec. 4.1, 4.4).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
horopter_add_module(NAME slam
  SOURCES head_model.cpp feature_model.cpp landmark_model.cpp relocalisation.cpp stereo_ekf.cpp io.cpp active_search.cpp stereo_slam.cpp options.cpp sequence.cpp evaluation.cpp
  MODULES cga camera stereo
  LIBS Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc calib3d imgcodecs" "nlohmann_json 3")
# nlohmann-json reads and writes the option files; it never appears in the public headers.
target_link_libraries(horopter_slam PRIVATE nlohmann_json::nlohmann_json)
horopter_eigen_gcc12_workaround(horopter_slam)
