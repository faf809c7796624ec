# Example programs: examples/<module>/CMakeLists.txt for each module that has some.
foreach(m IN LISTS HOROPTER_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()

# The programs' config round trip (label examples): --print-config written,
# --config read back, the same run with byte-identical outputs
# (tests/examples/config_round_trip.sh). Registered here, after the programs.
if(HOROPTER_BUILD_TESTS AND NOT HOROPTER_SANITIZE)
  set(_rt ${PROJECT_SOURCE_DIR}/tests/examples/config_round_trip.sh)
  foreach(_p IN ITEMS sim_render slam_run stereo_landmarks binocular_view)
    if(TARGET ${_p} AND (NOT _p STREQUAL "slam_run" OR TARGET sim_render))
      add_test(NAME ConfigRoundTrip.${_p}
        COMMAND bash ${_rt} ${_p} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${HOROPTER_DATA_CACHE})
      set_tests_properties(ConfigRoundTrip.${_p} PROPERTIES LABELS examples SKIP_RETURN_CODE 77 TIMEOUT 300)
    endif()
  endforeach()
endif()
