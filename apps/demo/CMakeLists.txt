# horopter demo: the end-to-end perception demo (docs/demo.md).
#   horopter_demo_lib  STATIC: all of the demo's code, horopter::programs::demo
#                      (demo.hpp); linked into the `horopter` program
#                      (apps/horopter), which runs it as `horopter demo`.
# The demo's scene (demo_scene.json) is compiled in: CMake turns it into the
# generated header demo_scene_text.hpp (a raw string literal), so that the
# demo needs no file at run time besides the poster cascade
# (data/cascades/poster_long_tour.xml, found by name like every cascade:
# HOROPTER_CASCADE_DIR, the installed share/horopter/cascades, the source
# tree) and, for the 3D view, Debian's libjs-three (copied into the report).
# Needs every module but stereo-only builds: sim, slam, recognition,
# foveation, binocular.
if(NOT (TARGET horopter::sim AND TARGET horopter::slam AND TARGET horopter::recognition
        AND TARGET horopter::foveation AND TARGET horopter::binocular))
  message(STATUS "horopter demo: not built (needs the modules sim, slam, recognition, foveation, binocular)")
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)  # the tour is rendered on a second thread

set(_scene ${CMAKE_CURRENT_SOURCE_DIR}/demo_scene.json)
set(_scene_hpp ${CMAKE_CURRENT_BINARY_DIR}/generated/demo_scene_text.hpp)
add_custom_command(OUTPUT ${_scene_hpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${_scene} -DOUT=${_scene_hpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${_scene} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding the demo scene (demo_scene.json)")

# The Debian package whose three.min.js and OrbitControls.js the report copies.
set(HOROPTER_THREE_JS_DIR "/usr/share/javascript/three" CACHE PATH
  "libjs-three's folder (three.min.js, examples/js/controls/OrbitControls.js) for the demo's 3D view")

add_library(horopter_demo_lib STATIC demo.cpp demo_scene.cpp demo_stages.cpp demo_report.cpp ${_scene_hpp})
target_include_directories(horopter_demo_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${PROJECT_SOURCE_DIR}/support)
if(TARGET horopter_support_foveation)
  target_link_libraries(horopter_demo_lib PRIVATE horopter_support_foveation)
else()  # support/ is configured only with tests or benchmarks
  target_sources(horopter_demo_lib PRIVATE ${PROJECT_SOURCE_DIR}/support/foveation_loop.cpp)
endif()
target_link_libraries(horopter_demo_lib
  PUBLIC horopter::sim horopter::slam horopter::recognition horopter::foveation horopter::binocular
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs Threads::Threads)
target_compile_definitions(horopter_demo_lib PRIVATE HOROPTER_THREE_JS_DIR="${HOROPTER_THREE_JS_DIR}")
horopter_target_warnings(horopter_demo_lib)
horopter_eigen_gcc12_workaround(horopter_demo_lib)

# The demo's test (label integration): a whole run into a fresh folder,
# every file present and every figure of summary.json inside its bound
# (tests/demo/check_demo.py; not in the sanitizer build, where the run is
# far over its 120 s bound); the report in headless Chromium
# (tests/apps/check_report.py: every image loaded, the 3D view drawn, a
# screenshot that is not blank; on the run's folder); and the bad-input cases
# (labels integration and examples, sanitized too). The tests run
# `horopter demo` (the target is defined after this folder: generator expressions).
if(HOROPTER_BUILD_TESTS)
  # the interpreter the top level pins (Debian's /usr/bin/python3: python3-pil for the screenshot check)
  if(Python_Interpreter_FOUND AND NOT HOROPTER_SANITIZE)
    add_test(NAME Demo.RunsAndMeetsItsBounds
      COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/demo/check_demo.py run ${PROJECT_BINARY_DIR}/demo-test
              $<TARGET_FILE:horopter> demo)
    set_tests_properties(Demo.RunsAndMeetsItsBounds PROPERTIES LABELS integration TIMEOUT 600 COST 120
      FIXTURES_SETUP horopter_demo_report)
    add_test(NAME Demo.ReportInBrowser
      COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/apps/check_report.py
              ${PROJECT_BINARY_DIR}/demo-test/out/index.html ${PROJECT_BINARY_DIR}/demo-test/screenshot.png)
    set_tests_properties(Demo.ReportInBrowser PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77
      FIXTURES_REQUIRED horopter_demo_report)
  endif()
  # The scene document: the set-ups, the recognition cameras' aim, bad documents.
  find_package(GTest REQUIRED)  # imported targets are per folder
  include(GoogleTest)
  horopter_add_test(NAME test_demo_scene MODULE examples
    SOURCES ${PROJECT_SOURCE_DIR}/tests/demo/test_demo_scene.cpp ${PROJECT_SOURCE_DIR}/tests/sim/lsan_suppressions.cpp
    LIBS horopter_demo_lib)
  if(Python_Interpreter_FOUND)
    add_test(NAME Demo.BadInput
      COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/demo/check_demo.py bad-input
              ${PROJECT_BINARY_DIR}/demo-test-bad $<TARGET_FILE:horopter> demo)
    set_tests_properties(Demo.BadInput PROPERTIES LABELS "integration;examples" TIMEOUT 60)
  endif()
endif()
