find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(sim_render sim_render.cpp)
target_link_libraries(sim_render PRIVATE horopter::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
# Default for ${HOROPTER_DATA_CACHE} in scene files (overridden by the
# environment variable HOROPTER_DATA_CACHE or --data-cache).
target_compile_definitions(sim_render PRIVATE
  HOROPTER_DEFAULT_DATA_CACHE="${PROJECT_SOURCE_DIR}/.cache/data")
horopter_target_warnings(sim_render)

add_executable(sim_pursuit sim_pursuit.cpp)
target_link_libraries(sim_pursuit PRIVATE horopter::sim CLI11::CLI11)
horopter_target_warnings(sim_pursuit)
