# Foveation: the wide/narrow camera geometry of Ude & Asfour (2008, Sec. 2,
# Eqs. 1-8) on camera's model, the narrow depth from the wide stereo pair
# (stereo's triangulation), the object window of constant size (Sec. 3) and
# the wide-view tracker (docs/foveation.md). OpenCV (imgproc for the warp,
# the tracker's colour model and moments) + Eigen; it does not depend on sim.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
horopter_add_module(NAME foveation
  SOURCES
    stereo_depth.cpp
    ellipse.cpp
    window.cpp
    tracker.cpp
    gaze.cpp
  MODULES cga camera stereo
  LIBS Eigen3::Eigen opencv_core opencv_imgproc
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc")
