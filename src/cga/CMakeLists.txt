# The G(4,1) algebra core: header-only, standard library only.
horopter_add_module(NAME cga)
# horopter/error.hpp (the exception every module throws) ships with the core.
install(FILES ${PROJECT_SOURCE_DIR}/include/horopter/error.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/horopter)
# horopter/detail/atomic_file.hpp (complete-or-absent file writing) is shared by
# the modules that write files.
install(FILES ${PROJECT_SOURCE_DIR}/include/horopter/detail/atomic_file.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/horopter/detail)
