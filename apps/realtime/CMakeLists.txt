# horopter realtime: the whole system per frame over a sequence rendered into
# memory first (docs/benchmarks.md, "Real time").
#   horopter_realtime_lib  STATIC: the pipeline (pipeline.hpp) and
#                          horopter::programs::realtime (realtime.hpp), linked
#                          into the `horopter` program as `horopter realtime`.
# Uses the demo's scene (horopter_demo_lib's load_demo_scene) and the shared
# gaze loop (support/foveation_loop.hpp, compiled into horopter_demo_lib).
if(NOT TARGET horopter_demo_lib)
  message(STATUS "horopter realtime: not built (needs horopter_demo_lib)")
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(Threads REQUIRED)  # the second thread of the pipeline

add_library(horopter_realtime_lib STATIC pipeline.cpp realtime.cpp)
target_include_directories(horopter_realtime_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/support)
target_link_libraries(horopter_realtime_lib
  PUBLIC horopter_demo_lib
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json opencv_imgproc Threads::Threads)
horopter_target_warnings(horopter_realtime_lib)
horopter_eigen_gcc12_workaround(horopter_realtime_lib)

# The pipeline's benchmark (bench/bench_pipeline.cpp: the pipeline against
# its serial, paper-literal form in the same run). Like bench/'s programs not
# part of `all`: `cmake --build build --target benchmarks` builds it.
if(HOROPTER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_pipeline EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/bench/bench_pipeline.cpp)
  if(TARGET benchmarks)
    add_dependencies(benchmarks bench_pipeline)
  endif()
  target_link_libraries(bench_pipeline PRIVATE horopter_realtime_lib benchmark::benchmark)
  horopter_target_warnings(bench_pipeline)
  horopter_eigen_gcc12_workaround(bench_pipeline)
endif()

# Tests: the predicted-region sensing against the full pass on rendered
# frames, the pipeline on 60 frames (label integration), the subcommand's
# output and bad input.
if(HOROPTER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  horopter_add_test(NAME test_realtime MODULE integration
    SOURCES ${PROJECT_SOURCE_DIR}/tests/realtime/test_realtime.cpp ${PROJECT_SOURCE_DIR}/tests/sim/lsan_suppressions.cpp
    LIBS horopter_realtime_lib)
  target_compile_definitions(test_realtime PRIVATE HOROPTER_PROGRAM="$<TARGET_FILE:horopter>")
endif()
