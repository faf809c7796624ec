find_package(CLI11 CONFIG REQUIRED)
add_executable(sim_render sim_render.cpp)
target_link_libraries(sim_render PRIVATE horopter::sim CLI11::CLI11)
# Default for ${HOROPTER_DATA_CACHE} in scene files (overridden by the
# environment variable HOROPTER_DATA_CACHE or --data-cache).
target_compile_definitions(sim_render PRIVATE
  HOROPTER_DEFAULT_DATA_CACHE="${PROJECT_SOURCE_DIR}/.cache/data")
horopter_target_warnings(sim_render)

# bench/bench_sim.cpp loads the corridor scene from the source tree (the
# bench folder is configured before this one, so the target exists here).
if(TARGET bench_sim)
  target_compile_definitions(bench_sim PRIVATE
    HOROPTER_SIM_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
endif()
