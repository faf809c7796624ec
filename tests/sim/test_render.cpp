// Rendering against analytic truth: checkerboard corners found by
// cv::cornerSubPix versus the pinhole + distortion prediction, and rendered
// z-depth versus the analytic ray-plane depth over the whole frame.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/camera/convert.hpp"
#include "horopter/detail/grey.hpp"
#include "horopter/sim.hpp"

using namespace horopter::sim;

namespace {

PinholeCamera test_camera(bool distorted, double skew = 0) {
  horopter::camera::Distortion<double> d;
  if (distorted) d = {-0.11, 0.03, 0.0008, -0.0005, 0};
  return PinholeCamera(640, 480, {505.0, 503.0, 318.3, 241.6, skew}, d);
}

// A 0.8 m checkerboard quad (4 x 4 cells of 0.2 m, ~50 px) with corners c0..c3.
struct Board {
  std::array<Eigen::Vector3d, 4> c;
  Eigen::Vector3d at(double s, double t) const { return c[0] + (c[1] - c[0]) * s + (c[3] - c[0]) * t; }
};

Board board_in_front(const Eigen::Isometry3d& world_T_cam) {
  // Centred 2 m in front of the camera, turned 25 deg about y and 15 deg about x.
  Eigen::Isometry3d cam_T_board = Eigen::Isometry3d::Identity();
  cam_T_board.linear() = rot_y(0.44) * rot_x(-0.26);
  cam_T_board.translation() = Eigen::Vector3d(0.07, -0.05, 2.0);
  const Eigen::Isometry3d T = world_T_cam * cam_T_board;
  Board b;
  b.c = {T * Eigen::Vector3d(-0.4, -0.4, 0), T * Eigen::Vector3d(0.4, -0.4, 0), T * Eigen::Vector3d(0.4, 0.4, 0),
         T * Eigen::Vector3d(-0.4, 0.4, 0)};
  return b;
}

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rot_z(0.3) * rot_x(-1.2);
  T.translation() = Eigen::Vector3d(1.0, -2.0, 1.4);
  return T;
}

struct CornerStats {
  double max_err = 0, rms = 0, mean_x = 0, mean_y = 0;
  int n = 0;
};

