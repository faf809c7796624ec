find_package(GTest REQUIRED)
include(GoogleTest)

# Real data: tests/data holds the small files that are copied into the repo
# (see tests/data/README.md); scripts/fetch-data.sh unpacks the rest from
# Debian packages into HOROPTER_DATA_CACHE.
set(HOROPTER_DATA_CACHE "${PROJECT_SOURCE_DIR}/.cache/data" CACHE PATH
  "Folder where scripts/fetch-data.sh unpacks test data from Debian packages")

# horopter_add_test(NAME <exe> MODULE <module> SOURCES ... [LIBS ...])
# One GoogleTest executable; its tests are labelled with the module so that
# `ctest -L <module>` runs them.
function(horopter_add_test)
  cmake_parse_arguments(HT "" "NAME;MODULE" "SOURCES;LIBS" ${ARGN})
  add_executable(${HT_NAME} ${HT_SOURCES})
  target_link_libraries(${HT_NAME} PRIVATE GTest::gtest GTest::gtest_main ${HT_LIBS})
  target_include_directories(${HT_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${HT_NAME} PRIVATE
    HOROPTER_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HOROPTER_DATA_CACHE="${HOROPTER_DATA_CACHE}")
  horopter_target_warnings(${HT_NAME})
  gtest_discover_tests(${HT_NAME}
    PROPERTIES LABELS ${HT_MODULE}
    DISCOVERY_TIMEOUT 60)
endfunction()

# horopter_discover_tests(<exe> TIMEOUT <s> LABELS <a> <b> ... [COST <c>])
# gtest_discover_tests for a test executable whose tests carry several labels.
# gtest_discover_tests flattens a list given in PROPERTIES (LABELS "a;b"
# becomes LABELS a plus a property named b), so the labels are set by a script
# that ctest includes after the discovered tests. COST (about the seconds the
# slowest of its tests takes) makes `ctest -j` start these tests first: a
# fresh clone has no timing history, and a two-minute test started last
# would run alone at the end of the suite.
function(horopter_discover_tests target)
  cmake_parse_arguments(HD "" "TIMEOUT;COST" "LABELS;UNBUILT_LABELS" ${ARGN})
  if(NOT DEFINED HD_COST)
    set(HD_COST 0)
  endif()
  if(NOT HD_UNBUILT_LABELS)
    set(HD_UNBUILT_LABELS ${HD_LABELS})
  endif()
  gtest_discover_tests(${target} PROPERTIES TIMEOUT ${HD_TIMEOUT} DISCOVERY_TIMEOUT 60)
  # A target left out of `all` (EXCLUDE_FROM_ALL: test_slam_long) that was not
  # built shows as one test <target>_NOT_BUILT, disabled (ctest lists it as
  # "Not Run (Disabled)" instead of failing, also under `ctest -L slam`, whose
  # regex matches slam_long), with UNBUILT_LABELS (default: LABELS).
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake
    "if(DEFINED ${target}_TESTS)\n"
    "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${HD_LABELS}\" COST ${HD_COST})\n"
    "else()\n"
    "  set_tests_properties(${target}_NOT_BUILT PROPERTIES LABELS \"${HD_UNBUILT_LABELS}\" DISABLED TRUE)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
endfunction()

foreach(m IN LISTS HOROPTER_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()

# The horopter program's top level: the subcommand table with modules that
# were not built, --help, --version, the dispatch; the progress lines (label examples).
if(HOROPTER_BUILD_EXAMPLES)
  find_package(CLI11 CONFIG REQUIRED)
  horopter_add_test(NAME test_horopter_dispatch MODULE examples SOURCES apps/test_dispatch.cpp LIBS CLI11::CLI11)
  target_include_directories(test_horopter_dispatch PRIVATE ${PROJECT_SOURCE_DIR}/apps/horopter)
endif()

# Package test: install this build into a scratch prefix, then configure,
# build and run a small consumer project that uses
# find_package(horopter CONFIG REQUIRED COMPONENTS cga) (program consumer)
# and then COMPONENTS camera (program consumer_camera) and foveation
# (program consumer_foveation).
if(NOT HOROPTER_SANITIZE)
  set(_prefix ${PROJECT_BINARY_DIR}/consumer-test/prefix)
  set(_cbuild ${PROJECT_BINARY_DIR}/consumer-test/build)
  # code that links the compiled components must use their -march
  set(_consumer_flags "")
  if(HOROPTER_NATIVE_ARCH)
    set(_consumer_flags -DCMAKE_CXX_FLAGS=-march=native)
  endif()
  if("camera" IN_LIST HOROPTER_MODULES)
    list(APPEND _consumer_flags -DHOROPTER_CONSUMER_CAMERA=ON)
  endif()
  if("foveation" IN_LIST HOROPTER_MODULES)
    list(APPEND _consumer_flags -DHOROPTER_CONSUMER_FOVEATION=ON)
  endif()
  add_test(NAME package.install
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix})
  add_test(NAME package.consumer
    COMMAND ${CMAKE_COMMAND} -E env CMAKE_PREFIX_PATH=${_prefix}
      ${CMAKE_CTEST_COMMAND} --build-and-test
        ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${_cbuild}
        --build-generator ${CMAKE_GENERATOR}
        --build-options -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${_prefix}
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} ${_consumer_flags}
        --test-command ${_cbuild}/consumer)
  set_tests_properties(package.install PROPERTIES LABELS package FIXTURES_SETUP horopter_installed)
  set_tests_properties(package.consumer PROPERTIES LABELS package FIXTURES_REQUIRED horopter_installed
    FIXTURES_SETUP horopter_consumer_built)
  if("camera" IN_LIST HOROPTER_MODULES)
    add_test(NAME package.consumer_camera COMMAND ${_cbuild}/consumer_camera)
    set_tests_properties(package.consumer_camera PROPERTIES LABELS package
      FIXTURES_REQUIRED "horopter_installed;horopter_consumer_built")
  endif()
  if("foveation" IN_LIST HOROPTER_MODULES)
    add_test(NAME package.consumer_foveation COMMAND ${_cbuild}/consumer_foveation)
    set_tests_properties(package.consumer_foveation PROPERTIES LABELS package
      FIXTURES_REQUIRED "horopter_installed;horopter_consumer_built")
  endif()
endif()
