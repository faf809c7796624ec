# Recognition: the Viola–Jones landmarks of the paper (Secs. 4.2–4.3).
# Cascade detection on a stereo pair (cv::CascadeClassifier, HAAR and LBP)
# searched along the epipolar band, and the landmark's 3D geometry with
# covariance (stereo's Canny points, ZNCC, triangulation and landmark
# geometry). The cascade_* part is Horopter's own cascade trainer (OpenCV 4
# ships no opencv_traincascade): features, Gentle AdaBoost, the attentional
# cascade with negative bootstrapping, positive-sample synthesis and the
# writer of OpenCV's cascade XML that cv::CascadeClassifier loads. The
# gabor_jets / jet_* part is view-based object recognition (Gabor jets, the
# jet kernel, the multi-class SVM of cv::ml, nearest neighbour).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d objdetect ml)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(_cascade_sources
  cascade_features.cpp
  cascade_model.cpp
  cascade_boost.cpp
  cascade_trainer.cpp
  cascade_xml.cpp
  cascade_samples.cpp)
horopter_add_module(NAME recognition
  SOURCES
    ${_cascade_sources}
    detector.cpp
    landmark3d.cpp
    landmark.cpp
    gabor_jets.cpp
    jet_similarity.cpp
    jet_classifier.cpp
    jet_evaluation.cpp
  MODULES cga camera stereo
  LIBS Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_objdetect opencv_ml
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc imgcodecs calib3d objdetect ml")
# The cascade evaluator must reproduce cv::CascadeClassifier's float
# arithmetic bit for bit: no fused multiply-adds (-march=native has FMA).
set_source_files_properties(${_cascade_sources} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# The 6x6 / 7x7 covariance products trip GCC 12's AVX-512 false positives (see HoropterModules.cmake).
horopter_eigen_gcc12_workaround(horopter_recognition)
# Horopter's own cascades (data/cascades, installed to share/horopter/cascades)
# are found by name (recognition::resolve_cascade).
set_property(SOURCE detector.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  HOROPTER_INSTALLED_CASCADE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/horopter/cascades"
  HOROPTER_SOURCE_CASCADE_DIR="${PROJECT_SOURCE_DIR}/data/cascades")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/cascades/ DESTINATION ${CMAKE_INSTALL_DATADIR}/horopter/cascades
  FILES_MATCHING PATTERN "*.xml")
