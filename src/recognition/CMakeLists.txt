# Recognition: the Viola–Jones landmark detector of the paper (Sec. 4.2).
# The cascade_* part is Horopter's own cascade trainer (OpenCV 4 ships no
# opencv_traincascade): features, Gentle AdaBoost, the attentional cascade
# with negative bootstrapping, positive-sample synthesis and the writer of
# OpenCV's cascade XML that cv::CascadeClassifier loads. OpenCV.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect)
set(_cascade_sources
  cascade_features.cpp
  cascade_model.cpp
  cascade_boost.cpp
  cascade_trainer.cpp
  cascade_xml.cpp
  cascade_samples.cpp)
horopter_add_module(NAME recognition
  SOURCES ${_cascade_sources}
  LIBS opencv_core opencv_imgproc opencv_imgcodecs opencv_objdetect
  PACKAGES "OpenCV 4 COMPONENTS core imgproc imgcodecs objdetect")
# The cascade evaluator must reproduce cv::CascadeClassifier's float
# arithmetic bit for bit: no fused multiply-adds (-march=native has FMA).
set_source_files_properties(${_cascade_sources} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
