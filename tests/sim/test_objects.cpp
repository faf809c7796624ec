// Moving objects and lighting against analytic truth: the id-buffer mask of
// a sphere and of a box against their analytic silhouettes, the visible
// fraction of a half-occluded box against the clipped silhouette area, the
// one-sided Lambert shading of a turning box, determinism, and scene-file
// errors for motions and lights.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "horopter/cga/eigen.hpp"
#include "horopter/sim.hpp"
#include "error_of.hpp"

using namespace horopter::sim;

namespace {

PinholeCamera cam640() { return PinholeCamera(640, 480, {505.0, 503.0, 318.3, 241.6, 0.0}); }

TeacherMotion teacher_at(const Eigen::Vector3d& centre, std::uint64_t seed) {
  TeacherMotion t;
  t.center = centre;
  t.half_extent = {0.15, 0.1, 0.2};
  t.angular_step = 0.5;
  t.step = 0.05;
  t.seed = seed;
  return t;
}

// Pixels where the mask disagrees with the analytic silhouette `poly` (a
// dense polygon in pixel coordinates): the largest distance of such a pixel
// centre to the silhouette boundary, and how many there are.
struct MaskStats {
  double max_dist = 0;
  int mismatches = 0;
  int inside = 0;  // analytic pixels inside
};

MaskStats compare_mask(const cv::Mat& mask, const std::vector<cv::Point2f>& poly) {
  MaskStats s;
  const cv::Rect r = cv::boundingRect(poly);
  const cv::Rect near(r.x - 3, r.y - 3, r.width + 6, r.height + 6);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      if (!near.contains(cv::Point(x, y))) {  // far outside: the mask must be empty there
        if (mask.at<unsigned char>(y, x) != 0) {
          ++s.mismatches;
          s.max_dist = 1e9;
        }
        continue;
      }
      const double d = cv::pointPolygonTest(poly, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true);
      const bool in = d > 0;
      s.inside += in ? 1 : 0;
      if (in != (mask.at<unsigned char>(y, x) != 0)) {
        ++s.mismatches;
        s.max_dist = std::max(s.max_dist, std::abs(d));
      }
    }
  return s;
}

