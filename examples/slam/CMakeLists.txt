find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(slam_run slam_run.cpp)
target_link_libraries(slam_run PRIVATE horopter::slam CLI11::CLI11 nlohmann_json::nlohmann_json)
# recognition: the landmark stage's cascade sensor (recognition/landmark_sensor.hpp);
# without the module, --landmarks is an error.
if(TARGET horopter::recognition)
  target_link_libraries(slam_run PRIVATE horopter::recognition)
  target_compile_definitions(slam_run PRIVATE HOROPTER_SLAM_RUN_LANDMARKS=1)
endif()
horopter_target_warnings(slam_run)
horopter_eigen_gcc12_workaround(slam_run)
