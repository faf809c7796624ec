# foveation_loop: the gaze loop on the sim's rendered driven head (the loop
# itself is support/foveation_loop.hpp, shared with the tests and the benchmark).
if(TARGET horopter::sim)
  find_package(CLI11 CONFIG REQUIRED)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
  if(TARGET horopter_support_foveation)
    add_executable(foveation_loop foveation_loop.cpp)
    target_link_libraries(foveation_loop PRIVATE horopter_support_foveation)
  else()  # support/ is configured only with tests or benchmarks
    add_executable(foveation_loop foveation_loop.cpp ${PROJECT_SOURCE_DIR}/support/foveation_loop.cpp)
    target_include_directories(foveation_loop PRIVATE ${PROJECT_SOURCE_DIR}/support)
  endif()
  target_link_libraries(foveation_loop PRIVATE horopter::foveation horopter::sim CLI11::CLI11 opencv_imgcodecs)
  target_compile_definitions(foveation_loop PRIVATE
    HOROPTER_FOVEATION_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/scenes/fixed_scenario.json")
  horopter_target_warnings(foveation_loop)
endif()