// Silhouette of a sphere (centre c, radius r, camera frame): the projected
// circle of tangency of the cone from the optical centre.
std::vector<cv::Point2f> sphere_silhouette(const PinholeCamera& cam, const Eigen::Vector3d& c, double r) {
  const double dist = c.norm(), alpha = std::asin(r / dist);
  const Eigen::Vector3d a = c / dist, e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  std::vector<cv::Point2f> poly;
  for (int k = 0; k < 1000; ++k) {
    const double phi = 2 * std::numbers::pi * k / 1000;
    const Eigen::Vector3d d = std::cos(alpha) * a + std::sin(alpha) * (std::cos(phi) * e1 + std::sin(phi) * e2);
    const Eigen::Vector2d p = cam.project(d);
    poly.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  return poly;
}

std::vector<Eigen::Vector3d> box_corners(const Eigen::Vector3d& size) {
  std::vector<Eigen::Vector3d> c;
  for (int k = 0; k < 8; ++k)
    c.emplace_back((k & 1 ? 0.5 : -0.5) * size.x(), (k & 2 ? 0.5 : -0.5) * size.y(), (k & 4 ? 0.5 : -0.5) * size.z());
  return c;
}

std::vector<cv::Point2f> box_silhouette(const PinholeCamera& cam, const Eigen::Isometry3d& cam_T_box,
                                        const Eigen::Vector3d& size) {
  std::vector<cv::Point2f> pts, hull;
  for (const auto& c : box_corners(size)) {
    const Eigen::Vector2d p = cam.project(cam_T_box * c);
    pts.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  cv::convexHull(pts, hull);
  return hull;
}

}  // namespace

// The mask from the renderer's id buffer against the analytic silhouette of a
// sphere (an ellipse: the cone of tangency) and of a box (the convex hull of
// its projected corners), both on a teacher motion, at several times, with
// and without supersampling: every disagreeing pixel is within 1 px of the
// analytic boundary.
TEST(SimObjects, MaskMatchesAnalyticSilhouette) {
  const PinholeCamera cam = cam640();
  const Eigen::Vector3d box_size(0.5, 0.35, 0.25);
  for (const int ss : {1, 2}) {
    Scene scene;
    scene.begin_object("ball", ObjectMotion::teacher(teacher_at({-0.35, 0.05, 3.0}, 1)));
    scene.add_sphere(Eigen::Isometry3d::Identity(), 0.3, 128, Material{});
    scene.end_object();
    scene.begin_object("box", ObjectMotion::teacher(teacher_at({0.5, -0.05, 3.4}, 2)));
    scene.add_box(Eigen::Isometry3d::Identity(), box_size, Material{});
    scene.end_object();
    RenderOptions ro;
    ro.supersampling = ss;
    Renderer r(scene, ro);
    for (const double t : {0.0, 1.3, 4.2}) {
      const WorldState w = scene.state(t);
      const View v = r.render(cam, Eigen::Isometry3d::Identity(), w, true);
      ASSERT_EQ(v.ids.type(), CV_8U);
      const MaskStats ball = compare_mask(object_mask(v, 0), sphere_silhouette(cam, w.world_T_object[0].translation(), 0.3));
      const MaskStats box = compare_mask(object_mask(v, 1), box_silhouette(cam, w.world_T_object[1], box_size));
      std::printf("mask (ss %d, t %.1f): sphere %d px inside, %d mismatches, max %.3f px from the boundary; "
                  "box %d px, %d mismatches, max %.3f px\n",
                  ss, t, ball.inside, ball.mismatches, ball.max_dist, box.inside, box.mismatches, box.max_dist);
      EXPECT_GT(ball.inside, 6000);
      EXPECT_GT(box.inside, 2500);
      EXPECT_LE(ball.max_dist, 1.0);
      EXPECT_LE(box.max_dist, 1.0);
      // The objects do not overlap here: the silhouettes are the visible masks.
      EXPECT_NEAR(v.silhouette_pixels[0], cv::countNonZero(object_mask(v, 0)), 0);
      EXPECT_NEAR(v.silhouette_pixels[1], cv::countNonZero(object_mask(v, 1)), 0);
    }
  }
}

// A box on a teacher motion, half hidden behind a static wall whose vertical
// edge projects through the box's centre: the visible fraction is the share
// of the analytic silhouette (convex hull) on the visible side of the edge's
// image line, within 1 % of that value.
TEST(SimObjects, HalfOccludedBoxVisibleFraction) {
  const PinholeCamera cam = cam640();
  const Eigen::Vector3d size(0.6, 0.45, 0.35);
  for (const int ss : {1, 2})
    for (const double t : {0.4, 2.7}) {
      Scene scene;
      const ObjectMotion motion = ObjectMotion::teacher(teacher_at({0.1, 0.0, 3.2}, 7));
      const Eigen::Isometry3d box_pose = motion.world_T_object(t);
      scene.begin_object("box", motion);
      scene.add_box(Eigen::Isometry3d::Identity(), size, Material{});
      scene.end_object();
      // Wall at z = 2 m covering x < x_e, its edge on the ray through the box centre.
      const Eigen::Vector3d c = box_pose.translation();
      const double z = 2.0, xe = c.x() * z / c.z();
      scene.add_quad({Eigen::Vector3d(-20, -20, z), Eigen::Vector3d(xe, -20, z), Eigen::Vector3d(xe, 20, z),
                      Eigen::Vector3d(-20, 20, z)},
                     Material{});
      RenderOptions ro;
      ro.supersampling = ss;
      Renderer r(scene, ro);
      const View v = r.render(cam, Eigen::Isometry3d::Identity(), scene.state(t), true);
      const std::vector<ObjectView> ov = object_views(scene, v, 0);
      ASSERT_EQ(ov.size(), 1u);
      // Expected: area of hull ∩ {u >= u_e} over the hull's area.
      const std::vector<cv::Point2f> hull = box_silhouette(cam, box_pose, size);
      const float ue = static_cast<float>(cam.fx() * xe / z + cam.cx());
      const std::vector<cv::Point2f> half{{ue, -1e4f}, {1e4f, -1e4f}, {1e4f, 1e4f}, {ue, 1e4f}};
      std::vector<cv::Point2f> clipped;
      const double a_vis = cv::intersectConvexConvex(hull, half, clipped);
      const double expected = a_vis / cv::contourArea(hull);
      std::printf("half-occluded box (ss %d, t %.1f): visible fraction %.4f, analytic %.4f (silhouette %d px, hull %.0f px^2)\n",
                  ss, t, ov[0].visible_fraction, expected, ov[0].silhouette_pixels, cv::contourArea(hull));
      EXPECT_GT(expected, 0.3);
      EXPECT_LT(expected, 0.7);
      EXPECT_NEAR(ov[0].visible_fraction, expected, 0.01 * expected);
      EXPECT_NEAR(ov[0].silhouette_pixels, cv::contourArea(hull), 0.01 * cv::contourArea(hull));
      // The box is the visible pixels' box: right of the wall's edge.
      EXPECT_GE(ov[0].x_min, ue - 1.0);
    }
}

// One-sided Lambert with an ambient term, recomputed per frame: an
// untextured box (colour a) turned by a teacher under a fixed directional
// light, no sensor model. Every visible face's pixels (inside the face,
// 2 px from its edges) have I = 255 a (ambient + diffuse max(0, n . l))
// within 2 grey levels per channel; faces turned away from the light have
// the ambient term only; the shading changes as the box turns.
TEST(SimObjects, TurningBoxHasOneSidedLambertShading) {
  const PinholeCamera cam = cam640();
  const Eigen::Vector3d size(0.7, 0.6, 0.5);
  const Eigen::Vector3f a(0.8f, 0.6f, 0.4f);
  Scene scene;
  scene.background = {0, 0, 0};
  scene.lighting.ambient = 0.3;
  scene.lighting.diffuse = 0.6;
  scene.lighting.direction = Eigen::Vector3d(0.4, -0.7, -0.5);  // towards the light (camera frame: up-left-behind)
  TeacherMotion tm = teacher_at({0, 0, 3.0}, 11);
  tm.angular_step = 0.9;
  scene.begin_object("box", ObjectMotion::teacher(tm));
  Material m;
  m.color = a;
  scene.add_box(Eigen::Isometry3d::Identity(), size, m);
  scene.end_object();
  Renderer r(scene);
  const Eigen::Vector3d l = scene.lighting.direction.normalized();
  int lit_faces = 0, dark_faces = 0;
  double max_err = 0;
  std::vector<double> first_grey;
  bool changed = false;
  for (const double t : {0.0, 0.9, 1.7, 2.6, 3.3, 4.4, 5.1, 6.0}) {
    const WorldState w = scene.state(t);
    const Eigen::Isometry3d T = w.world_T_object[0];
    const View v = r.render(cam, Eigen::Isometry3d::Identity(), w, false);
    std::vector<double> grey;
    for (int axis = 0; axis < 3; ++axis)
      for (const double sgn : {-1.0, 1.0}) {
        Eigen::Vector3d nl = Eigen::Vector3d::Zero();
        nl(axis) = sgn;
        const Eigen::Vector3d n = T.linear() * nl;
        const Eigen::Vector3d centre = T * (0.5 * sgn * size(axis) * nl.cwiseAbs());
        if (n.dot(centre) >= -0.05 * centre.norm()) continue;  // not facing the camera (or nearly edge-on)
        // The face's 4 corners in the image.
        std::vector<cv::Point2f> face;
        const int u = (axis + 1) % 3, vv = (axis + 2) % 3;
        for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
          Eigen::Vector3d p = 0.5 * sgn * size(axis) * nl.cwiseAbs();
          p(u) = 0.5 * su * size(u);
          p(vv) = 0.5 * sv * size(vv);
          const Eigen::Vector2d q = cam.project(T * p);
          face.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
        }
        const double shade = std::min(1.0, 0.3 + 0.6 * std::max(0.0, n.dot(l)));
        const double exp_b = 255.0 * a.z() * shade, exp_g = 255.0 * a.y() * shade, exp_r = 255.0 * a.x() * shade;
        int px = 0;
        double sum = 0;
        for (int y = 0; y < v.image.rows; ++y)
          for (int x = 0; x < v.image.cols; ++x) {
            if (cv::pointPolygonTest(face, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true) < 2) continue;
            const cv::Vec3b c = v.image.at<cv::Vec3b>(y, x);
            max_err = std::max({max_err, std::abs(c[0] - exp_b), std::abs(c[1] - exp_g), std::abs(c[2] - exp_r)});
            EXPECT_LE(std::abs(c[1] - exp_g), 2.0) << "t " << t << " face " << axis << sgn << " at " << x << "," << y;
            sum += c[1];
            ++px;
          }
        if (px < 200) continue;
        (n.dot(l) > 0.05 ? lit_faces : dark_faces) += n.dot(l) > 0.05 || n.dot(l) < 0 ? 1 : 0;
        grey.push_back(sum / px);
      }
    if (first_grey.empty()) first_grey = grey;
    else if (grey.size() != first_grey.size() || std::abs(grey[0] - first_grey[0]) > 5) changed = true;
  }
  std::printf("Lambert: %d lit and %d unlit visible faces over 8 poses, max error %.2f grey levels\n", lit_faces,
              dark_faces, max_err);
  EXPECT_LE(max_err, 2.0);
  EXPECT_GE(lit_faces, 4);
  EXPECT_GE(dark_faces, 2) << "some visible faces must be turned away from the light";
  EXPECT_TRUE(changed);
}

