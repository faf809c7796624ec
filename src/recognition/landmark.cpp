#include "horopter/recognition/landmark.hpp"

#include <cmath>
#include <string>

#include "horopter/camera/convert.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/error.hpp"

namespace horopter::recognition {

Eigen::Vector3d Landmark::centre() const { return cga::to_eigen(sphere.centre()); }
double Landmark::radius() const { return sphere.radius(); }
Eigen::Vector3d Landmark::normal() const { return cga::to_eigen(plane.normal()); }
double Landmark::distance() const { return plane.distance(); }

Landmark Landmark::transformed(const cga::Motord& b_T_a) const {
  const Eigen::Matrix3d R = camera::rotation_matrix(b_T_a);
  const Eigen::Vector3d t = cga::to_eigen(b_T_a.translation());
  Landmark out = *this;
  const Eigen::Vector3d c = R * centre() + t, n = R * normal();
  out.sphere = cga::sphere(cga::to_vec3(c), radius());
  // n · x = d in a, x = Rᵀ (x' − t): (R n) · x' = d + (R n) · t.
  out.plane = cga::plane(cga::to_vec3(n), distance() + n.dot(t));
  out.plane_centroid = R * plane_centroid + t;
  Eigen::Matrix4d Js = Eigen::Matrix4d::Identity();  // (c, r) -> (R c + t, r)
  Js.topLeftCorner<3, 3>() = R;
  out.sphere_cov = Js * sphere_cov * Js.transpose();
  Eigen::Matrix4d Jp = Eigen::Matrix4d::Identity();  // (n, d) -> (R n, d + tᵀ R n)
  Jp.topLeftCorner<3, 3>() = R;
  Jp.block<1, 3>(3, 0) = t.transpose() * R;
  out.plane_cov = Jp * plane_cov * Jp.transpose();
  Eigen::Matrix<double, 6, 6> Jc = Eigen::Matrix<double, 6, 6>::Zero();  // (p, n) -> (R p + t, R n)
  Jc.topLeftCorner<3, 3>() = R;
  Jc.bottomRightCorner<3, 3>() = R;
  out.centroid_normal_cov = Jc * centroid_normal_cov * Jc.transpose();
  return out;
}

Landmark make_landmark(std::string label, const LandmarkEstimate& e) {
  const std::string where = "recognition::make_landmark";
  if (label.empty()) throw InvalidArgument(where + ": the label is empty");
  for (const char ch : label)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      throw InvalidArgument(where + ": the label holds a control character (line break, tab, ...)", {}, label);
  if (!(e.radius > 0 && std::isfinite(e.radius)))
    throw InvalidArgument(where + ": the covering sphere's radius is not positive", {}, std::to_string(e.radius));
  Landmark l;
  l.label = std::move(label);
  l.sphere = e.cga_sphere();
  l.sphere_cov.topLeftCorner<3, 3>() = e.centre_cov;
  l.sphere_cov.block<3, 1>(0, 3) = e.centre_radius_cov;
  l.sphere_cov.block<1, 3>(3, 0) = e.centre_radius_cov.transpose();
  l.sphere_cov(3, 3) = e.radius_var;
  l.plane = e.cga_plane();
  l.plane_cov = e.plane_nd_cov;
  l.plane_centroid = e.plane_centroid;
  l.centroid_normal_cov = e.plane_cov;
  l.points = e.points.size();
  return l;
}

}  // namespace horopter::recognition
