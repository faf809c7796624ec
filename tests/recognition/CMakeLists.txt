find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect)
# The cascade trainer: features against brute-force pixel sums, the booster
# on hand-made sets, and cv::CascadeClassifier loading the XML it writes.
add_executable(test_cascade
  test_cascade_features.cpp
  test_cascade_boost.cpp
  test_cascade_opencv.cpp
  test_cascade_trainer.cpp)
target_link_libraries(test_cascade PRIVATE GTest::gtest GTest::gtest_main horopter::recognition opencv_objdetect)
target_include_directories(test_cascade PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_cascade PRIVATE
  HOROPTER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}")
target_compile_options(test_cascade PRIVATE -ffp-contract=off)
horopter_target_warnings(test_cascade)
horopter_discover_tests(test_cascade TIMEOUT 120 LABELS recognition)

# A real-data training run (LFW, 24x24, all 162 336 Haar features per stage):
# about 40 s on the 2-core machine, so it carries a label of its own. The
# sanitizer run leaves recognition_long out (scripts/test.sh), so that tree
# does not build it.
if(NOT HOROPTER_SANITIZE)
  add_executable(test_cascade_lfw test_cascade_lfw.cpp)
  target_link_libraries(test_cascade_lfw PRIVATE GTest::gtest GTest::gtest_main horopter::recognition opencv_objdetect)
  target_include_directories(test_cascade_lfw PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_cascade_lfw PRIVATE HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}")
  horopter_target_warnings(test_cascade_lfw)
  horopter_discover_tests(test_cascade_lfw TIMEOUT 600 LABELS recognition recognition_long COST 30)
endif()

# recognition: detection on the Solvay 1927 photograph (fetched from Debian's
# visp-images-data) and on a synthetic stereo pair of it with a verging rig;
# 3D landmark geometry: Monte Carlo NEES, error paths; with the sim, a poster
# rendered 2 m away.
set(_sources test_detector.cpp test_landmark3d.cpp)
set(_libs horopter::recognition)
if(TARGET horopter::sim)
  list(APPEND _sources test_landmark_sim.cpp ../sim/lsan_suppressions.cpp)
  list(APPEND _libs horopter::sim)
endif()
horopter_add_test(NAME test_recognition MODULE recognition SOURCES ${_sources} LIBS ${_libs})
horopter_eigen_gcc12_workaround(test_recognition)
target_compile_definitions(test_recognition PRIVATE
  HOROPTER_RECOGNITION_SCENE="${PROJECT_SOURCE_DIR}/examples/recognition/solvay_poster.json")

# The poster cascade committed in data/cascades (scripts/train-poster-cascade.sh)
# on 80 held-out frames of the long tour rendered by the sim in the test:
# recall and false positives per image (docs/results.md). A few minutes.
# Label recognition_long: not built for the sanitizer run, which leaves it out.
if(TARGET horopter::sim AND NOT HOROPTER_SANITIZE)
  add_executable(test_poster_cascade test_poster_cascade.cpp ../sim/lsan_suppressions.cpp)
  target_link_libraries(test_poster_cascade PRIVATE GTest::gtest GTest::gtest_main horopter::recognition horopter::sim)
  target_include_directories(test_poster_cascade PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_poster_cascade PRIVATE
    HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}"
    HOROPTER_LONG_TOUR_SCENE="${PROJECT_SOURCE_DIR}/examples/sim/scenes/long_tour.json"
    HOROPTER_POSTER_CASCADE="${PROJECT_SOURCE_DIR}/data/cascades/poster_long_tour.xml")
  horopter_target_warnings(test_poster_cascade)
  horopter_eigen_gcc12_workaround(test_poster_cascade)
  horopter_discover_tests(test_poster_cascade TIMEOUT 900 LABELS recognition_long COST 60)
endif()

# Gabor jets and the jet classifiers: the sinusoid, fast against direct
# convolution, the kernel's RBF form, model files and their error paths.
add_executable(test_jets test_gabor_jets.cpp test_jet_classifier.cpp)
target_link_libraries(test_jets PRIVATE GTest::gtest GTest::gtest_main horopter::recognition)
target_include_directories(test_jets PRIVATE ${PROJECT_SOURCE_DIR}/tests)
horopter_target_warnings(test_jets)
horopter_discover_tests(test_jets TIMEOUT 120 LABELS recognition)

# The second paper's protocol on the sim's recognition set: a small version in
# the default suite (recognition; all 208 training views, every 8th test view)
# and the full Tables 1-3 run under the label recognition_tables
# (docs/results.md, "Recognition: Tables 1-3").
if(TARGET horopter::sim)
  add_executable(test_jet_tables test_jet_tables.cpp ../sim/lsan_suppressions.cpp)
  target_link_libraries(test_jet_tables PRIVATE GTest::gtest GTest::gtest_main horopter::recognition horopter::sim)
  target_include_directories(test_jet_tables PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_jet_tables PRIVATE
    HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}"
    HOROPTER_SIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/sim/scenes")
  horopter_target_warnings(test_jet_tables)
  horopter_eigen_gcc12_workaround(test_jet_tables)
  gtest_discover_tests(test_jet_tables TEST_FILTER "JetTablesSmall.*" PROPERTIES TIMEOUT 300 LABELS recognition
    DISCOVERY_TIMEOUT 60)
  add_test(NAME JetTables.PaperProtocol COMMAND test_jet_tables --gtest_filter=JetTables.PaperProtocol)
  set_tests_properties(JetTables.PaperProtocol PROPERTIES LABELS recognition_tables TIMEOUT 3600)
  # OpenCV's digits.png (opencv-doc) split as OpenCV's digits.py sample; skipped without opencv-doc.
  add_test(NAME JetDigits.OpenCvDigitsSplit COMMAND test_jet_tables --gtest_filter=JetDigits.OpenCvDigitsSplit)
  set_tests_properties(JetDigits.OpenCvDigitsSplit PROPERTIES LABELS recognition_tables TIMEOUT 1200)
endif()
