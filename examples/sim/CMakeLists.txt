find_package(CLI11 CONFIG REQUIRED)
# sim_pursuit: the sim's driven head pursuing a moving object (a short
# example of the sim's API; scenes are rendered by `horopter sim`).
add_executable(sim_pursuit sim_pursuit.cpp)
target_link_libraries(sim_pursuit PRIVATE horopter::sim CLI11::CLI11)
horopter_target_warnings(sim_pursuit)