// cornerSubPix (window 19 x 19 px) started 1.06 px off the prediction at each
// of the 9 inner corners; errors against cam.project of the known 3D corner.
// With `moving`, the board is a scene object on a cubic keyframed motion
// (it turns and shifts between three keyframes) and is rendered at t = 0.63 s
// through the renderer's world state; the corners are predicted from the
// motion's world_T_object(0.63) applied to the board's own frame.
CornerStats corner_errors(bool distorted, int supersampling, double blur_sigma = 0, double skew = 0,
                          bool moving = false) {
  const PinholeCamera cam = test_camera(distorted, skew);
  const Eigen::Isometry3d world_T_cam = some_pose();
  Board b = board_in_front(world_T_cam);
  Scene scene;
  std::array<Eigen::Vector3d, 4> local = b.c;
  constexpr double t_render = 0.63;
  if (moving) {
    // Keyframes: the static board pose shifted by up to 12 cm and turned by up to 9 deg.
    std::vector<PoseKey> keys;
    const Eigen::Isometry3d W = world_T_cam;
    for (int k = 0; k < 3; ++k) {
      Eigen::Isometry3d cam_T_board = Eigen::Isometry3d::Identity();
      cam_T_board.linear() = rot_y(0.44 + 0.08 * (k - 1)) * rot_x(-0.26 - 0.15 * (k == 1)) * rot_z(0.1 * k);
      cam_T_board.translation() = Eigen::Vector3d(0.07 + 0.12 * (k - 1), -0.05 + 0.05 * k, 2.0 - 0.1 * k);
      const Eigen::Isometry3d T = W * cam_T_board;
      const Eigen::Vector3d ypr = T.linear().eulerAngles(2, 1, 0);  // R = Rz(y) Ry(p) Rx(r)
      keys.push_back(PoseKey{0.5 * k, T.translation(), {ypr(2), ypr(1), ypr(0)}});
    }
    scene.begin_object("board", ObjectMotion::keyframed(keys, Interpolation::Cubic));
    local = {Eigen::Vector3d(-0.4, -0.4, 0), Eigen::Vector3d(0.4, -0.4, 0), Eigen::Vector3d(0.4, 0.4, 0),
             Eigen::Vector3d(-0.4, 0.4, 0)};
    const Eigen::Isometry3d world_T_board = scene.objects()[0].motion.world_T_object(t_render);
    for (std::size_t i = 0; i < 4; ++i) b.c[i] = world_T_board * local[i];
  }
  scene.lighting.ambient = 1;  // flat shading: the corner is a pure texture corner
  scene.lighting.diffuse = 0;
  scene.background = {0.5f, 0.5f, 0.5f};
  TextureSpec t;
  t.kind = TextureSpec::Kind::Checker;
  t.size = 256;
  t.cells = 4;
  t.color_a = {0.95f, 0.95f, 0.95f};
  t.color_b = {0.05f, 0.05f, 0.05f};
  Material m;
  m.texture = scene.add_texture(t);
  scene.add_quad(local, m);
  scene.end_object();
  RenderOptions ro;
  ro.supersampling = supersampling;
  Renderer r(scene, ro);
  const View v = moving ? r.render(cam, world_T_cam, scene.state(t_render)) : r.render(cam, world_T_cam);
  cv::Mat grey = horopter::detail::to_grey(v.image, "test").clone();
  SensorModel optics;
  optics.blur_sigma = blur_sigma;
  apply_sensor(grey, optics, 0, 0, 0, 0);
  const Eigen::Isometry3d cam_T_world = world_T_cam.inverse();
  std::vector<cv::Point2f> found;
  std::vector<Eigen::Vector2d> predicted;
  for (int i = 1; i < 4; ++i)
    for (int j = 1; j < 4; ++j) {
      const Eigen::Vector2d p = cam.project(cam_T_world * b.at(i / 4.0, j / 4.0));
      predicted.push_back(p);
      found.emplace_back(static_cast<float>(p.x() + 0.8), static_cast<float>(p.y() - 0.7));  // start off the answer
    }
  cv::cornerSubPix(grey, found, cv::Size(9, 9), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 200, 1e-5));
  CornerStats s;
  for (std::size_t k = 0; k < found.size(); ++k) {
    const double e = std::hypot(found[k].x - predicted[k].x(), found[k].y - predicted[k].y());
    s.max_err = std::max(s.max_err, e);
    s.mean_x += (found[k].x - predicted[k].x()) / static_cast<double>(found.size());
    s.mean_y += (found[k].y - predicted[k].y()) / static_cast<double>(found.size());
    s.rms += e * e;
    ++s.n;
  }
  s.rms = std::sqrt(s.rms / s.n);
  return s;
}

}  // namespace

// The corner grid of corner_errors in the five settings of the static test
// (with the 0.7 px blur: limit 0.1 px; without: 0.15 px); mean within 0.02 px.
static void check_corner_settings(bool moving) {
  struct Config {
    bool distorted;
    int ss;
    double blur;
    double limit;
  };
  for (const Config c : {Config{false, 3, 0.7, 0.1}, Config{true, 3, 0.7, 0.1}, Config{true, 1, 0.7, 0.1},
                         Config{false, 3, 0.0, 0.15}, Config{true, 3, 0.0, 0.15}}) {
    const CornerStats s = corner_errors(c.distorted, c.ss, c.blur, 0.0, moving);
    std::printf("%scorners (distorted=%d, supersampling %d, blur %.1f): %d corners, max %.4f px, rms %.4f px, mean (%.4f, %.4f)\n",
                moving ? "moving board " : "", c.distorted, c.ss, c.blur, s.n, s.max_err, s.rms, s.mean_x, s.mean_y);
    EXPECT_EQ(s.n, 9);
    EXPECT_LT(s.max_err, c.limit) << "distorted=" << c.distorted << " ss=" << c.ss << " blur=" << c.blur;
    EXPECT_LT(std::abs(s.mean_x), 0.02);
    EXPECT_LT(std::abs(s.mean_y), 0.02);
  }
}

