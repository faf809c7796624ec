# Example programs: examples/<module>/CMakeLists.txt for each module that has some.
foreach(m IN LISTS HOROPTER_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()

# The programs' config round trip (label examples, also sanitized): --print-config written,
# --config read back, the same run with byte-identical outputs
# (tests/examples/config_round_trip.sh). Registered here, after the programs.
if(HOROPTER_BUILD_TESTS)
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
# These and the round trips run in the sanitizer build too (scripts/test.sh
# --sanitize): the programs under ASan + UBSan, where any report fails them.
if(HOROPTER_BUILD_TESTS)
  set(_bad ${PROJECT_SOURCE_DIR}/tests/examples/bad_input.sh)
  set(_bad_cases
    stereo_landmarks:square_inf stereo_landmarks:square_inf_chessboard stereo_landmarks:square_huge
    stereo_landmarks:calib_zero_baseline stereo_landmarks:calib_not_rotation stereo_landmarks:calib_reflection
    stereo_landmarks:calib_focal stereo_landmarks:calib_ok_control
    binocular_view:sgbm_negative binocular_view:sgbm_not_multiple binocular_view:grid_bins_huge
    sim_render:off_huge_count sim_render:scene_pixel_budget sim_render:scene_ok_control
    stereo_landmarks:image_png_huge binocular_view:image_pgm_huge
    stereo_landmarks:share_zero stereo_landmarks:dmax_clamped_control stereo_landmarks:calib_mispaired
    stereo_landmarks:calib_mrpt_names_control stereo_landmarks:calib_too_few_pairs
    sim_render:sim_frames_zero sim_render:sim_frames_negative sim_render:sim_first_past_end
    sim_render:sim_out_not_empty sim_render:sim_overwrite_not_sequence sim_render:sim_overwrite_control
    sim_pursuit:pursuit_camera foveation_loop:foveation_frames_zero
    binocular_view:binocular_focal_inf binocular_view:binocular_cx_nan
    slam_run:landmark_cascade_missing slam_run:landmark_cascade_malformed
    slam_run:slam_frames_zero slam_run:slam_max_features_zero
    sim_render:scene_cx_huge sim_render:scene_fx_tiny sim_render:scene_depth_range)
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

# Each program once on a small real input (tests/examples/program_runs.sh;
# label examples, sanitized too), and with HOROPTER_VALGRIND the same runs
# under valgrind's memcheck (label valgrind: scripts/test.sh --valgrind, a
# build at the default -march, since valgrind 3.19 has no AVX-512).
if(HOROPTER_BUILD_TESTS)
  set(_runs ${PROJECT_SOURCE_DIR}/tests/examples/program_runs.sh)
  if(HOROPTER_VALGRIND)
    find_program(HOROPTER_VALGRIND_EXE valgrind REQUIRED)
    set(_vg "${HOROPTER_VALGRIND_EXE} --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite")
    string(APPEND _vg " --suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/valgrind.supp --num-callers=30")
  endif()
  foreach(_p IN ITEMS cga_demo sim_render slam_run stereo_landmarks binocular_view foveation_loop sim_pursuit
                      cascade_tool detect_landmarks poster_textures)
    if(TARGET ${_p} AND (NOT _p MATCHES "^(slam_run|detect_landmarks)$" OR TARGET sim_render))
      add_test(NAME ProgramRun.${_p}
        COMMAND bash ${_runs} ${_p} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${HOROPTER_DATA_CACHE})
      set_tests_properties(ProgramRun.${_p} PROPERTIES LABELS examples SKIP_RETURN_CODE 77 TIMEOUT 300)
      if(HOROPTER_VALGRIND)
        add_test(NAME Valgrind.${_p}
          COMMAND bash ${_runs} ${_p} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${HOROPTER_DATA_CACHE})
        set_tests_properties(Valgrind.${_p} PROPERTIES LABELS valgrind SKIP_RETURN_CODE 77 TIMEOUT 1500
          ENVIRONMENT "HOROPTER_RUN_WRAPPER=${_vg}")
      endif()
    endif()
  endforeach()
endif()
