# One Google Benchmark program per module: bench/bench_<module>.cpp.
# Not built by the default build (the top level adds this folder
# EXCLUDE_FROM_ALL; no test runs them): the target `benchmarks` builds them all.
#   cmake --build build --target benchmarks
#   ./build/bench/bench_cga --benchmark_format=json
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
foreach(m IN LISTS HOROPTER_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_${m}.cpp)
    add_executable(bench_${m} bench_${m}.cpp)
    target_link_libraries(bench_${m} PRIVATE horopter::${m} benchmark::benchmark Eigen3::Eigen)
    horopter_target_warnings(bench_${m})
  endif()
endforeach()
# bench_slam shares the simulated rig of the slam tests (support/slam_point_sim.hpp).
if(TARGET bench_slam)
  target_link_libraries(bench_slam PRIVATE horopter_support_slam)
  horopter_eigen_gcc12_workaround(bench_slam)
endif()
if(TARGET bench_recognition)
  horopter_eigen_gcc12_workaround(bench_recognition)
endif()
# The Gabor-jet recognizer (a program of its own: bench_recognition renders sim scenes).
if(TARGET horopter::recognition)
  add_executable(bench_recognition_jets bench_recognition_jets.cpp)
  target_link_libraries(bench_recognition_jets PRIVATE horopter::recognition benchmark::benchmark)
  horopter_target_warnings(bench_recognition_jets)
endif()
# The poster cascade's pair is rendered by the sim from the long tour.
if(TARGET bench_recognition AND TARGET horopter::sim)
  target_link_libraries(bench_recognition PRIVATE horopter::sim)
  target_compile_definitions(bench_recognition PRIVATE
    HOROPTER_LONG_TOUR_SCENE="${PROJECT_SOURCE_DIR}/examples/sim/scenes/long_tour.json"
    HOROPTER_POSTER_CASCADE="${PROJECT_SOURCE_DIR}/data/cascades/poster_long_tour.xml")
endif()
# bench_sim loads the corridor scene from the source tree.
if(TARGET bench_sim)
  target_compile_definitions(bench_sim PRIVATE HOROPTER_SIM_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/sim/scenes")
endif()

# The compile-time probe of the algebra core (docs/benchmarks.md): one TU that
# uses every operation. Time it with
#   ninja -C build -t commands bench/CMakeFiles/cga_all_ops.dir/cga_all_ops.cpp.o
if(TARGET horopter::cga)
  add_library(cga_all_ops OBJECT cga_all_ops.cpp)
  target_link_libraries(cga_all_ops PRIVATE horopter::cga)
  horopter_target_warnings(cga_all_ops)
endif()
# bench_foveation renders its frames with the sim (support/foveation_loop.hpp).
if(TARGET bench_foveation)
  target_link_libraries(bench_foveation PRIVATE horopter_support_foveation)
  target_compile_definitions(bench_foveation PRIVATE
    HOROPTER_FOVEATION_SCENE="${PROJECT_SOURCE_DIR}/examples/foveation/scenes/fixed_scenario.json")
endif()

# Every benchmark program and the compile-time probe: `cmake --build build --target benchmarks`.
set(_horopter_bench_targets "")
set(_candidates bench_recognition_jets cga_all_ops)
foreach(m IN LISTS HOROPTER_MODULES)
  list(APPEND _candidates bench_${m})
endforeach()
foreach(t IN LISTS _candidates)
  if(TARGET ${t})
    list(APPEND _horopter_bench_targets ${t})
  endif()
endforeach()
add_custom_target(benchmarks)
add_dependencies(benchmarks ${_horopter_bench_targets})