TEST(SimRender, CheckerCornersMatchPinholeDistortionModel) {
  // With a 0.7 px Gaussian optical blur (a lens PSF; it is point-symmetric
  // and does not move an X-junction): every corner within 0.1 px, with and
  // without distortion, with (3) and without (1) supersampling. Without any
  // blur the aliased/box-filtered edges leave cornerSubPix about 0.1 px
  // (checked below at 0.15 px). The mean error (a half-pixel convention
  // error would show as 0.5 px) stays within 0.02 px in every case.
  check_corner_settings(false);
}

// A camera with skew γ (Ude & Asfour's Eq. 1; OpenCV has none): the renderer's GL
// projection carries γ, the supersampling and the distortion remap keep it, and the
// corners land where the shared model projects them, within the same 0.1 px.
TEST(SimRender, SkewedCameraCornersMatchTheModel) {
  for (const bool distorted : {false, true})
    for (const int ss : {1, 3}) {
      const CornerStats s = corner_errors(distorted, ss, 0.7, 4.0);
      std::printf("corners with skew 4 px (distorted=%d, supersampling %d, blur 0.7): max %.4f px, mean (%.4f, %.4f)\n",
                  distorted, ss, s.max_err, s.mean_x, s.mean_y);
      EXPECT_EQ(s.n, 9);
      EXPECT_LT(s.max_err, 0.1) << "distorted=" << distorted << " ss=" << ss;
      EXPECT_LT(std::abs(s.mean_x), 0.02);
      EXPECT_LT(std::abs(s.mean_y), 0.02);
    }
}

// A moving object (the board on a keyframed motion, rendered through the
// world state): its projected corners match the image with the static test's
// settings and limits: 0.1 px with the 0.7 px optical blur, 0.15 px without.
TEST(SimObjects, MovingBoardCornersMatchTheProjection) { check_corner_settings(true); }

namespace {

// Fraction of pixels whose rendered depth is within rel of the analytic
// ray-plane depth, and the largest relative error among valid pixels.
struct DepthStats {
  double max_rel = 0;
  double valid = 0;
};

DepthStats plane_depth(bool distorted, int supersampling) {
  const PinholeCamera cam = test_camera(distorted);
  const Eigen::Isometry3d world_T_cam = some_pose();
  // A 200 x 200 m plane through a point 3 m ahead, tilted 35 deg against the view.
  const Eigen::Vector3d n_c = (rot_x(0.61) * rot_y(-0.3) * Eigen::Vector3d(0, 0, -1)).normalized();
  const Eigen::Vector3d p_c(0.2, 0.1, 3.0);
  const Eigen::Vector3d u_c = n_c.unitOrthogonal(), v_c = n_c.cross(u_c);
  Scene scene;
  TextureSpec t;
  t.kind = TextureSpec::Kind::Noise;
  Material m;
  m.texture = scene.add_texture(t);
  m.tile = 1.0;
  std::array<Eigen::Vector3d, 4> c;
  const double h = 100;
  c = {p_c - h * u_c - h * v_c, p_c + h * u_c - h * v_c, p_c + h * u_c + h * v_c, p_c - h * u_c + h * v_c};
  for (auto& x : c) x = world_T_cam * x;
  scene.add_quad(c, m);
  RenderOptions ro;
  ro.supersampling = supersampling;
  ro.near = 0.05;
  ro.far = 300;
  Renderer r(scene, ro);
  const View v = r.render(cam, world_T_cam);
  EXPECT_EQ(v.depth.type(), CV_32F);
  EXPECT_EQ(v.depth.cols, cam.width());
  EXPECT_EQ(v.depth.rows, cam.height());
  // Undistorted rays of every pixel with OpenCV's own iterative undistortion.
  std::vector<cv::Point2d> px, und;
  for (int y = 0; y < cam.height(); ++y)
    for (int x = 0; x < cam.width(); ++x) px.emplace_back(x, y);
  cv::Mat K, D;
  horopter::camera::to_opencv(cam, K, D);
  cv::undistortPoints(px, und, K, D, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14));
  DepthStats s;
  long ok = 0;
  for (int y = 0; y < cam.height(); ++y)
    for (int x = 0; x < cam.width(); ++x) {
      const cv::Point2d q = und[static_cast<std::size_t>(y * cam.width() + x)];
      const Eigen::Vector3d ray(q.x, q.y, 1);
      const double z = n_c.dot(p_c) / n_c.dot(ray);  // ray-plane: n.(z ray) = n.p
      const float d = v.depth.at<float>(y, x);
      if (d <= 0) continue;
      ++ok;
      s.max_rel = std::max(s.max_rel, std::abs(d - z) / z);
    }
  s.valid = static_cast<double>(ok) / (cam.width() * cam.height());
  return s;
}

}  // namespace

