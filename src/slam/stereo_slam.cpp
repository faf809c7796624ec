#include "horopter/slam/stereo_slam.hpp"

#include "horopter/detail/grey.hpp"
#include "horopter/detail/timing.hpp"
#include "horopter/slam/head_model.hpp"

#include "horopter/stereo/features.hpp"
#include "horopter/stereo/triangulation.hpp"
#include "horopter/stereo/zncc.hpp"

#include "horopter/camera/epipolar.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <future>
#include <numbers>
#include <string>
#include <utility>

namespace horopter::slam {

namespace {

using horopter::detail::Clock;
using horopter::detail::us_since;

void check_camera(const camera::PinholeCamerad& c, const char* name) {
  if (c.skew() != 0.0)
    throw InvalidArgument(std::string("slam::filter_rig: the camera matrix ") + name + " is skewed (not supported)");
  if (c.cx() < 0 || c.cy() < 0 || c.cx() > c.width() - 1 || c.cy() > c.height() - 1)
    throw InvalidArgument(std::string("slam::filter_rig: the calibration does not match the image size (principal point of ") +
                              name + " outside the image)",
                          {}, std::to_string(c.width()) + "x" + std::to_string(c.height()));
}

}  // namespace

HeadState head_state_at(const cga::Motord& world_T_head) {
  HeadState h;
  h.world_T_head = cga::orthogonalize(world_T_head);
  return h;
}

camera::Rigd filter_rig(const stereo::StereoCalibration& cal) {
  stereo::validate(cal);
  if (!cal.image_size || cal.image_size->width <= 0 || cal.image_size->height <= 0)
    throw InvalidArgument("slam::filter_rig: the calibration's image size is unknown (stereo::resolve_image_size)");
  camera::Rigd rig = camera::rig_from_calibration(cal);
  check_camera(rig.left().model, "M1/D1");
  check_camera(rig.right().model, "M2/D2");
  return rig;
}

StereoSlam::StereoSlam(const stereo::StereoCalibration& calibration, const SlamOptions& options, const HeadState& initial)
    : StereoSlam(calibration, options, initial, options.initial.covariance()) {}

StereoSlam::StereoSlam(const stereo::StereoCalibration& calibration, const SlamOptions& options, const HeadState& initial,
                       const Eigen::Matrix<double, 12, 12>& initial_covariance)
    : cal_(calibration),
      fixed_rig_((validate(options), filter_rig(calibration))),  // options checked first
      opt_(options.front_end),
      ekf_(fixed_rig_, options.filter, initial, initial_covariance),
      lmk_(options.front_end.landmarks) {
  if (!lmk_.cascade.empty())
    throw InvalidArgument(
        "StereoSlam: front_end.landmarks.cascade is set but no landmark sensor was given (the slam module loads no "
        "cascade: build the front end with recognition::make_stereo_slam)",
        {}, lmk_.cascade);
  D1_ = cal_.D1.reshape(1, 1).clone();
  D2_ = cal_.D2.reshape(1, 1).clone();
  make_undistort_maps();
}

StereoSlam::StereoSlam(const stereo::StereoCalibration& calibration, const SlamOptions& options, const HeadState& initial,
                       const Eigen::Matrix<double, 12, 12>& initial_covariance, std::shared_ptr<LandmarkSensor> sensor)
    : cal_(calibration),
      fixed_rig_((validate(options), filter_rig(calibration))),
      opt_(options.front_end),
      ekf_(fixed_rig_, options.filter, initial, initial_covariance),
      sensor_(std::move(sensor)),
      lmk_(options.front_end.landmarks) {
  if (!sensor_) throw InvalidArgument("StereoSlam: the landmark sensor is null");
  world_up_ = rotation_of(ekf_.world_T_head()) * RelocalisationOptions{}.head_up;
  D1_ = cal_.D1.reshape(1, 1).clone();
  D2_ = cal_.D2.reshape(1, 1).clone();
  make_undistort_maps();
}

void StereoSlam::make_undistort_maps() {
  const cv::Size size(cal_.image_size->width, cal_.image_size->height);  // known: filter_rig checked it
  cv::initUndistortRectifyMap(cal_.M1, D1_, cv::noArray(), cal_.M1, size, CV_16SC2, undistort_map_[0][0],
                              undistort_map_[0][1]);
  cv::initUndistortRectifyMap(cal_.M2, D2_, cv::noArray(), cal_.M2, size, CV_16SC2, undistort_map_[1][0],
                              undistort_map_[1][1]);
}

camera::Rigd StereoSlam::begin_frame(const cv::Mat& left_in, const cv::Mat& right_in, double dt, cv::Mat& left,
                                     cv::Mat& right, const std::optional<cga::Motord>& head_T_left,
                                     const std::optional<cga::Motord>& head_T_right) {
  left = horopter::detail::to_grey(left_in, "StereoSlam::process: the left image");
  right = horopter::detail::to_grey(right_in, "StereoSlam::process: the right image");
  check_stereo_frame(fixed_rig_, left, right);
  if (!std::isfinite(dt) || dt < 0) throw InvalidArgument("StereoSlam::process: dt must be finite and >= 0", {}, std::to_string(dt));
  if (head_T_left.has_value() != head_T_right.has_value())
    throw InvalidArgument("StereoSlam::process: give both head_T_left and head_T_right or neither");
  camera::Rigd rig = fixed_rig_;
  if (head_T_left) {
    std::vector<cga::Motord> poses{*head_T_left, *head_T_right};
    try {
      rig.set_head_T_cameras(poses);  // finite, rigid, non-zero baseline
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("StereoSlam::process: the per-frame rig is invalid: " + e.message(), {}, e.value());
    }
  }
  ekf_.set_rig(rig);  // throws before changing anything
  return rig;
}

std::optional<Patch> StereoSlam::predicted_template(const Feature& f, const Vec3& X, const camera::Rigd& rig, int c,
                                                    const cga::Motord& world_T_cam) const {
  if (!f.patch.world_T_camera || f.patch.size == 2 * opt_.patch_half + 1)
    return f.patch;  // stored unwarped (or loaded from an old map)
  const double cos_max = std::cos(opt_.max_view_angle_deg * std::numbers::pi / 180.0);
  const cga::Motord& src = *f.patch.world_T_camera;
  const Vec3 r0 = (X - translation_of(src)).normalized(), r1 = (X - translation_of(world_T_cam)).normalized();
  if (r0.dot(r1) < cos_max) return std::nullopt;
  Eigen::Matrix2d A;
  try {
    A = patch_warp_jacobian(rig.left().model, src, c == 0 ? rig.left().model : rig.right().model, world_T_cam, X);
  } catch (const InvalidArgument&) {
    return std::nullopt;  // behind a camera or seen edge-on: no prediction of the appearance
  }
  const double scale = std::sqrt(std::abs(A.determinant()));
  if (!(scale <= opt_.max_scale_change && scale * opt_.max_scale_change >= 1.0)) return std::nullopt;
  return warp_patch(f.patch, A, opt_.patch_half);
}

StereoSlam::Search StereoSlam::search(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                      FrontEndReport& rep) const {
  Search s;
  const cga::Motord world_T_head = ekf_.world_T_head();
  const cga::Motord world_T_cam[2] = {world_T_head * rig.left().head_T_camera, world_T_head * rig.right().head_T_camera};
  for (int id : ekf_.features_in_view()) {
    const Feature* f = ekf_.find_feature(id);
    const auto pred = ekf_.predict_measurement(id);
    if (!f || !pred || f->patch.size == 0) continue;
    // Template per camera: the stored patch warped into the predicted view.
    std::optional<Patch> tmpl[2];
    const Vec3 X = ekf_.feature_position(id);
    for (int c = 0; c < 2; ++c)
      if (pred->in_view[c]) tmpl[c] = predicted_template(*f, X, rig, c, world_T_cam[c]);
    if (!tmpl[0] && !tmpl[1]) {
      s.not_searched.push_back(id);
      ++rep.not_searched;
      continue;
    }
    ++rep.searched;
    StereoObservation o;
    o.id = id;
    double sigma = 0;
    for (int c = 0; c < 2; ++c) {
      if (!pred->in_view[c] || !tmpl[c]) continue;
      const Vec2 z = pred->z.segment<2>(2 * c);
      const Eigen::Matrix2d S = pred->S.block<2, 2>(2 * c, 2 * c);
      const auto m = active_search(c == 0 ? left : right, *tmpl[c], z, S, opt_.search_sigma, opt_.min_score,
                                   opt_.max_search_radius, opt_.search_margin);
      if (!m) continue;
      (c == 0 ? o.has_left : o.has_right) = true;
      (c == 0 ? o.left : o.right) = m->uv;
      sigma = std::max(sigma, std::sqrt(std::max(pred->S(2 * c, 2 * c), pred->S(2 * c + 1, 2 * c + 1))));
    }
    if (o.has_left || o.has_right) {
      s.sigma.push_back(sigma);
      ++rep.found;
      s.tracked.push_back(o.has_left ? o.left : Vec2(pred->z.head<2>()));
      s.observations.push_back(o);
    }
  }
  return s;
}

void StereoSlam::defer_uncertain(Search& s, FrontEndReport& rep) const {
  if (!(opt_.uncertain_sigma_px > 0)) return;
  std::vector<int> uncertain;
  for (std::size_t i = 0; i < s.observations.size(); ++i)
    if (s.sigma[i] > opt_.uncertain_sigma_px) uncertain.push_back(static_cast<int>(i));
  if (uncertain.empty()) return;
  // Uncertain matches are kept only when at least min_consensus of them
  // support one another; the certain ones always go to the update (the chi^2
  // gate decides), whether in the support or not.
  bool agreed = false;
  std::vector<char> in_support(s.observations.size(), 0);
  if (static_cast<int>(uncertain.size()) >= opt_.min_consensus) {
    const std::vector<int> support = ekf_.consensus(s.observations, uncertain, opt_.consensus_px);
    int n_unc = 0;
    for (int i : support) n_unc += s.sigma[static_cast<std::size_t>(i)] > opt_.uncertain_sigma_px ? 1 : 0;
    agreed = n_unc >= opt_.min_consensus;
    for (int i : support) in_support[static_cast<std::size_t>(i)] = 1;
  }
  // Held-back matches stay in `tracked`: the features are there, new corners keep away.
  std::vector<StereoObservation> kept;
  std::vector<double> kept_sigma;
  for (std::size_t i = 0; i < s.observations.size(); ++i) {
    if (s.sigma[i] <= opt_.uncertain_sigma_px || (agreed && in_support[i])) {
      kept.push_back(s.observations[i]);
      kept_sigma.push_back(s.sigma[i]);
    } else {
      s.not_searched.push_back(s.observations[i].id);  // held back: not a failure
      ++rep.deferred;
    }
  }
  s.observations = std::move(kept);
  s.sigma = std::move(kept_sigma);
}

void StereoSlam::manage_map(FrontEndReport& rep) {
  // Bounded map full: make room by evicting the least established features
  // that are not in view now (fewest accepted measurements, then the longest
  // unseen), so that the ones the loop needs stay (Sec. 4.4); with
  // evict_unseen_after > 0, the features unseen for longer than that go first.
  const int room = ekf_.options().max_features - ekf_.feature_count();
  if (room >= opt_.max_new_per_frame) return;
  std::vector<int> in_view = ekf_.features_in_view();
  std::sort(in_view.begin(), in_view.end());
  std::vector<const Feature*> cand;
  for (const Feature& f : ekf_.features())
    if (!std::binary_search(in_view.begin(), in_view.end(), f.id)) cand.push_back(&f);
  const long now = ekf_.frame();
  const long horizon = opt_.evict_unseen_after;
  const auto stale = [&](const Feature* f) { return horizon > 0 && now - f->last_matched > horizon; };
  std::sort(cand.begin(), cand.end(), [&](const Feature* a, const Feature* b) {
    if (stale(a) != stale(b)) return stale(a);
    if (stale(a)) return a->last_matched < b->last_matched;
    return a->times_matched != b->times_matched ? a->times_matched < b->times_matched : a->last_matched < b->last_matched;
  });
  std::vector<int> evict;
  for (std::size_t k = 0; k < cand.size() && static_cast<int>(evict.size()) < opt_.max_new_per_frame - room; ++k)
    evict.push_back(cand[k]->id);
  for (int id : evict) ekf_.remove_feature(id);
  rep.evicted = static_cast<int>(evict.size());
}

FrontEndReport StereoSlam::process(const cv::Mat& left_in, const cv::Mat& right_in, double dt,
                                   const std::optional<cga::Motord>& head_T_left,
                                   const std::optional<cga::Motord>& head_T_right) {
  const auto t_start = Clock::now();
  cv::Mat left, right;
  const camera::Rigd rig = begin_frame(left_in, right_in, dt, left, right, head_T_left, head_T_right);
  FrontEndReport rep;
  // 7a. the landmark sensor first: the full pass on every k-th frame (and
  // while lost), else the predicted regions when asked for. Serial: what it
  // throws leaves the filter as it was. Concurrent: it runs on a second
  // thread while the points are searched and updated (it reads only the
  // images, the rig and the regions, predicted before the filter changes).
  const bool full = sensor_ && (frames_ % lmk_.every == 0 || lost_);
  std::vector<LandmarkRegion> regions;
  if (sensor_ && !full && lmk_.predicted) regions = predicted_regions(rig, dt);
  const bool sensing = full || !regions.empty();
  const std::vector<LandmarkRegion>* where = full ? nullptr : &regions;
  LandmarkStageReport sensed;
  std::future<void> pending;
  if (sensing && lmk_.concurrent)
    pending = std::async(std::launch::async, [&] { sense_landmarks(left, right, rig, sensed, where); });
  else if (sensing)
    sense_landmarks(left, right, rig, rep.landmarks, where);

  auto t0 = Clock::now();  // 1. predict (Eq. 13)
  if (frames_ > 0 && dt > 0) ekf_.predict(dt);
  rep.predict_us = us_since(t0);

  t0 = Clock::now();  // 2. active search, 3. defer the uncertain matches
  Search s = search(left, right, rig, rep);
  defer_uncertain(s, rep);
  rep.search_us = us_since(t0);

  t0 = Clock::now();  // 4. update (chi^2 gate, deletion policy)
  rep.update = ekf_.update(s.observations, s.not_searched);
  rep.update_us = us_since(t0);
  rep.observations = std::move(s.observations);

  // The concurrent sensor joins here. What it threw is rethrown once the
  // frame's points are done (the filter then holds this frame without landmarks).
  std::exception_ptr sensor_error;
  if (pending.valid()) {
    t0 = Clock::now();
    try {
      pending.get();
      rep.landmarks = std::move(sensed);
    } catch (...) {
      sensor_error = std::current_exception();
    }
    rep.landmarks.wait_us = us_since(t0);
  }

  // 7b. landmarks: update, or relocalise a lost head.
  if (sensor_ && !sensor_error) use_landmarks(rep);

  t0 = Clock::now();  // 5. manage the map, 6. initialise new features
  if (rep.update.accepted < opt_.target_in_view) {
    manage_map(rep);
    rep.initialised = initialise_features(left, right, s.tracked);
  }
  rep.init_us = us_since(t0);
  if (sensor_ && starved_frames_ == 0 && !lost_) {
    int next = id_watermark_;
    for (const Feature& f : ekf_.features()) next = std::max(next, f.id + 1);
    id_watermark_ = next;
  }
  ++frames_;
  rep.total_us = us_since(t_start);
  if (sensor_error) std::rethrow_exception(sensor_error);
  return rep;
}

std::vector<LandmarkRegion> StereoSlam::predicted_regions(const camera::Rigd& rig, double dt) const {
  std::vector<LandmarkRegion> out;
  if (!std::isfinite(dt) || dt < 0) throw InvalidArgument("StereoSlam::predicted_regions: dt must be finite and >= 0", {}, std::to_string(dt));
  const Variant var = ekf_.variant();
  VecX x = ekf_.head_parameters();
  if (frames_ > 0 && dt > 0) x = head_predict(var, x, dt);  // the mean of predict(dt)
  Mat3 R;  // world_T_head
  Vec3 t;
  head_pose(var, x, R, t);
  const Mat3 hRl = rotation_of(rig.left().head_T_camera);
  const Vec3 htl = translation_of(rig.left().head_T_camera);
  const camera::PinholeCamerad& cam = rig.left().model;
  const cv::Rect image(0, 0, cam.width(), cam.height());
  const double tol = lmk_.region_size_tolerance;
  const auto add = [&](const Vec3& centre_world, const Vec3& normal_world, int id) {
    const Vec3 c = hRl.transpose() * (R.transpose() * (centre_world - t) - htl);  // left camera frame
    const Vec3 n = hRl.transpose() * (R.transpose() * normal_world);
    if (!c.allFinite() || !(c.z() >= lmk_.min_depth) || !(n.dot(c) < 0)) return;  // behind, or seen from its back
    // Undistorted pixels of the left camera matrix (no skew: filter_rig).
    const double u = cam.fx() * c.x() / c.z() + cam.cx(), v = cam.fy() * c.y() / c.z() + cam.cy();
    const double size = cam.fy() * lmk_.region_object_size / c.z();
    const double half = 0.5 * size * tol + lmk_.region_margin_px;
    const auto clampd = [](double a) { return std::clamp(a, -1e6, 1e6); };
    const double x0 = clampd(std::floor(u - half)), y0 = clampd(std::floor(v - half));
    const double x1 = clampd(std::ceil(u + half)) + 1, y1 = clampd(std::ceil(v + half)) + 1;
    const cv::Rect box = cv::Rect(cv::Point(int(x0), int(y0)), cv::Point(int(x1), int(y1))) & image;
    LandmarkRegion r;
    r.box = box;
    r.min_size_px = std::max(lmk_.min_size_px, int(std::floor(size / tol)));
    r.max_size_px = int(std::min(std::ceil(size * tol), 1e6));
    r.landmark = id;
    r.min_depth = c.z() / tol;  // box size ~ 1 / depth: the same tolerance
    r.max_depth = c.z() * tol;
    if (box.empty() || r.max_size_px < r.min_size_px || std::min(box.width, box.height) < r.min_size_px) return;
    out.push_back(r);
  };
  for (const MapLandmark& l : ekf_.landmarks()) add(l.centre, l.normal(), l.id);
  for (const Tentative& k : tentative_) add(k.centre, k.normal, -1);
  return out;
}

void StereoSlam::sense_landmarks(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                 LandmarkStageReport& rep, const std::vector<LandmarkRegion>* regions) {
  const auto t0 = Clock::now();
  LandmarkSensing found = regions ? sensor_->sense_regions(left, right, rig, *regions) : sensor_->sense(left, right, rig);
  rep.ran = true;
  rep.full = regions == nullptr;
  rep.regions = regions ? static_cast<int>(regions->size()) : 0;
  rep.detections = found.detections;
  rep.pairs = found.pairs;
  rep.failed = found.failed;
  rep.detect_us = found.detect_us;
  rep.landmark_us = found.landmark_us;
  for (LandmarkObservation& z : found.observations) {
    try {
      validate_landmark_observation(z, "StereoSlam::process");
      rep.observations.push_back(std::move(z));
    } catch (const InvalidArgument&) {
      ++rep.invalid;  // e.g. behind the head: not used, the filter never sees it
    }
  }
  rep.us = us_since(t0);
  rep.sense_us = rep.us;
}

void StereoSlam::confirm_new_landmarks(LandmarkStageReport& lr) {
  const long now = frames_;
  std::erase_if(tentative_, [&](const Tentative& c) { return now - c.last_frame > lmk_.confirm_within; });
  const double new_d2 = chi2_quantile(ekf_.options().landmark_new_probability, kLandmarkDim);
  const cga::Motord world_T_head = ekf_.world_T_head();
  const Mat3 R = rotation_of(world_T_head);
  const Vec3 t = translation_of(world_T_head);
  const double cos_max = std::cos(lmk_.confirm_angle_deg * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < lr.observations.size(); ++i) {
    if (lr.update.landmark_ids[i] >= 0 || !(lr.update.distances[i] > new_d2)) continue;  // explained, or ambiguous
    const LandmarkObservation& z = lr.observations[i];
    const Vec3 c = R * z.centre + t, n = R * z.normal;
    auto it = std::find_if(tentative_.begin(), tentative_.end(), [&](const Tentative& k) {
      return k.last.label == z.label && k.last_frame < now && (k.centre - c).norm() <= lmk_.confirm_distance &&
             k.normal.dot(n) >= cos_max;
    });
    if (it == tentative_.end()) {
      tentative_.push_back({z, c, n, 1, now});
      it = tentative_.end() - 1;
    } else {
      *it = {z, it->centre, it->normal, it->seen + 1, now};  // anchored at the first sighting
    }
    if (it->seen < lmk_.confirm_sightings) continue;
    // Not a second landmark on top of a mapped one (a shifted box on the same poster).
    const bool on_a_landmark = lmk_.min_landmark_separation > 0 &&
                               std::any_of(ekf_.landmarks().begin(), ekf_.landmarks().end(), [&](const MapLandmark& l) {
                                 return l.label == z.label && (l.centre - c).norm() < lmk_.min_landmark_separation &&
                                        l.normal().dot(n) >= cos_max;
                               });
    if (on_a_landmark) {
      tentative_.erase(it);
      continue;
    }
    std::optional<int> id;
    try {
      id = ekf_.add_landmark(z);
    } catch (const InvalidArgument&) {
      id.reset();  // e.g. a degenerate covariance at this pose: the filter is unchanged
    }
    tentative_.erase(it);
    if (!id) continue;
    lr.update.landmark_ids[i] = *id;
    ++lr.update.added;
    --lr.update.rejected;
  }
}

void StereoSlam::use_landmarks(FrontEndReport& rep) {
  LandmarkStageReport& lr = rep.landmarks;
  const auto t0 = Clock::now();
  // Lost: enough features predicted in view, too few accepted, lost_after frames running.
  const int need = ekf_.options().min_matched;
  const bool starved = rep.update.predicted_in_view >= std::max(need, 1) && rep.update.accepted < need;
  starved_frames_ = starved ? starved_frames_ + 1 : 0;
  if (!lost_ && starved_frames_ >= lmk_.lost_after) lost_ = true;
  if (lost_ && !starved) {
    // Tracking regained on the map's own features (those from before the
    // head was lost; features initialised since do not count): the pose is
    // where the map says, no fix needed (black frames without a jump).
    std::vector<int> refused = rep.update.rejected_ids;
    std::sort(refused.begin(), refused.end());
    int old_accepted = 0;
    for (const StereoObservation& o : rep.observations)
      if (o.id < id_watermark_ && !std::binary_search(refused.begin(), refused.end(), o.id)) ++old_accepted;
    if (old_accepted >= std::max(need, 1)) {
      lost_ = false;
      lr.regained = true;
      tentative_.clear();
    }
  }
  lr.lost = lost_;
  if (!lr.ran || lr.observations.empty()) {
    lr.us += us_since(t0);
    return;
  }
  if (!lost_) {
    // No first sightings while starved: the pose may already be wrong (a kidnap not yet declared).
    const bool may_add = starved_frames_ == 0;
    lr.update = ekf_.update_landmarks(lr.observations, may_add && lmk_.confirm_sightings <= 1);
    lr.updated = true;
    if (may_add && lmk_.confirm_sightings > 1) confirm_new_landmarks(lr);
    lr.tentative = static_cast<int>(tentative_.size());
    lr.us += us_since(t0);
    return;
  }
  if (static_cast<int>(lr.observations.size()) >= lmk_.relocalise_min_landmarks && ekf_.landmark_count() >= 2) {
    RelocalisationOptions ro;
    ro.min_landmarks = lmk_.relocalise_min_landmarks;
    ro.max_centre_residual = lmk_.relocalise_max_centre_residual;
    ro.max_normal_residual = lmk_.relocalise_max_normal_residual;
    if (lmk_.relocalise_max_tilt_deg > 0) {
      ro.world_up = world_up_;
      ro.max_tilt = lmk_.relocalise_max_tilt_deg * std::numbers::pi / 180.0;
    }
    lr.fix = relocalise(ekf_.landmarks(), lr.observations, ro);
    if (lr.fix && !lr.fix->ambiguous && lr.fix->matched >= lmk_.relocalise_min_landmarks) {
      // The features initialised since the last good frame were placed from an unknown pose.
      std::vector<int> stale;
      for (const Feature& f : ekf_.features())
        if (f.id >= id_watermark_) stale.push_back(f.id);
      for (int id : stale) ekf_.remove_feature(id);
      lr.removed_features = static_cast<int>(stale.size());
      Eigen::Matrix<double, 12, 12> P = Eigen::Matrix<double, 12, 12>::Zero();
      const auto sq = [](double v) { return v * v; };
      P.diagonal() << Vec3::Constant(sq(lmk_.fix_sigma_rotation)), Vec3::Constant(sq(lmk_.fix_sigma_position)),
          Vec3::Constant(sq(lmk_.fix_sigma_velocity)), Vec3::Constant(sq(lmk_.fix_sigma_angular_velocity));
      ekf_.reset_head(lr.fix->world_T_head, P);
      // The matched observations restore the head-landmark correlation (no new landmarks from this frame).
      std::vector<LandmarkObservation> matched;
      for (std::size_t i = 0; i < lr.observations.size(); ++i)
        if (lr.fix->landmark_ids[i] >= 0) matched.push_back(lr.observations[i]);
      lr.update = ekf_.update_landmarks(matched, false);
      lr.updated = true;
      lr.relocalised = true;
      lost_ = false;
      starved_frames_ = 0;
      tentative_.clear();
    }
  }
  lr.us += us_since(t0);
}

int StereoSlam::initialise_features(const cv::Mat& left, const cv::Mat& right, const std::vector<Vec2>& tracked) {
  const camera::Rigd& rig = ekf_.rig();
  const cga::Motord right_T_left = rig.right_T_left();
  const Mat3 R = rotation_of(right_T_left);
  const Vec3 t = translation_of(right_T_left);
  cv::Mat K1 = cal_.M1;
  cv::Mat uL, uR;  // cv::undistort(left, uL, K1, D1_, K1), with the maps made once
  cv::remap(left, uL, undistort_map_[0][0], undistort_map_[0][1], cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(right, uR, undistort_map_[1][0], undistort_map_[1][1], cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  const Mat3 K1e = rig.left().model.K(), K2e = rig.right().model.K();

  // Corners away from the tracked features (their positions undistorted like the image).
  cv::Mat mask(left.size(), CV_8U, cv::Scalar(0));
  const int b = std::max(opt_.border, std::max(opt_.patch_half, opt_.patch_source_half) + 2);
  mask(cv::Rect(b, b, left.cols - 2 * b, left.rows - 2 * b)).setTo(255);
  if (!tracked.empty()) {
    std::vector<cv::Point2f> tz, tu;
    for (const Vec2& z : tracked) tz.emplace_back(float(z.x()), float(z.y()));
    cv::undistortPoints(tz, tu, K1, D1_, cv::noArray(), K1);
    for (const auto& p : tu)
      cv::circle(mask, cv::Point(int(std::lround(p.x)), int(std::lround(p.y))), int(opt_.corner_min_distance),
                 cv::Scalar(0), -1);
  }
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(uL, corners, opt_.corner_candidates, 0.01, opt_.corner_min_distance, mask, 3);
  if (corners.empty()) return 0;
  // Integer positions (the stereo matcher's fast path).
  for (auto& p : corners) p = cv::Point2f(std::round(p.x), std::round(p.y));

  // F of the current rig (verging eyes included): x_r^T F x_l = 0 in undistorted pixels.
  const Mat3 F = camera::fundamental_matrix(rig.left().model, rig.right().model, right_T_left);
  cv::Matx33d Fcv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Fcv(i, j) = F(i, j);

  stereo::ZnccMatcher matcher(uL, uR, opt_.matcher);
  std::vector<stereo::Match> matches = matcher.match_epipolar(corners, Fcv);
  std::sort(matches.begin(), matches.end(), [](const auto& a, const auto& c) { return a.score > c.score; });

  const cga::Motord world_T_left = ekf_.world_T_head() * rig.left().head_T_camera;  // adding features does not move the head
  Eigen::Matrix<double, 3, 4> P1, P2;
  P1 << K1e, Vec3::Zero();
  P2 << K2e * R, K2e * t;
  int added = 0;
  for (const stereo::Match& m : matches) {
    if (added >= opt_.max_new_per_frame) break;
    const auto X = stereo::triangulate_dlt(P1, P2, Vec2(double(m.left.x), double(m.left.y)), Vec2(double(m.right.x), double(m.right.y)),
                                           opt_.sigma_triangulation_px);
    if (!X || !X->X.allFinite() || X->X.z() < opt_.min_depth || X->X.z() > opt_.max_depth) continue;
    const Vec3 Xr = R * X->X + t;
    if (Xr.z() < opt_.min_depth) continue;
    // Patch from the raw (distorted) left image at the point's predicted pixel,
    // which is what the measurement model predicts.
    const Vec2 uv = rig.left().model.project(X->X);
    if (!rig.left().model.in_image(uv, b)) continue;
    auto patch = extract_patch(left, uv, std::max(opt_.patch_half, opt_.patch_source_half));
    if (!patch) continue;
    patch->world_T_camera = world_T_left;
    const Mat3 head_R_left = rotation_of(rig.left().head_T_camera);
    const Vec3 p_head = head_R_left * X->X + translation_of(rig.left().head_T_camera);
    const Mat3 cov_head = head_R_left * X->cov * head_R_left.transpose();
    std::optional<int> id;
    try {
      id = ekf_.add_feature(p_head, cov_head, std::move(*patch));
    } catch (const InvalidArgument&) {
      continue;  // e.g. a degenerate covariance: skip this point, the filter is unchanged
    }
    if (!id) break;  // map full
    ++added;
  }
  return added;
}

}  // namespace horopter::slam
