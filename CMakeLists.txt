cmake_minimum_required(VERSION 3.25)

project(horopter
  VERSION 0.1.0
  DESCRIPTION "Conformal geometric algebra perception for humanoid robots"
  LANGUAGES CXX)

# Tests, benchmarks and examples are built by default only when Horopter is the
# top-level project (not when it is pulled in with add_subdirectory/FetchContent).
if(PROJECT_IS_TOP_LEVEL)
  set(_horopter_top ON)
else()
  set(_horopter_top OFF)
endif()
option(HOROPTER_BUILD_TESTS "Build the GoogleTest suites" ${_horopter_top})
option(HOROPTER_BUILD_BENCH "Build the Google Benchmark programs" ${_horopter_top})
option(HOROPTER_BUILD_EXAMPLES "Build the example programs" ${_horopter_top})
option(HOROPTER_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(HOROPTER_NATIVE_ARCH "Compile everything with -march=native" OFF)
option(HOROPTER_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(HOROPTER_VALGRIND "Register the example programs' runs under valgrind memcheck (ctest label valgrind; scripts/test.sh --valgrind)" OFF)
option(HOROPTER_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; instruments everything with ASan+UBSan)" OFF)

# The Python package (python/, docs/python.md): on when pybind11 and the
# Python headers are found. Debian's /usr/bin/python3 is the interpreter
# pybind11-dev, python3-numpy and python3-pytest are built for, so it is the
# default whatever python3 comes first on PATH (pass -DPython_EXECUTABLE=...
# to build for another one that has pybind11 and NumPy).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the horopter Python package")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND AND NOT HOROPTER_SANITIZE)
  set(_horopter_python_default ON)
else()
  set(_horopter_python_default OFF)
endif()
option(HOROPTER_BUILD_PYTHON "Build the Python package horopter (pybind11)" ${_horopter_python_default})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(HoropterModules)

if(HOROPTER_NATIVE_ARCH)
  # Applies to every target of this build. Code that links the compiled
  # components must use the same -march (Eigen's alignment depends on it).
  add_compile_options(-march=native)
endif()
if(HOROPTER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HOROPTER_FUZZ=ON needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14 (scripts/fuzz.sh)")
  endif()
  # Coverage instrumentation for libFuzzer in every target; the fuzz targets
  # add the fuzzer's main (-fsanitize=fuzzer) when they link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(HOROPTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# The modules, in dependency order. Each one lives in src/<module>/ (its
# CMakeLists.txt defines the target with horopter_add_module) and its headers
# in include/horopter/<module>/ (docs/architecture.md). A new module is added
# to this list when its folder is.
set(HOROPTER_ALL_MODULES cga camera binocular stereo sim slam foveation recognition)
# "all" (the default) stays all when modules are added: a build folder
# configured before a module existed gets it on its next configure.
set(HOROPTER_ENABLE_MODULES "all" CACHE STRING
  "Modules to build: all, or a subset of: ${HOROPTER_ALL_MODULES}; e.g. -DHOROPTER_ENABLE_MODULES=cga for the algebra alone")
if(HOROPTER_ENABLE_MODULES STREQUAL "all")
  set(_horopter_enabled ${HOROPTER_ALL_MODULES})
else()
  set(_horopter_enabled ${HOROPTER_ENABLE_MODULES})
endif()
# camera (the camera model and rig) lies below every module but cga: it is
# built whenever one of them is, also with a module list cached before it existed.
foreach(m IN LISTS _horopter_enabled)
  if(NOT m STREQUAL "cga" AND NOT m STREQUAL "camera" AND NOT "camera" IN_LIST _horopter_enabled)
    list(APPEND _horopter_enabled camera)
  endif()
endforeach()
set(HOROPTER_MODULES "")
foreach(m IN LISTS HOROPTER_ALL_MODULES)
  if(m IN_LIST _horopter_enabled AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/${m}/CMakeLists.txt")
    add_subdirectory(src/${m})
    list(APPEND HOROPTER_MODULES ${m})
  endif()
endforeach()
message(STATUS "Horopter modules: ${HOROPTER_MODULES}")

# horopter::horopter: everything that was built.
add_library(horopter_all INTERFACE)
set_target_properties(horopter_all PROPERTIES EXPORT_NAME horopter)
foreach(m IN LISTS HOROPTER_MODULES)
  target_link_libraries(horopter_all INTERFACE horopter::${m})
endforeach()
add_library(horopter::horopter ALIAS horopter_all)
install(TARGETS horopter_all EXPORT horopter-all-targets)
install(EXPORT horopter-all-targets NAMESPACE horopter::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/horopter FILE horopter-all-targets.cmake)

horopter_write_package_config()

# Code shared by the tests and the benchmarks (support/, not installed).
if(HOROPTER_BUILD_TESTS OR HOROPTER_BUILD_BENCH)
  add_subdirectory(support)
endif()
if(HOROPTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The parsers' fuzz targets (docs/fuzzing.md): replay executables in the
# test suite (label fuzz), libFuzzer executables with HOROPTER_FUZZ.
if(HOROPTER_BUILD_TESTS OR HOROPTER_FUZZ)
  if(HOROPTER_FUZZ)
    enable_testing()  # the libFuzzer runs of CI (label libfuzzer)
  endif()
  add_subdirectory(fuzz)
endif()
# The benchmark programs are configured but not part of `all`: no test runs
# them, and they were about a tenth of a clean build's CPU. Build them with
#   cmake --build build --target benchmarks
# (CI's test stage does, so they keep compiling with warnings as errors).
if(HOROPTER_BUILD_BENCH)
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()
if(HOROPTER_BUILD_EXAMPLES)
  # `horopter demo` (docs/demo.md: horopter_demo_lib), the horopter program
  # (apps/horopter: one subcommand per module, and the demo), then the short
  # examples of the library API and the programs' tests.
  add_subdirectory(apps/demo)
  add_subdirectory(apps/realtime)  # `horopter realtime`: the pipeline at frame rate
  add_subdirectory(apps/horopter)
  add_subdirectory(examples)
endif()
if(HOROPTER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
