# pytest suites of the Python package, one ctest test per file, label python.
# Each runs Debian's python3 (Python_EXECUTABLE) on the build tree's package.
# The C++ reference program computes the same operations on the same inputs
# through the library, so that test_against_cxx.py compares the bindings with
# C++ results.
find_package(nlohmann_json 3 REQUIRED)
add_executable(horopter_py_reference cxx_reference.cpp cxx_reference_modules.cpp)
target_link_libraries(horopter_py_reference PRIVATE horopter::cga nlohmann_json::nlohmann_json)
if("stereo" IN_LIST _python_modules AND "binocular" IN_LIST _python_modules)
  target_link_libraries(horopter_py_reference PRIVATE horopter::stereo horopter::binocular)
  target_compile_definitions(horopter_py_reference PRIVATE HOROPTER_REFERENCE_MODULES=1)
  horopter_eigen_gcc12_workaround(horopter_py_reference)
endif()
horopter_target_warnings(horopter_py_reference)

set(_env
  "PYTHONPATH=${HOROPTER_PYTHON_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "HOROPTER_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/tests/data"
  "HOROPTER_DATA_CACHE=${HOROPTER_DATA_CACHE}"
  "HOROPTER_PY_REFERENCE=$<TARGET_FILE:horopter_py_reference>")
if(TARGET horopter AND "sim" IN_LIST HOROPTER_MODULES)
  list(APPEND _env "HOROPTER_PROGRAM=$<TARGET_FILE:horopter>")
endif()
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
# the tests of a module that was not built are left out (test_example needs stereo and binocular)
set(_needs_test_stereo stereo)
set(_needs_test_binocular binocular)
set(_needs_test_example stereo binocular)
set(_needs_test_sim_slam sim slam)
set(_needs_test_recognition recognition)
set(_needs_test_foveation camera foveation)
foreach(t IN LISTS _tests)
  get_filename_component(_name ${t} NAME_WE)
  set(_missing OFF)
  foreach(m IN LISTS _needs_${_name})
    if(NOT m IN_LIST _python_modules)
      set(_missing ON)
    endif()
  endforeach()
  if(_missing)
    continue()
  endif()
  add_test(NAME python.${_name}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
  set_tests_properties(python.${_name} PROPERTIES LABELS python ENVIRONMENT "${_env}" TIMEOUT 120)
endforeach()

# The installed package: `cmake --install` (test package.install) put it
# under the scratch prefix; import it from there, not from the build tree.
if(NOT HOROPTER_SANITIZE)
  set(_prefix ${PROJECT_BINARY_DIR}/consumer-test/prefix)
  add_test(NAME python.installed
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_installed.py
      ${_prefix} ${_prefix}/${HOROPTER_PYTHON_INSTALL_DIR})
  set_tests_properties(python.installed PROPERTIES LABELS "python;package"
    FIXTURES_REQUIRED horopter_installed ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