TEST(SimRender, DepthMatchesAnalyticRayPlaneDepth) {
  for (const bool distorted : {false, true})
    for (const int ss : {1, 2}) {
      const DepthStats s = plane_depth(distorted, ss);
      std::printf("depth (distorted=%d, supersampling %d): valid %.4f of the frame, max rel error %.2e\n", distorted,
                  ss, s.valid, s.max_rel);
      EXPECT_EQ(s.valid, 1.0) << "every pixel sees the plane";
      EXPECT_LT(s.max_rel, 1e-3);
    }
}

TEST(SimRender, BackgroundHasZeroDepthAndBackgroundColour) {
  Scene scene;
  scene.background = {0.2f, 0.4f, 0.6f};
  Renderer r(scene);
  const View v = r.render(test_camera(false), Eigen::Isometry3d::Identity());
  EXPECT_EQ(cv::countNonZero(v.depth), 0);
  const cv::Vec3b px = v.image.at<cv::Vec3b>(100, 100);  // BGR
  EXPECT_EQ(px[0], 153);
  EXPECT_EQ(px[1], 102);
  EXPECT_EQ(px[2], 51);
}

TEST(SimRender, BoxAndMeshDepthAtCentre) {
  // A unit cube mesh (OFF from tests/data) 4 m ahead and a box beside it.
  const TriangleMesh cube = load_mesh(std::string(HOROPTER_TEST_DATA_DIR) + "/sim/cube.off");
  ASSERT_EQ(cube.vertices.size(), 8u);
  ASSERT_EQ(cube.faces.size(), 12u);
  Scene scene;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 4.0);
  scene.add_mesh(cube, T, 1.0, Material{});  // cube spans [-0.5, 0.5]^3 -> front face at z = 3.5
  Eigen::Isometry3d B = Eigen::Isometry3d::Identity();
  B.translation() = Eigen::Vector3d(2.0, 0, 6.0);
  scene.add_box(B, Eigen::Vector3d(1, 1, 1), Material{});
  Renderer r(scene);
  const PinholeCamera cam = test_camera(false);
  const View v = r.render(cam, Eigen::Isometry3d::Identity());
  const int u = static_cast<int>(std::lround(cam.cx())), w = static_cast<int>(std::lround(cam.cy()));
  EXPECT_NEAR(v.depth.at<float>(w, u), 3.5, 3.5e-4);
  const Eigen::Vector2d pb = cam.project({2.0, 0, 5.5});
  EXPECT_NEAR(v.depth.at<float>(static_cast<int>(std::lround(pb.y())), static_cast<int>(std::lround(pb.x()))), 5.5, 5.5e-4);
}
