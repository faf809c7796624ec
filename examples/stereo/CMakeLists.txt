find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
add_executable(stereo_landmarks stereo_landmarks.cpp)
target_link_libraries(stereo_landmarks PRIVATE horopter::stereo CLI11::CLI11 nlohmann_json::nlohmann_json
  opencv_imgcodecs opencv_imgproc)
horopter_target_warnings(stereo_landmarks)
