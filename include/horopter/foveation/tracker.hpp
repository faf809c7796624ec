#pragma once
/// @file
/// ColourTracker: the object's ellipse (centre, axes, angle) in the wide
/// view from a colour-histogram model, for the gaze controller and the
/// object window (Ude & Asfour 2008, Sec. 3: "our tracker can estimate both
/// the location and scale of the object in the image").
///
/// Model: a hue–saturation histogram (cv::calcHist, HSV, pixels of low
/// saturation or value left out: their hue is noise) of the pixels inside
/// the initial ellipse; each frame's back-projection (cv::calcBackProject)
/// gives a per-pixel likelihood, zeroed below `min_likelihood`.
///
/// Estimator: the CamShift iteration (Bradski 1998) written on our own
/// moments: the likelihood's intensity moments (cv::moments) in a search
/// window around the current ellipse (its bounding box × `search_scale`)
/// give the new centre and, through Ellipse::from_moments (semi-axes 2√λ,
/// exact for a uniform ellipse), the axes and angle; the window moves and
/// resizes with the ellipse until the centre and axes change by less than
/// `convergence_px`. Why not cv::CamShift itself: its box is sized from the
/// window of the previous iteration only (a 160 × 60 px ellipse came out as
/// 132 × 64 after one call from a smaller window) and its (width, height,
/// angle) convention swaps the axes; with our moments the ellipse is exact
/// at convergence, and one convention (Ellipse) serves the tracker and the
/// window alike.
///
/// 180° rule: an ellipse's angle is defined modulo π, and the window turns
/// by 180° when θ jumps by π. The tracker keeps, of θ + kπ, the one nearest
/// to the previous frame's angle (an unwrapped angle that may leave
/// (−π, π]); for a near-circular ellipse (b > `round_ratio` a) the major
/// axis itself is unstable, and θ + kπ/2 (with a and b swapped for odd k) is
/// allowed as well, so that the window does not turn by 90° either.
///
/// Loss and re-acquisition: the track is lost when the likelihood mass
/// (m00 / 255, in pixels) falls below `min_mass_px` or below `lost_ratio` ×
/// the previous frame's mass. While lost, each frame is searched whole: the
/// largest connected region of the thresholded likelihood with at least
/// `min_mass_px` pixels seeds the iteration, and the track resumes.
///
/// Errors (horopter::InvalidArgument): an image that is empty or not 8-bit
/// BGR, a different size than the model's image, an initial ellipse that is
/// degenerate or has fewer than `min_mass_px` coloured pixels, bad options.

#include <optional>

#include <opencv2/core.hpp>

#include "horopter/foveation/ellipse.hpp"

namespace horopter::foveation {

struct TrackerOptions {
  int hue_bins = 30;             ///< of OpenCV's hue range [0, 180)
  int saturation_bins = 32;      ///< of [0, 256)
  int min_saturation = 50;       ///< pixels below are left out of model and likelihood
  int min_value = 40;
  int min_likelihood = 40;       ///< back-projection values below (of 255) are zeroed
  double search_scale = 1.5;     ///< search window = the ellipse's bounding box × this
  int max_iterations = 10;
  double convergence_px = 0.1;
  double min_mass_px = 30;       ///< below: lost
  double lost_ratio = 0.2;       ///< mass dropping below this × the previous frame's: lost
  double round_ratio = 0.9;      ///< b / a above: near-circular (the 90° rule)
  /// Throws InvalidArgument naming the field when a value is out of range.
  void validate() const;
};

/// One frame's result.
struct TrackResult {
  bool found = false;       ///< false while the object is lost
  bool reacquired = false;  ///< found by the whole-image search this frame
  Ellipse ellipse;          ///< valid when found (the angle by the 180° rule)
  double mass_px = 0;       ///< likelihood mass m00 / 255 in the search window
};

class ColourTracker {
 public:
  /// Learns the model from the pixels of `bgr` (CV_8UC3) inside `initial`.
  ColourTracker(const cv::Mat& bgr, const Ellipse& initial, const TrackerOptions& options = {});

  /// Tracks in the next frame (same size and type).
  TrackResult track(const cv::Mat& bgr);

  [[nodiscard]] bool lost() const { return lost_; }
  [[nodiscard]] int frames_lost() const { return frames_lost_; }
  /// The last ellipse found (the one the next frame starts from).
  [[nodiscard]] const Ellipse& last() const { return last_; }
  [[nodiscard]] const TrackerOptions& options() const { return opt_; }
  /// The likelihood image of the last frame (CV_8U), of the search window
  /// or of the whole image after a whole-image search; for display.
  [[nodiscard]] const cv::Mat& likelihood() const { return likelihood_; }

 private:
  void check_image(const cv::Mat& bgr, const char* where) const;
  void back_project(const cv::Mat& bgr, const cv::Rect& roi, cv::Mat& out);
  /// The CamShift iteration from `start`; the ellipse and mass (in image coordinates).
  std::optional<std::pair<Ellipse, double>> iterate(const cv::Mat& bgr, Ellipse start);
  std::optional<Ellipse> search_whole(const cv::Mat& bgr);
  Ellipse apply_angle_rule(Ellipse e) const;

  TrackerOptions opt_;
  cv::Size size_;
  cv::Mat hist_;
  Ellipse last_;
  double last_mass_ = 0;
  bool lost_ = false;
  int frames_lost_ = 0;
  cv::Mat likelihood_;
  cv::Mat hsv_, mask_;  // per-frame buffers
};

}  // namespace horopter::foveation
