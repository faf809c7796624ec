# Short examples of the library API: examples/<module>/CMakeLists.txt for each
# module that has some. The perception programs are the horopter program's
# subcommands (apps/horopter); the tests below run both.
foreach(m IN LISTS HOROPTER_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()

# _horopter_case(<spec> <name var> <available var>): a test case "<needs>:<name>",
# <needs> a "+" list of modules (built ones: HOROPTER_MODULES) and targets
# (cga_demo, sim_pursuit, ...) that the case runs.
function(_horopter_case spec name_var ok_var)
  string(REPLACE ":" ";" _parts ${spec})
  list(GET _parts 0 _needs)
  list(GET _parts 1 _name)
  string(REPLACE "+" ";" _needs ${_needs})
  set(_ok ON)
  foreach(r IN LISTS _needs)
    if(r IN_LIST HOROPTER_ALL_MODULES)
      if(NOT r IN_LIST HOROPTER_MODULES OR NOT TARGET horopter)
        set(_ok OFF)
      endif()
    elseif(NOT TARGET ${r})
      set(_ok OFF)
    endif()
  endforeach()
  set(${name_var} ${_name} PARENT_SCOPE)
  set(${ok_var} ${_ok} PARENT_SCOPE)
endfunction()

# The programs' config round trip (label examples, also sanitized): --print-config written,
# --config read back, the same run with byte-identical outputs
# (tests/examples/config_round_trip.sh).
if(HOROPTER_BUILD_TESTS)
  set(_rt ${PROJECT_SOURCE_DIR}/tests/examples/config_round_trip.sh)
  foreach(_c IN ITEMS sim:horopter_sim slam+sim:horopter_slam stereo:horopter_stereo binocular:horopter_visual_space)
    _horopter_case(${_c} _n _ok)
    if(_ok)
      add_test(NAME ConfigRoundTrip.${_n}
        COMMAND bash ${_rt} ${_n} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${HOROPTER_DATA_CACHE})
      set_tests_properties(ConfigRoundTrip.${_n} PROPERTIES LABELS examples SKIP_RETURN_CODE 77 TIMEOUT 300)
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
    stereo:square_inf stereo:square_inf_chessboard stereo:square_huge
    stereo:calib_zero_baseline stereo:calib_not_rotation stereo:calib_reflection
    stereo:calib_focal stereo:calib_ok_control
    binocular:sgbm_negative binocular:sgbm_not_multiple binocular:grid_bins_huge
    sim:off_huge_count sim:scene_pixel_budget sim:scene_ok_control
    stereo:image_png_huge binocular:image_pgm_huge
    stereo:share_zero stereo:dmax_clamped_control stereo:calib_mispaired
    stereo:calib_mrpt_names_control stereo:calib_too_few_pairs
    sim:sim_frames_zero sim:sim_frames_negative sim:sim_first_past_end
    sim:sim_out_not_empty sim:sim_overwrite_not_sequence sim:sim_overwrite_control
    sim_pursuit:pursuit_camera sim_pursuit:pursuit_out_not_empty foveation_loop:foveation_frames_zero
    binocular:binocular_focal_inf binocular:binocular_cx_nan
    slam+sim+recognition:landmark_cascade_missing slam+sim+recognition:landmark_cascade_malformed
    slam:slam_frames_zero slam:slam_max_features_zero
    sim:scene_cx_huge sim:scene_fx_tiny sim:scene_depth_range
    binocular:retina_missing_image binocular:retina_not_an_image binocular:retina_size_huge
    binocular:retina_empty_folder binocular:retina_same_stem
    binocular:retina_fovea_outside binocular:retina_alpha_zero
    recognition:recognize_missing_model recognition:landmarks_scale_factor
    recognition:locate_missing_calib recognition+sim:locate_pose_rows
    cga:horopter_unknown_subcommand cga:horopter_no_subcommand)
  foreach(_c IN LISTS _bad_cases)
    _horopter_case(${_c} _n _ok)
    if(_n MATCHES "^horopter_" AND TARGET horopter)
      set(_ok ON)  # the top level of the program: any module list
    endif()
    if(_ok)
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
  foreach(_c IN ITEMS cga_demo:cga_demo cga:horopter_help sim:horopter_sim slam+sim:horopter_slam
                      stereo:horopter_stereo binocular:horopter_visual_space binocular:horopter_retina
                      foveation_loop:foveation_loop sim_pursuit:sim_pursuit recognition:horopter_landmarks
                      recognition+sim:horopter_landmarks_locate recognition:horopter_recognize
                      poster_textures:poster_textures)
    _horopter_case(${_c} _p _ok)
    if(_p STREQUAL "horopter_help" AND TARGET horopter)
      set(_ok ON)
    endif()
    if(_ok)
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

# `horopter landmarks` and `horopter recognize` end to end and their error
# paths (tests/examples/landmarks.sh, tests/examples/recognize.sh).
if(HOROPTER_BUILD_TESTS AND "recognition" IN_LIST HOROPTER_MODULES)
  add_test(NAME HoropterLandmarks.EndToEndAndErrors
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/landmarks.sh $<TARGET_FILE:horopter> ${HOROPTER_DATA_CACHE})
  set_tests_properties(HoropterLandmarks.EndToEndAndErrors PROPERTIES LABELS "recognition;examples" SKIP_RETURN_CODE 77
    TIMEOUT 120)
  if(NOT HOROPTER_SANITIZE)
    add_test(NAME HoropterRecognize.EndToEndAndErrors
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/recognize.sh $<TARGET_FILE:horopter>)
    set_tests_properties(HoropterRecognize.EndToEndAndErrors PROPERTIES LABELS "recognition;examples" TIMEOUT 120)
  endif()
endif()