// A point light and a light trajectory: the default light follows its keys.
TEST(SimObjects, LightTrajectoryIsInterpolated) {
  Lighting L;
  Light d;
  d.keys = {LightKey{0, {1, 0, 0}, 0.2}, LightKey{2, {0, 1, 0}, 0.6}};
  d.interpolation = Interpolation::Linear;
  L.lights.push_back(d);
  Light p;
  p.kind = Light::Kind::Point;
  p.keys = {LightKey{0, {1, 2, 3}, 0.5}};
  L.lights.push_back(p);
  const std::vector<LightState> s = L.at(1.0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].vector.x(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(s[0].vector.y(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(s[0].intensity, 0.4, 1e-15);
  EXPECT_EQ(s[1].vector, Eigen::Vector3d(1, 2, 3));  // a position, not normalised
  EXPECT_EQ(L.at(5.0)[0].intensity, 0.6);             // held after the last key
}

// The teacher walk: the same seed gives the same poses; it stays in its box;
// it turns about all axes; another seed differs.
TEST(SimObjects, TeacherMotionIsSeededAndBounded) {
  TeacherMotion t = teacher_at({1, 2, 3}, 5);
  const ObjectMotion a = ObjectMotion::teacher(t), b = ObjectMotion::teacher(t);
  t.seed = 6;
  const ObjectMotion c = ObjectMotion::teacher(t);
  Eigen::Vector3d max_rot = Eigen::Vector3d::Zero();
  for (int k = 0; k <= 600; ++k) {
    const double tt = 0.1 * k;
    const Eigen::Isometry3d A = a.world_T_object(tt), B = b.world_T_object(tt);
    EXPECT_EQ(A.matrix(), B.matrix());
    EXPECT_LE(((A.translation() - t.center).cwiseAbs() - t.half_extent).maxCoeff(), 1e-12);
    const Eigen::Vector3d ypr = Eigen::AngleAxisd(A.linear()).axis() * Eigen::AngleAxisd(A.linear()).angle();
    max_rot = max_rot.cwiseMax(ypr.cwiseAbs());
  }
  EXPECT_GT(max_rot.minCoeff(), 0.5) << "turns about every axis";
  EXPECT_GT((a.world_T_object(3.0).translation() - c.world_T_object(3.0).translation()).norm(), 1e-3);
}

namespace {

std::string object_scene(const std::string& objects, const std::string& lighting = "") {
  return R"({
  "seed": 3,
  "cameras": [
    {"name": "left", "eye": "left", "width": 160, "height": 120, "fx": 130},
    {"name": "right", "eye": "right", "width": 160, "height": 120, "fx": 130}
  ],
  "textures": {"n": {"type": "noise"}},
  )" + (lighting.empty() ? std::string() : "\"lighting\": " + lighting + ",\n") +
         R"("objects": [
    {"type": "room", "min": [-1, -3, 0], "max": [8, 3, 3], "walls": {"texture": "n"}},
    )" + objects + R"(
  ],
  "trajectory": {"fps": 10, "keyframes": [{"t": 0, "position": [0, 0, 1.2]}, {"t": 1, "position": [0.2, 0, 1.2]}]}
})";
}

