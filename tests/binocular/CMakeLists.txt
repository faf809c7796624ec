horopter_add_test(NAME test_binocular MODULE binocular
  SOURCES
    test_rig_horopter.cpp
    test_coordinates.cpp
    test_retinotopic.cpp
  LIBS horopter::binocular)
