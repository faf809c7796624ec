# The Python package horopter (docs/python.md): one pybind11 extension,
# horopter._horopter, with a submodule per library module, and the pure-Python
# package around it. The build tree's python/ folder is importable
# (PYTHONPATH=build/python); `cmake --install` puts the package into
# HOROPTER_PYTHON_INSTALL_DIR under the prefix.
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "HOROPTER_BUILD_PYTHON needs pybind11 (pybind11-dev) and the Python headers "
    "(python3-dev) for ${Python_EXECUTABLE}; scripts/deps.sh installs them")
endif()

# site-packages relative to the prefix: Debian's python3 reads
# <prefix>/lib/python3.X/dist-packages (/usr/local/lib/... for the default
# prefix), other builds <prefix>/lib/python3.X/site-packages.
execute_process(COMMAND ${Python_EXECUTABLE} -c
  "import sys; print('dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages')"
  OUTPUT_VARIABLE _horopter_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HOROPTER_PYTHON_INSTALL_DIR
  "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${_horopter_site}" CACHE STRING
  "Where cmake --install puts the Python package, relative to the prefix")

set(HOROPTER_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)

set(_sources src/module.cpp src/arrays.cpp src/cga_entities.cpp src/cga_meets.cpp src/cga_versors.cpp
  src/cga_multivector.cpp src/cga_batch.cpp)
set(_libs horopter::cga)
set(_python_modules "")
# sim and slam take and return stereo.StereoCalibration, recognition shares the
# NumPy image conversion (images.cpp): bound only with stereo
# foveation takes camera.PinholeCamera: bound only with camera (and stereo's images.cpp)
foreach(m IN ITEMS camera stereo binocular sim slam recognition foveation)
  if(m MATCHES "^(sim|slam|recognition|foveation)$" AND NOT "stereo" IN_LIST _python_modules)
    continue()
  endif()
  if(m STREQUAL "foveation" AND NOT "camera" IN_LIST _python_modules)
    continue()
  endif()
  if(m IN_LIST HOROPTER_MODULES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${m}.cpp)
    list(APPEND _python_modules ${m})
    list(APPEND _sources src/${m}.cpp)
    if(m STREQUAL "stereo")
      list(APPEND _sources src/images.cpp)  # NumPy <-> cv::Mat, shared with sim and slam
    endif()
    list(APPEND _libs horopter::${m})
  endif()
endforeach()
# NO_EXTRAS: no LTO (its serial link step doubled the build time and warns inside libstdc++)
pybind11_add_module(horopter_python MODULE NO_EXTRAS ${_sources})
target_link_libraries(horopter_python PRIVATE ${_libs})
target_include_directories(horopter_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
foreach(m IN LISTS _python_modules)
  if(TRUE)
    string(TOUPPER ${m} _M)
    target_compile_definitions(horopter_python PRIVATE HOROPTER_PYTHON_${_M}=1)
  endif()
endforeach()
set_target_properties(horopter_python PROPERTIES OUTPUT_NAME _horopter
  LIBRARY_OUTPUT_DIRECTORY ${HOROPTER_PYTHON_DIR}/horopter)
horopter_target_warnings(horopter_python)
if(_python_modules)
  horopter_eigen_gcc12_workaround(horopter_python)
endif()

# The pure-Python part, copied into the build tree (re-copied when it changes).
file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/horopter/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/horopter/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/horopter/py.typed)
foreach(f IN LISTS _py_files)
  get_filename_component(_name ${f} NAME)
  configure_file(${f} ${HOROPTER_PYTHON_DIR}/horopter/${_name} COPYONLY)
endforeach()

install(TARGETS horopter_python LIBRARY DESTINATION ${HOROPTER_PYTHON_INSTALL_DIR}/horopter COMPONENT python)
install(FILES ${_py_files} DESTINATION ${HOROPTER_PYTHON_INSTALL_DIR}/horopter COMPONENT python)

if(HOROPTER_BUILD_TESTS)
  add_subdirectory(tests)
endif()
