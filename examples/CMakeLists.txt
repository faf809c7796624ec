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

# Bad input to the programs (label examples): exit status 1 and one line on
# stderr naming the problem, no output written (tests/examples/bad_input.sh).
if(HOROPTER_BUILD_TESTS AND NOT HOROPTER_SANITIZE)
  set(_bad ${PROJECT_SOURCE_DIR}/tests/examples/bad_input.sh)
  set(_bad_cases
    stereo_landmarks:square_inf stereo_landmarks:square_inf_chessboard stereo_landmarks:square_huge
    stereo_landmarks:calib_zero_baseline stereo_landmarks:calib_not_rotation stereo_landmarks:calib_reflection
    stereo_landmarks:calib_focal stereo_landmarks:calib_ok_control
    binocular_view:sgbm_negative binocular_view:sgbm_not_multiple binocular_view:grid_bins_huge
    sim_render:off_huge_count sim_render:scene_pixel_budget sim_render:scene_ok_control
    stereo_landmarks:image_png_huge binocular_view:image_pgm_huge
    slam_run:landmark_cascade_missing slam_run:landmark_cascade_malformed)
  foreach(_c IN LISTS _bad_cases)
    string(REPLACE ":" ";" _pc ${_c})
    list(GET _pc 0 _p)
    list(GET _pc 1 _n)
    if(TARGET ${_p})
      add_test(NAME BadInput.${_n} COMMAND bash ${_bad} ${_n} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${HOROPTER_DATA_CACHE})
      set_tests_properties(BadInput.${_n} PROPERTIES LABELS examples SKIP_RETURN_CODE 77 TIMEOUT 60)
    endif()
  endforeach()
endif()
