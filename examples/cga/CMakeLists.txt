add_executable(cga_demo cga_demo.cpp)
target_link_libraries(cga_demo PRIVATE horopter::cga)
horopter_target_warnings(cga_demo)
