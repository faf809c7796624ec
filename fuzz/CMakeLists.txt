# Fuzz targets of the parsers (docs/fuzzing.md). Each <name>.cpp defines
# LLVMFuzzerTestOneInput for one parser; corpus/<name>/ holds its seeds and
# every input that once was a finding.
#  - With the tests (HOROPTER_BUILD_TESTS): fuzz_<name>_replay, the target
#    with replay_main.cpp, run by CTest on the corpus (label fuzz).
#  - With HOROPTER_FUZZ=ON (clang): fuzz_<name>, the libFuzzer program
#    (scripts/fuzz.sh builds and runs them).

set(HOROPTER_FUZZ_RUNS 20000 CACHE STRING "Mutations per target in the CI run of the libFuzzer targets (label libfuzzer)")

# The replay driver's main, compiled once for every fuzz_<name>_replay.
if(HOROPTER_BUILD_TESTS AND NOT HOROPTER_FUZZ)
  add_library(horopter_fuzz_replay_main OBJECT replay_main.cpp)
  target_compile_features(horopter_fuzz_replay_main PRIVATE cxx_std_20)
  horopter_target_warnings(horopter_fuzz_replay_main)
endif()

function(horopter_fuzz_target name)
  cmake_parse_arguments(HF "NOT_IN_CI" "" "MODULES" ${ARGN})
  set(_mods "")
  foreach(m IN LISTS HF_MODULES)
    if(NOT m IN_LIST HOROPTER_MODULES)
      return()  # a module that is not built: no target
    endif()
    list(APPEND _mods horopter::${m})
  endforeach()
  if(HOROPTER_FUZZ)
    add_executable(fuzz_${name} ${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${_mods})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    horopter_target_warnings(fuzz_${name})
    horopter_eigen_gcc12_workaround(fuzz_${name})
    # CI's short deterministic run (label libfuzzer, scripts/fuzz.sh --ci):
    # HOROPTER_FUZZ_RUNS mutations from the committed corpus with seed 1.
    # New inputs go to the build folder (the first corpus folder is the one
    # libFuzzer writes to), artifacts to findings/<name>/.
    # NOT_IN_CI: the targets whose parser is OpenCV's cv::FileStorage (the
    # calibration, cascade and jet-model readers): a 20000-run CI pass meets
    # crashes and hangs inside OpenCV 4.6's YAML/XML/base64 parsers that the
    # project cannot all check for beforehand (docs/fuzzing.md, "Crashes and
    # hangs inside OpenCV"; inputs in fuzz/known-opencv-failures/, outside
    # the corpus). They are fuzzed on demand by scripts/fuzz.sh and their
    # corpora replayed by the test suite (label fuzz).
    if(HF_NOT_IN_CI)
      return()
    endif()
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/ci-corpus/${name})
    set(_findings ${CMAKE_CURRENT_BINARY_DIR}/findings/${name})
    file(MAKE_DIRECTORY ${_work} ${_findings})
    add_test(NAME libfuzzer.${name}
      COMMAND fuzz_${name} -runs=${HOROPTER_FUZZ_RUNS} -seed=1 -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10
        -print_final_stats=1 -artifact_prefix=${_findings}/ ${_work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(libfuzzer.${name} PROPERTIES LABELS libfuzzer TIMEOUT 300
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
  if(HOROPTER_BUILD_TESTS AND NOT HOROPTER_FUZZ)
    add_executable(fuzz_${name}_replay ${name}.cpp $<TARGET_OBJECTS:horopter_fuzz_replay_main>)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${_mods})
    horopter_target_warnings(fuzz_${name}_replay)
    horopter_eigen_gcc12_workaround(fuzz_${name}_replay)
    add_test(NAME fuzz.${name} COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endfunction()

horopter_fuzz_target(scene_json MODULES sim)
horopter_fuzz_target(options_json MODULES slam stereo)
horopter_fuzz_target(stereo_calibration MODULES camera NOT_IN_CI)
horopter_fuzz_target(slam_map MODULES slam)
horopter_fuzz_target(sequence_files MODULES camera slam)
horopter_fuzz_target(mesh MODULES sim)
horopter_fuzz_target(cascade_xml MODULES recognition NOT_IN_CI)
horopter_fuzz_target(jet_model MODULES recognition NOT_IN_CI)
horopter_fuzz_target(pfm MODULES sim)
horopter_fuzz_target(image_header MODULES stereo)
