// The horopter.binocular and horopter.stereo cases of the C++ reference
// program (see cxx_reference.cpp): the same ops on fixed inputs through the
// C++ API. Rigs are {"type": "StereoRig", "args": from_angles arguments},
// frames and pencils {"type": "BinocularFrame" / "HoropterPencil", "rig": ...};
// an op "binocular:f" is horopter.binocular.f.
#include "cxx_reference.hpp"

#if HOROPTER_REFERENCE_MODULES
#include <Eigen/Core>

#include "horopter/binocular.hpp"
#include "horopter/stereo/triangulation.hpp"
#endif

namespace horopter::pytest_reference {

#if HOROPTER_REFERENCE_MODULES
namespace {
json J3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
template <class M>
json JM(const M& m) {
  json rows = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json r = json::array();
    for (int j = 0; j < m.cols(); ++j) r.push_back(m(i, j));
    rows.push_back(r);
  }
  return rows;
}
json Jb(const binocular::Binoculard& b) { return json::array({b.sigma, b.tau, b.kappa}); }
}  // namespace

void add_module_cases(json& cases) {
  using namespace horopter::binocular;  // NOLINT(google-build-using-namespace)
  const double B = 0.12, verg = 0.2, vers = 0.05, tilt = 0.1;
  const StereoRig rig = StereoRig::from_angles(B, verg, vers, tilt);
  const json jr{{"type", "StereoRig"}, {"args", json::array({B, verg, vers, tilt})}};
  const json jf{{"type", "BinocularFrame"}, {"rig", jr}};
  const json jp{{"type", "HoropterPencil"}, {"rig", jr}};
  add(cases, "binocular:StereoRig.left_centre", {jr}, J(rig.left_centre()));
  add(cases, "binocular:StereoRig.right_centre", {jr}, J(rig.right_centre()));
  add(cases, "binocular:StereoRig.egocentre", {jr}, J(rig.egocentre()));
  add(cases, "binocular:StereoRig.forward", {jr}, J(rig.forward()));
  add(cases, "binocular:StereoRig.left_axis", {jr}, J(rig.left_axis()));
  add(cases, "binocular:StereoRig.fixation_point", {jr}, J(rig.fixation_point()));
  add(cases, "binocular:StereoRig.base_T_head", {jr}, J(rig.base_T_head()));
  add(cases, "binocular:StereoRig.head_T_left", {jr}, J(rig.head_T_left()));
  const BinocularFrame frame(rig);
  const HoropterPencil pencil(rig);
  const double a = rig.half_baseline();
  const Vec3d pts[] = {{0.1, -0.2, 1.0}, {-0.4, 0.3, 2.5}, {0.02, 0.01, 0.4}};
  for (const Vec3d& p : pts) {
    cga::Mat3<double> Jbp, Jpb;
    const Binoculard b = frame.to_binocular(p, &Jbp);
    add(cases, "binocular:BinocularFrame.to_binocular", {jf, J(p), true}, json::array({Jb(b), J(Jbp)}));
    const Vec3d q = frame.from_binocular(b, &Jpb);
    add(cases, "binocular:BinocularFrame.from_binocular", {jf, Jb(b), true}, json::array({J(q), J(Jpb)}));
    add(cases, "binocular:binocular_from_head", {J(p), a}, Jb(binocular_from_head(p, a)));
    add(cases, "binocular:head_from_binocular", {Jb(b), a}, J(head_from_binocular(b, a)));
    add(cases, "binocular:log_polar_image_head", {Jb(b), a, 0.3}, J(log_polar_image_head(b, a, 0.3)));
    add(cases, "binocular:HoropterPencil.parameter_through", {jp, J(p)}, pencil.parameter_through(p) ? json(*pencil.parameter_through(p)) : json(nullptr));
  }
  add(cases, "binocular:HoropterPencil.sphere", {jp, 0.7}, J(pencil.sphere(0.7)));
  add(cases, "binocular:HoropterPencil.horopter_circle", {jp, 0.3, 0.7}, J(pencil.horopter_circle(0.3, 0.7)));
  add(cases, "binocular:HoropterPencil.vieth_mueller_circle", {jp}, J(pencil.vieth_mueller_circle()));
  add(cases, "binocular:inversion_sphere", {jr, 0.3}, J(inversion_sphere(rig, 0.3)));
  add(cases, "binocular:inverted_right_centre", {jr, 0.3}, J(inverted_right_centre(rig, 0.3)));

  // stereo triangulation
  Eigen::Matrix3d K;
  K << 500, 0.5, 160, 0, 510, 120, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> P1, P2;
  P1 << K, Eigen::Vector3d::Zero();
  P2 << K * Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.1, 1, 0).normalized()).toRotationMatrix(), K * Eigen::Vector3d(-0.1, 0.002, 0.001);
  const Eigen::Vector2d x1(171.3, 98.2), x2(140.9, 97.5);
  Eigen::Matrix<double, 3, 4> J;
  const auto t = stereo::triangulate_dlt(P1, P2, x1, x2, 0.7, &J);
  add(cases, "stereo:triangulate_dlt", {JM(P1), JM(P2), json::array({x1.x(), x1.y()}), json::array({x2.x(), x2.y()}), 0.7},
      json::array({J3(t->X), JM(t->cov), JM(J)}));
  Eigen::Matrix4d Q;
  Q << 1, 0, 0, -160, 0, 1, 0, -120, 0, 0, 0, 500, 0, 0, 10, 0.3;
  json xs = json::array(), cov = json::array();
  json in = json::array();
  for (int i = 0; i < 4; ++i) {
    const double x = 100 + 30 * i, y = 80 + 7 * i, d = 12.5 + 3.25 * i;
    const auto r = stereo::triangulate_disparity(Q, x, y, d, 0.5);
    in.push_back(json::array({x, y, d}));
    xs.push_back(J3(r->X));
    cov.push_back(JM(r->cov));
  }
  add(cases, "stereo:triangulate_disparity", {JM(Q), in, 0.5}, json::array({xs, cov}));
}
#else
void add_module_cases(json&) {}
#endif

}  // namespace horopter::pytest_reference
