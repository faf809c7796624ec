find_package(CLI11 CONFIG REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect)
add_executable(cascade_tool cascade_tool.cpp)
target_link_libraries(cascade_tool PRIVATE horopter::recognition CLI11::CLI11
  opencv_imgcodecs opencv_imgproc opencv_objdetect)
horopter_target_warnings(cascade_tool)

# End to end and the error paths (tests/examples/cascade_tool.sh).
if(HOROPTER_BUILD_TESTS)
  add_test(NAME CascadeTool.EndToEndAndErrors
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/cascade_tool.sh $<TARGET_FILE:cascade_tool> ${HOROPTER_DATA_CACHE})
  set_tests_properties(CascadeTool.EndToEndAndErrors PROPERTIES LABELS "recognition;examples" SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

add_executable(detect_landmarks detect_landmarks.cpp)
target_link_libraries(detect_landmarks PRIVATE horopter::recognition CLI11::CLI11 opencv_imgcodecs opencv_imgproc)
horopter_target_warnings(detect_landmarks)
horopter_eigen_gcc12_workaround(detect_landmarks)

# The landmark posters' textures of a sim scene file as images (the source
# of the poster cascade's positives, scripts/train-poster-cascade.sh).
if(TARGET horopter::sim)
  add_executable(poster_textures poster_textures.cpp)
  target_link_libraries(poster_textures PRIVATE horopter::sim CLI11::CLI11 opencv_imgcodecs opencv_imgproc)
  horopter_target_warnings(poster_textures)
endif()

# View-based object recognition by Gabor jets on folders of object windows
# (docs/recognition.md, "The recognize program"; tests/examples/recognize.sh).
add_executable(recognize recognize.cpp)
target_link_libraries(recognize PRIVATE horopter::recognition CLI11::CLI11 opencv_imgcodecs opencv_imgproc)
horopter_target_warnings(recognize)
if(HOROPTER_BUILD_TESTS AND NOT HOROPTER_SANITIZE)
  add_test(NAME Recognize.EndToEndAndErrors
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/recognize.sh $<TARGET_FILE:recognize>)
  set_tests_properties(Recognize.EndToEndAndErrors PROPERTIES LABELS "recognition;examples" TIMEOUT 120)
endif()
