# slam: MonoSLAM-style stereo EKF with the motor correction (paper Sec. 4.1, 4.4).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
horopter_add_module(NAME slam
  SOURCES stereo_ekf.cpp io.cpp active_search.cpp stereo_slam.cpp
  MODULES cga stereo
  LIBS Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_imgcodecs
  PACKAGES "Eigen3 3.4 NO_MODULE" "OpenCV 4 COMPONENTS core imgproc calib3d imgcodecs")
# GCC 12 reports false positives inside its own AVX-512 intrinsics when Eigen
# is compiled with -march=native (GCC bug 105593: "__Y may be used
# uninitialized"; array-bounds on 6-vectors). Silence only those two, only for
# GCC < 13, only on this module's own targets.
# In the -O1 sanitizer build the same false positive is reported as
# -Wuninitialized, which is silenced there only (the -O3 build keeps it: it
# found a real dangling Eigen expression during development).
set(_slam_flags -Wno-maybe-uninitialized -Wno-array-bounds)
if(HOROPTER_SANITIZE)
  list(APPEND _slam_flags -Wno-uninitialized)
endif()
list(JOIN _slam_flags "$<SEMICOLON>" _slam_flags_joined)
set(HOROPTER_SLAM_GCC12_WORKAROUND
  "$<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:${_slam_flags_joined}>"
  CACHE INTERNAL "")
target_compile_options(horopter_slam PRIVATE ${HOROPTER_SLAM_GCC12_WORKAROUND})