const std::string kTeacherBall =
    R"({"type": "sphere", "name": "ball", "radius": 0.2, "material": {"texture": "n"},
        "motion": {"type": "teacher", "center": [2.5, 0, 1.2], "half_extent": [0.1, 0.1, 0.1], "angular_step_deg": 30}})";

}  // namespace

// The simulator gives every object's pose (cga::Motord), box, mask and
// visible fraction per camera; the same seed gives identical frames.
TEST(SimObjects, SimulatorFramesAreDeterministic) {
  const std::string text = object_scene(
      kTeacherBall + R"(,
    {"type": "box", "name": "crate", "size": [0.3, 0.3, 0.3], "motion": {"type": "keyframes", "interpolation": "linear",
     "keyframes": [{"t": 0, "position": [3, 0.9, 1], "rpy_deg": [0, 0, 0]}, {"t": 1, "position": [3, 0.5, 1], "rpy_deg": [0, 0, 90]}]}})",
      R"({"ambient": 0.4, "lights": [{"type": "point", "position": [1, 0, 2.5], "intensity": 0.5},
          {"type": "directional", "keyframes": [{"t": 0, "direction": [0, 0, 1], "intensity": 0.2}, {"t": 1, "direction": [1, 0, 1]}]}]})");
  Simulator a(parse_scene(text, "t.json", ".")), b(parse_scene(text, "t.json", "."));
  const Frame fa = a.render(5), fb = b.render(5);
  ASSERT_EQ(fa.objects.size(), 2u);
  ASSERT_EQ(fa.object_views.size(), 4u);
  ASSERT_EQ(fa.lights.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(cv::norm(fa.views[c].image, fb.views[c].image, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(fa.views[c].ids, fb.views[c].ids, cv::NORM_INF), 0);
  }
  // Crate halfway: at (3, 0.7, 1), turned 45 deg about z.
  const Eigen::Isometry3d crate = horopter::cga::to_isometry(fa.objects[1].world_T_object);
  EXPECT_NEAR((crate.translation() - Eigen::Vector3d(3, 0.7, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(crate.linear()).angle(), std::numbers::pi / 4, 1e-12);
  for (const auto& o : fa.object_views) {
    EXPECT_GT(o.visible_pixels, 50) << o.name << " camera " << o.camera;
    EXPECT_GT(o.visible_fraction, 0.9) << o.name;
    EXPECT_LE(o.visible_fraction, 1.0);
    EXPECT_LT(o.x_min, o.x_max);
  }
  EXPECT_EQ(fa.lights[1].intensity, 0.2);  // the second key holds the first key's intensity
  EXPECT_NEAR(fa.lights[1].vector.x(), fa.lights[1].vector.z() * std::tan(std::atan2(0.5, 1.0)), 1e-12);
}

TEST(SimObjects, MalformedMotionAndLightEntriesNameTheKey) {
  struct Case {
    std::string objects, lighting, key;
  };
  const std::string ball = R"({"type": "sphere", "name": "ball", "radius": 0.2, )";
  const Case cases[] = {
      {ball + R"("motion": {"type": "spin"}})", "", "objects[1].motion.type"},
      {ball + R"("motion": {"type": "teacher"}})", "", "objects[1].motion.center"},
      {ball + R"("motion": {"type": "teacher", "center": [1, 2]}})", "", "objects[1].motion.center"},
      {ball + R"("motion": {"type": "teacher", "center": [1, 2, 3], "knot_interval": 0}})", "",
       "objects[1].motion.knot_interval"},
      {ball + R"("motion": {"type": "teacher", "center": [1, 2, 3], "step": -1}})", "", "objects[1].motion.step"},
      {ball + R"("motion": {"type": "teacher", "center": [1, 2, 3], "speed": 1}})", "", "objects[1].motion.speed"},
      {ball + R"("motion": {"type": "keyframes", "keyframes": []}})", "", "objects[1].motion.keyframes"},
      {ball + R"("motion": {"type": "keyframes", "keyframes": [{"t": 1}, {"t": 1}]}})", "",
       "objects[1].motion.keyframes[1].t"},
      {ball + R"("motion": {"type": "keyframes", "keyframes": [{"t": 0, "rpy_deg": "x"}]}})", "",
       "objects[1].motion.keyframes[0].rpy_deg"},
      {ball + R"("motion": {"type": "keyframes", "interpolation": "spline", "keyframes": [{"t": 0}]}})", "",
       "objects[1].motion.interpolation"},
      {R"({"type": "sphere", "name": "ball", "radius": 0.2})", "", "objects[1].name"},
      {kTeacherBall, R"({"lights": [{"type": "spot"}]})", "lighting.lights[0].type"},
      {kTeacherBall, R"({"lights": [{"type": "point", "direction": [0, 0, 1]}]})", "lighting.lights[0].direction"},
      {kTeacherBall, R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})",
       "lighting.lights[0].direction"},
      {kTeacherBall, R"({"lights": [{"type": "directional", "intensity": -1}]})", "lighting.lights[0].intensity"},
      {kTeacherBall, R"({"lights": [{"type": "point", "attenuation": [0, 0, 0]}]})", "lighting.lights[0].attenuation"},
      {kTeacherBall, R"({"lights": [{"type": "point", "keyframes": [{"t": 0}, {"t": -1}]}]})",
       "lighting.lights[0].keyframes[1].t"},
      {kTeacherBall, R"({"direction": [0, 0, 1], "lights": [{"type": "point"}]})", "lighting.direction"},
      {kTeacherBall, R"({"lights": []})", "lighting.lights"},
  };
  for (const auto& c : cases) {
    const test_util::Thrown t = test_util::error_of<horopter::InvalidArgument>(
        [&] { (void)parse_scene(object_scene(c.objects, c.lighting), "t.json", "."); });
    EXPECT_EQ(t.value, c.key) << t.what;
    EXPECT_NE(t.what.find("'" + c.key + "'"), std::string::npos) << t.what;
  }
}

