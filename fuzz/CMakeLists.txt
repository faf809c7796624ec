# Fuzz targets of the parsers (docs/fuzzing.md). Each <name>.cpp defines
# LLVMFuzzerTestOneInput for one parser; corpus/<name>/ holds its seeds and
# every input that once was a finding.
#  - With the tests (HOROPTER_BUILD_TESTS): fuzz_<name>_replay, the target
#    with replay_main.cpp, run by CTest on the corpus (label fuzz).
#  - With HOROPTER_FUZZ=ON (clang): fuzz_<name>, the libFuzzer program
#    (scripts/fuzz.sh builds and runs them).

function(horopter_fuzz_target name)
  cmake_parse_arguments(HF "" "" "MODULES" ${ARGN})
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
  endif()
  if(HOROPTER_BUILD_TESTS AND NOT HOROPTER_FUZZ)
    add_executable(fuzz_${name}_replay ${name}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${_mods})
    horopter_target_warnings(fuzz_${name}_replay)
    horopter_eigen_gcc12_workaround(fuzz_${name}_replay)
    add_test(NAME fuzz.${name} COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endfunction()

horopter_fuzz_target(scene_json MODULES sim)
horopter_fuzz_target(options_json MODULES slam stereo)
horopter_fuzz_target(stereo_calibration MODULES camera)
horopter_fuzz_target(slam_map MODULES slam)
horopter_fuzz_target(sequence_files MODULES camera slam)
horopter_fuzz_target(mesh MODULES sim)
horopter_fuzz_target(cascade_xml MODULES recognition)
horopter_fuzz_target(pfm MODULES sim)
horopter_fuzz_target(image_header MODULES stereo)
