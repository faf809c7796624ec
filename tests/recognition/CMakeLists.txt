# recognition: detection on the Solvay 1927 photograph (fetched from Debian's
# visp-images-data) and on a synthetic stereo pair of it with a verging rig.
horopter_add_test(NAME test_recognition MODULE recognition
  SOURCES
    test_detector.cpp
  LIBS horopter::recognition)