// A scene-file object's frame is its placement moved by its motion: a
// "fixed" box reports its center and rpy as world_T_object, and its geometry
// sits at ±size/2 in that frame.
TEST(SimObjects, ObjectFrameIsThePlacement) {
  const SimulationSpec s = parse_scene(
      object_scene(R"({"type": "box", "name": "crate", "center": [3, 1, 1], "size": [0.4, 0.2, 0.6], "rpy_deg": [0, 0, 30],
                       "motion": {"type": "fixed"}})"),
      "t.json", ".");
  ASSERT_EQ(s.scene.objects().size(), 1u);
  const Eigen::Isometry3d T = s.scene.objects()[0].motion.world_T_object(0.7);
  EXPECT_LT((T.translation() - Eigen::Vector3d(3, 1, 1)).norm(), 1e-15);
  EXPECT_NEAR(Eigen::AngleAxisd(T.linear()).angle(), std::numbers::pi / 6, 1e-12);
  const Eigen::AlignedBox3d& b = s.scene.objects()[0].bounds;
  EXPECT_LT((b.max() - Eigen::Vector3d(0.2, 0.1, 0.3)).norm(), 1e-12);
  EXPECT_LT((b.min() + Eigen::Vector3d(0.2, 0.1, 0.3)).norm(), 1e-12);
}
