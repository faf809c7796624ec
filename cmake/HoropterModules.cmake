# Helpers that every module uses, so that a new module is one call in
# src/<module>/CMakeLists.txt and nothing at the top level changes.

# Warning flags for the targets of this project (not exported to users).
function(horopter_target_warnings target)
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(HOROPTER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# GCC 12 reports false positives inside its own AVX-512 intrinsics when Eigen
# is compiled with -march=native (GCC bug 105593: "__Y may be used
# uninitialized"; array-bounds on 6-vectors). horopter_eigen_gcc12_workaround()
# silences exactly those two, only for GCC < 13, only on the target it is given
# (the slam module and the programs, tests and benchmarks built on it). In the
# -O1 sanitizer build the same false positive is reported as -Wuninitialized,
# which is silenced there only (the -O3 build keeps it: it found a real
# dangling Eigen expression during development).
function(horopter_eigen_gcc12_workaround target)
  set(_flags -Wno-maybe-uninitialized -Wno-array-bounds)
  if(HOROPTER_SANITIZE)
    list(APPEND _flags -Wno-uninitialized)
  endif()
  list(JOIN _flags "$<SEMICOLON>" _joined)
  target_compile_options(${target} PRIVATE
    "$<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:${_joined}>")
endfunction()

# horopter_add_module(NAME <m>
#   [SOURCES <cpp files>]             compiled part; none -> INTERFACE (header-only)
#   [MODULES <other modules>]         e.g. cga
#   [LIBS <imported targets>]         e.g. Eigen3::Eigen opencv_core
#   [PACKAGES "<find_package args>"]  one string per find_dependency() line, e.g. "Eigen3 3.4 NO_MODULE"
# )
# Defines horopter_<m> with ALIAS horopter::<m>, installs it in the export set
# of component <m> and writes the component file the package config includes.
function(horopter_add_module)
  cmake_parse_arguments(HM "" "NAME" "SOURCES;MODULES;LIBS;PACKAGES" ${ARGN})
  set(tgt horopter_${HM_NAME})
  if(HM_SOURCES)
    add_library(${tgt} ${HM_SOURCES})
    set(_scope PUBLIC)
    set_target_properties(${tgt} PROPERTIES POSITION_INDEPENDENT_CODE ON
      OUTPUT_NAME horopter_${HM_NAME})
    target_compile_features(${tgt} PUBLIC cxx_std_20)
    horopter_target_warnings(${tgt})
  else()
    add_library(${tgt} INTERFACE)
    set(_scope INTERFACE)
    target_compile_features(${tgt} INTERFACE cxx_std_20)
  endif()
  set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${HM_NAME})
  add_library(horopter::${HM_NAME} ALIAS ${tgt})
  target_include_directories(${tgt} ${_scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(dep IN LISTS HM_MODULES)
    target_link_libraries(${tgt} ${_scope} horopter::${dep})
  endforeach()
  if(HM_LIBS)
    target_link_libraries(${tgt} ${_scope} ${HM_LIBS})
  endif()

  install(TARGETS ${tgt} EXPORT horopter-${HM_NAME}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/horopter/${HM_NAME})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/horopter/${HM_NAME}
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/horopter)
  endif()
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/horopter/${HM_NAME}.hpp)
    install(FILES ${PROJECT_SOURCE_DIR}/include/horopter/${HM_NAME}.hpp
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/horopter)
  endif()
  install(EXPORT horopter-${HM_NAME}-targets NAMESPACE horopter::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/horopter)

  # Component file: other modules first, then this module's dependencies.
  set(_c "# Component ${HM_NAME} of horopter (generated).\n")
  string(APPEND _c "if(NOT TARGET horopter::${HM_NAME})\n")
  foreach(dep IN LISTS HM_MODULES)
    string(APPEND _c "  include(\"\${CMAKE_CURRENT_LIST_DIR}/horopter-${dep}-component.cmake\")\n")
  endforeach()
  foreach(pkg IN LISTS HM_PACKAGES)
    string(APPEND _c "  find_dependency(${pkg})\n")
  endforeach()
  string(APPEND _c "  include(\"\${CMAKE_CURRENT_LIST_DIR}/horopter-${HM_NAME}-targets.cmake\")\n")
  string(APPEND _c "endif()\n")
  file(WRITE ${PROJECT_BINARY_DIR}/horopter-${HM_NAME}-component.cmake "${_c}")
  install(FILES ${PROJECT_BINARY_DIR}/horopter-${HM_NAME}-component.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/horopter)
endfunction()

# Writes and installs horopterConfig.cmake and horopterConfigVersion.cmake.
function(horopter_write_package_config)
  configure_package_config_file(
    ${PROJECT_SOURCE_DIR}/cmake/horopterConfig.cmake.in
    ${PROJECT_BINARY_DIR}/horopterConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/horopter)
  write_basic_package_version_file(
    ${PROJECT_BINARY_DIR}/horopterConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES
    ${PROJECT_BINARY_DIR}/horopterConfig.cmake
    ${PROJECT_BINARY_DIR}/horopterConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/horopter)
endfunction()
