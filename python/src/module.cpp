// The extension module horopter._horopter: the error types, then one
// submodule per library module (the package's horopter/*.py re-export them).
#include "cga_bind.hpp"

PYBIND11_MODULE(_horopter, m) {
  namespace py = pybind11;
  using namespace horopter::python;
  m.doc() = "Native part of the horopter package (import horopter, horopter.cga, ...).";
  register_errors(m);
  py::module_ cga = m.def_submodule("cga", "G(4,1): entities, versors, meets, the dense Multivector, batch functions.");
  bind_cga_entities(cga);
  bind_cga_versors(cga);
  bind_cga_meets(cga);
  bind_cga_multivector(cga);
  bind_cga_batch(cga);
#if HOROPTER_PYTHON_CAMERA
  py::module_ camera =
      m.def_submodule("camera", "The one camera model: pinhole, skew, OpenCV distortion, projection and Jacobians.");
  bind_camera(camera);
#endif
#if HOROPTER_PYTHON_STEREO
  bind_stereo(m.def_submodule("stereo", "Stereo calibration, ZNCC matching, triangulation with covariance."));
#endif
#if HOROPTER_PYTHON_BINOCULAR
  bind_binocular(m.def_submodule("binocular", "Stereo rig, horopter spheres, 3D log-polar coordinates."));
#endif
#if HOROPTER_PYTHON_SIM
  bind_sim(m.def_submodule("sim", "Scene files, rendering into NumPy arrays, ground truth, the driven head."));
#endif
#if HOROPTER_PYTHON_SLAM
  bind_slam(m.def_submodule("slam", "The stereo EKF SLAM frame by frame on NumPy images."));
#endif
#if HOROPTER_PYTHON_RECOGNITION
  py::module_ recognition =
      m.def_submodule("recognition", "Gabor jets, the jet-kernel SVM and nearest neighbour, Viola-Jones cascades.");
  bind_recognition(recognition);
#endif
#if HOROPTER_PYTHON_FOVEATION
  py::module_ foveation = m.def_submodule(
      "foveation", "Wide/narrow geometry (Eqs. 1-8), object ellipses and windows, the colour tracker.");
  bind_foveation(foveation);
#endif
}
