#include "horopter/slam/stereo_ekf.hpp"

#include "horopter/detail/timing.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace horopter::slam {

namespace {
using horopter::detail::Clock;
using horopter::detail::us_since;

// Acklam's rational approximation of the standard normal quantile.
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double pl = 0.02425;
  if (p < pl) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - pl) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

double wilson_hilferty(double p, int dof) {
  const double z = normal_quantile(p), k = dof;
  const double w = 1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k));
  return k * w * w * w;
}

// Exact CDF P(k/2, x/2) of chi^2 with k dof and its density, from
// P(a + 1, y) = P(a, y) - y^a e^-y / Gamma(a + 1), starting at P(1, y) =
// 1 - e^-y (even k) or P(1/2, y) = erf(sqrt y) (odd k).
double chi2_cdf(double x, int dof) {
  const double y = 0.5 * x;
  double a = dof % 2 == 0 ? 1.0 : 0.5;
  double P = dof % 2 == 0 ? -std::expm1(-y) : std::erf(std::sqrt(y));
  for (; a + 0.5 < 0.5 * dof; a += 1.0) P -= std::exp(a * std::log(y) - y - std::lgamma(a + 1.0));
  return P;
}
double chi2_pdf(double x, int dof) {
  const double k = 0.5 * dof;
  return std::exp((k - 1) * std::log(x) - 0.5 * x - k * std::log(2.0) - std::lgamma(k));
}
}  // namespace

double chi2_quantile(double p, int dof) {
  if (!(p > 0 && p < 1) || dof < 1)
    throw InvalidArgument("chi2_quantile: p must be in (0, 1) and dof >= 1", {},
                          "p " + std::to_string(p) + ", dof " + std::to_string(dof));
  if (dof == 2) return -2.0 * std::log1p(-p);
  double x = std::max(wilson_hilferty(p, dof), 1e-3);
  if (dof > 200) return x;
  for (int it = 0; it < 50; ++it) {  // Newton on the exact CDF: 3-6 steps from the Wilson-Hilferty start
    const double step = (chi2_cdf(x, dof) - p) / chi2_pdf(x, dof);
    const double next = std::max(x - step, 0.5 * x);
    const bool done = std::abs(next - x) <= 1e-14 * x;
    x = next;
    if (done) break;
  }
  return x;
}

StereoEkf::StereoEkf(const camera::Rigd& rig, const FilterOptions& options, const HeadState& initial,
                     const Eigen::Matrix<double, 12, 12>& initial_covariance)
    : rig_(rig), view_(rig), opt_(options) {
  validate(opt_);
  for (int m = 1; m <= 5; ++m) gate_[m] = chi2_quantile(opt_.gate_probability, m);
  landmark_new_ = chi2_quantile(opt_.landmark_new_probability, kLandmarkDim);
  if (!is_finite(initial.world_T_head) || !initial.v.allFinite() || !initial.w.allFinite() ||
      !initial_covariance.allFinite())
    throw InvalidArgument("StereoEkf: non-finite initial state or covariance");
  if (!(initial.world_T_head.unit_error() <= 1e-6))
    throw InvalidArgument("StereoEkf: the initial pose is not a unit motor (|M M~ - 1|)", {},
                          std::to_string(initial.world_T_head.unit_error()));
  if ((initial_covariance - initial_covariance.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1 + initial_covariance.cwiseAbs().maxCoeff()))
    throw InvalidArgument("StereoEkf: initial covariance is not symmetric");
  HeadState h = initial;
  h.world_T_head = cga::orthogonalize(initial.world_T_head);
  head_ = head_to_params(opt_.variant, h);
  nh_ = head_dim(opt_.variant);
  n_ = nh_;
  reserve(nh_ + 3 * 16);
  const MatX T = head_perturbation_map(opt_.variant, head_);
  const MatX P0 = T * initial_covariance * T.transpose();
  P_.topLeftCorner(nh_, nh_) = P0;
}

StereoEkf::StereoEkf(const camera::Rigd& rig, const FilterOptions& options, const FilterSnapshot& s)
    : rig_(rig), view_(rig), opt_(options) {
  opt_.variant = s.variant;
  validate(opt_);
  for (int m = 1; m <= 5; ++m) gate_[m] = chi2_quantile(opt_.gate_probability, m);
  landmark_new_ = chi2_quantile(opt_.landmark_new_probability, kLandmarkDim);
  validate_snapshot(s);
  head_ = s.head;
  nh_ = head_dim(s.variant);
  features_ = s.features;
  landmarks_ = s.landmarks;
  n_ = static_cast<int>(s.covariance.rows());
  reserve(n_);
  P_.topLeftCorner(n_, n_) = s.covariance;
  frame_ = s.frame;
  next_id_ = s.next_id;
  next_landmark_id_ = s.next_landmark_id;
}

void StereoEkf::validate_snapshot(const FilterSnapshot& s) const {
  if (s.head.size() != head_params(s.variant) || !s.head.allFinite())
    throw InvalidArgument("StereoEkf: snapshot head has the wrong size or is not finite");
  // The blocks (features and landmarks, each list in increasing offset)
  // tile the covariance after the head without gaps.
  std::vector<std::pair<int, int>> blocks;  // (offset, size)
  std::unordered_set<int> ids;
  int prev = -1;
  for (const Feature& f : s.features) {
    if (f.offset <= prev) throw InvalidArgument("StereoEkf: snapshot feature offsets are inconsistent", {}, std::to_string(f.id));
    prev = f.offset;
    if (!ids.insert(f.id).second || f.id < 0 || f.id >= s.next_id)
      throw InvalidArgument("StereoEkf: snapshot feature ids are invalid", {}, std::to_string(f.id));
    if (!f.y.allFinite()) throw InvalidArgument("StereoEkf: snapshot feature is not finite", {}, std::to_string(f.id));
    blocks.emplace_back(f.offset, feature_dim(f.type));
  }
  ids.clear();
  prev = -1;
  for (const MapLandmark& l : s.landmarks) {
    if (l.offset <= prev) throw InvalidArgument("StereoEkf: snapshot landmark offsets are inconsistent", {}, std::to_string(l.id));
    prev = l.offset;
    if (!ids.insert(l.id).second || l.id < 0 || l.id >= s.next_landmark_id)
      throw InvalidArgument("StereoEkf: snapshot landmark ids are invalid", {}, std::to_string(l.id));
    if (l.label.empty()) throw InvalidArgument("StereoEkf: snapshot landmark has no label", {}, std::to_string(l.id));
    if (!l.centre.allFinite() || !is_landmark_frame(l.frame))
      throw InvalidArgument("StereoEkf: snapshot landmark is not finite or its frame is not a rotation", {}, std::to_string(l.id));
    blocks.emplace_back(l.offset, kLandmarkDim);
  }
  std::sort(blocks.begin(), blocks.end());
  int off = head_dim(s.variant);
  for (const auto& [o, d] : blocks) {
    if (o != off) throw InvalidArgument("StereoEkf: snapshot block offsets leave a gap or overlap", {}, std::to_string(o));
    off += d;
  }
  if (s.covariance.rows() != off || s.covariance.cols() != off || !s.covariance.allFinite())
    throw InvalidArgument("StereoEkf: snapshot covariance has the wrong size or is not finite");
}

void StereoEkf::reserve(int n) {
  if (P_.rows() >= n) return;
  int cap = std::max<int>(n, static_cast<int>(P_.rows() * 2));
  MatX Q = MatX::Zero(cap, cap);
  if (n_ > 0 && P_.rows() > 0) Q.topLeftCorner(n_, n_).triangularView<Eigen::Lower>() = P_.topLeftCorner(n_, n_);
  P_.swap(Q);
}

void StereoEkf::set_rig(const camera::Rigd& rig) {
  StereoView view(rig);  // before anything changes
  rig_ = rig;
  view_ = std::move(view);
}

MatX StereoEkf::sym_block(int off, int size) const {
  return P_.block(off, off, size, size).selfadjointView<Eigen::Lower>();
}

void StereoEkf::predict(double dt) {
  if (!(dt >= 0) || !std::isfinite(dt)) throw InvalidArgument("StereoEkf::predict: dt must be finite and >= 0", {}, std::to_string(dt));
  const auto t0 = Clock::now();
  MatX F, G;
  const VecX xn = head_predict(opt_.variant, head_, dt, &F, &G);
  const Eigen::Matrix<double, 6, 6> Qn = impulse_covariance(dt, opt_.sigma_accel, opt_.sigma_alpha);
  const MatX Phh = sym_block(0, nh_);
  if (n_ > nh_) {
    const int nf = n_ - nh_;
    auto Pfh = P_.block(nh_, 0, nf, nh_);
    if (opt_.variant == Variant::ErrorState) {
      // Invariant error: an angular-velocity error dw (and impulse W) turns the
      // rotation error by B (dw + W), which moves each Xyz feature's error by
      // C_f (dw + W), C_f = [X_f]x B. f+ = f + C (dw + W):
      //   P_fh+ = (P_fh + C P_wh) F^T + C Q_W G_W^T
      //   P_ff+ = P_ff + C A^T + A C^T + C (P_ww + Q_W) C^T,  A = P_fw
      // the last line as two symmetric rank-3 updates of the feature block.
      const Mat3 B = rotation_error_rate(xn.segment<4>(3), head_.segment<3>(10), dt);
      MatX C = MatX::Zero(nf, 3);
      bool any = false;
      for (const Feature& f : features_)
        if (feature_is_invariant(opt_.variant, f.type)) {
          C.middleRows<3>(f.offset - nh_) = skew(f.y.head<3>()) * B;
          any = true;
        }
      if (any) {
        const MatX A = Pfh.middleCols<3>(9);
        const Mat3 Qw = Qn.bottomRightCorner<3, 3>();
        const Mat3 M = Phh.block<3, 3>(9, 9) + Qw;
        const MatX Pfh_new = (MatX(Pfh) + C * Phh.middleRows<3>(9)) * F.transpose() +
                             C * Qw * G.middleCols<3>(3).transpose();
        const MatX W = A + 0.5 * C * M;
        auto Pff = P_.block(nh_, nh_, nf, nf).selfadjointView<Eigen::Lower>();
        Pff.rankUpdate(C + W, 0.5);
        Pff.rankUpdate(C - W, -0.5);
        Pfh = Pfh_new;
      } else {
        const MatX Cn = Pfh * F.transpose();
        Pfh = Cn;
      }
    } else {
      // cross blocks P_{f,h} <- P_{f,h} F^T (stored below the head block)
      const MatX Cn = Pfh * F.transpose();
      Pfh = Cn;
    }
  }
  P_.topLeftCorner(nh_, nh_) = F * Phh * F.transpose() + G * Qn * G.transpose();
  head_ = xn;
  ++frame_;
  timings_ = StageTimings{};
  timings_.predict_us = us_since(t0);
}

namespace {
/// Index of the element with this id in a list of features or landmarks, or -1.
template <class List>
int index_by_id(const List& list, int id) {
  for (std::size_t k = 0; k < list.size(); ++k)
    if (list[k].id == id) return static_cast<int>(k);
  return -1;
}
}  // namespace

int StereoEkf::index_of(int id) const { return index_by_id(features_, id); }

const Feature* StereoEkf::find_feature(int id) const {
  const int k = index_of(id);
  return k < 0 ? nullptr : &features_[k];
}

MatX StereoEkf::append_block(const MatX& Jh) {
  const int d = static_cast<int>(Jh.rows());
  reserve(n_ + d);
  // New rows (n_.. n_+d) x the columns before them: [Jh P_hh | Jh P_h,f]
  const MatX Phh = sym_block(0, nh_);
  P_.block(n_, 0, d, nh_) = Jh * Phh;
  if (n_ > nh_) P_.block(n_, nh_, d, n_ - nh_) = (P_.block(nh_, 0, n_ - nh_, nh_) * Jh.transpose()).transpose();
  return Phh;
}

std::optional<int> StereoEkf::add_feature(const Vec3& point_head, const Mat3& cov_head, Patch patch,
                                          std::optional<FeatureType> type) {
  if (!point_head.allFinite() || !cov_head.allFinite())
    throw InvalidArgument("StereoEkf::add_feature: non-finite point or covariance");
  if ((cov_head - cov_head.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1 + cov_head.cwiseAbs().maxCoeff()))
    throw InvalidArgument("StereoEkf::add_feature: covariance is not symmetric");
  Eigen::LLT<Mat3> llt(cov_head);
  if (llt.info() != Eigen::Success) throw InvalidArgument("StereoEkf::add_feature: covariance is not positive definite");
  if (point_head.z() <= 0) throw InvalidArgument("StereoEkf::add_feature: point is behind the head");
  if (patch.size < 0 || patch.pixels.size() != static_cast<std::size_t>(patch.size) * patch.size)
    throw InvalidArgument("StereoEkf::add_feature: patch size does not match its pixels");
  if (feature_count() >= opt_.max_features) return std::nullopt;
  const auto t0 = Clock::now();
  const Vec3 anchor = view_.t[0];
  const FeatureType ft = type ? *type
                              : ((point_head - anchor).norm() > opt_.inverse_depth_beyond ? FeatureType::InverseDepth
                                                                                          : FeatureType::Xyz);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jh;
  Eigen::Matrix<double, 6, 3> Jp;
  const Vec6 y = feature_from_head_point(opt_.variant, head_, point_head, ft, anchor, &Jh, &Jp);
  const int d = feature_dim(ft);
  const MatX Jhd = Jh.topRows(d);
  const MatX Jpd = Jp.topRows(d);
  const MatX Phh = append_block(Jhd);
  P_.block(n_, n_, d, d) = Jhd * Phh * Jhd.transpose() + Jpd * cov_head * Jpd.transpose();
  Feature f;
  f.id = next_id_++;
  f.type = ft;
  f.offset = n_;
  f.y = y;
  f.last_matched = frame_;
  f.patch = std::move(patch);
  features_.push_back(std::move(f));
  n_ += d;
  timings_.manage_us += us_since(t0);
  return features_.back().id;
}

void StereoEkf::erase_block(int off, int d) {
  const int rest = n_ - off - d;
  if (rest > 0) {
    const MatX below = P_.block(off + d, 0, rest, off);
    P_.block(off, 0, rest, off) = below;
    const MatX tail = P_.block(off + d, off + d, rest, rest).triangularView<Eigen::Lower>();
    P_.block(off, off, rest, rest).triangularView<Eigen::Lower>() = tail;
  }
  for (Feature& f : features_)
    if (f.offset > off) f.offset -= d;
  for (MapLandmark& l : landmarks_)
    if (l.offset > off) l.offset -= d;
  n_ -= d;
}

void StereoEkf::erase_feature_at(std::size_t k) {
  const int off = features_[k].offset, d = feature_dim(features_[k].type);
  features_.erase(features_.begin() + static_cast<std::ptrdiff_t>(k));
  erase_block(off, d);
}

void StereoEkf::remove_feature(int id) {
  const int k = index_of(id);
  if (k < 0) throw InvalidArgument("StereoEkf::remove_feature: unknown feature id", {}, std::to_string(id));
  erase_feature_at(static_cast<std::size_t>(k));
}

bool StereoEkf::in_view(const StereoPrediction& p, int c) const {
  return p.front[c] && view_.camera[c].in_image(p.z.segment<2>(2 * c), opt_.image_border);
}

MatX StereoEkf::feature_innovation_covariance(const MatX& Hh, const MatX& Hf, const Feature& f) const {
  return block_innovation_covariance(Hh, Hf, f.offset, feature_dim(f.type), MatX());
}

MatX StereoEkf::block_innovation_covariance(const MatX& Hh, const MatX& Hf, int off, int d, const MatX& R) const {
  const MatX HfPfh = Hf * P_.block(off, 0, d, nh_);
  MatX S = Hh * sym_block(0, nh_) * Hh.transpose() + Hf * sym_block(off, d) * Hf.transpose();
  const MatX X = HfPfh * Hh.transpose();
  S += X + X.transpose();
  if (R.size() > 0)
    S += R;
  else
    S.diagonal().array() += opt_.sigma_pixel * opt_.sigma_pixel;
  return S;
}

bool StereoEkf::passes_gate(const Eigen::VectorXd& nu, const MatX& S, double* d2) const {
  const double m2 = nu.dot(S.ldlt().solve(nu));
  if (d2) *d2 = m2;
  return m2 <= gate_[nu.size()];
}

std::optional<MeasurementPrediction> StereoEkf::predict_measurement(int id) const {
  const int k = index_of(id);
  if (k < 0) throw InvalidArgument("StereoEkf::predict_measurement: unknown feature id", {}, std::to_string(id));
  const Feature& f = features_[k];
  const StereoPrediction p = predict_stereo(opt_.variant, head_, view_, f.type, f.y);
  if (!p.front[0] && !p.front[1]) return std::nullopt;
  MeasurementPrediction m;
  m.z = p.z;
  m.S = feature_innovation_covariance(p.H_head, p.H_feat, f);
  m.in_view[0] = in_view(p, 0);
  m.in_view[1] = in_view(p, 1);
  return m;
}

std::vector<int> StereoEkf::features_in_view() const {
  std::vector<int> ids;
  for (const Feature& f : features_)
    if (in_view(predict_stereo(opt_.variant, head_, view_, f.type, f.y, false))) ids.push_back(f.id);
  return ids;
}

StereoEkf::Linearisation StereoEkf::linearise(const StereoObservation& o, int k) const {
  const Feature& f = features_[static_cast<std::size_t>(k)];
  const StereoPrediction p = predict_stereo(opt_.variant, head_, view_, f.type, f.y);
  Linearisation r;
  r.k = k;
  r.off = f.offset;
  r.dim = feature_dim(f.type);
  int rows[4];  // which of (ul, vl, ur, vr)
  const bool use[2] = {o.has_left && p.front[0], o.has_right && p.front[1]};
  const Vec2 meas[2] = {o.left, o.right};
  for (int c = 0; c < 2; ++c)
    if (use[c]) {
      rows[r.m] = 2 * c;
      rows[r.m + 1] = 2 * c + 1;
      r.nu.segment<2>(r.m) = meas[c] - p.z.segment<2>(2 * c);
      r.m += 2;
    }
  if (r.m == 0) return r;
  r.Hh.resize(r.m, nh_);
  r.Hf.resize(r.m, feature_dim(f.type));
  for (int j = 0; j < r.m; ++j) {
    r.Hh.row(j) = p.H_head.row(rows[j]);
    r.Hf.row(j) = p.H_feat.row(rows[j]);
  }
  return r;
}

void StereoEkf::add_block_columns(Eigen::Ref<MatX> cols, int off, int d, const MatX& HfT) const {
  // rows above the feature: P[off.., 0..off]^T
  cols.topRows(off).noalias() += P_.block(off, 0, d, off).transpose() * HfT;
  cols.middleRows(off, d).noalias() += sym_block(off, d) * HfT;
  const int below = n_ - off - d;
  if (below > 0) cols.bottomRows(below).noalias() += P_.block(off + d, off, below, d) * HfT;
}

Vec6 StereoEkf::corrected_feature(const Feature& f, const Eigen::VectorXd& dx, const Mat3& E, const Mat3& Jl) const {
  Vec6 y = f.y;
  if (feature_is_invariant(opt_.variant, f.type))  // X = Exp(theta) X + J_l(theta) xi_X
    y.head<3>() = E * f.y.head<3>() + Jl * dx.segment<3>(f.offset);
  else
    y.head(feature_dim(f.type)) += dx.segment(f.offset, feature_dim(f.type));
  return y;
}

std::vector<int> StereoEkf::check_observations(const std::vector<StereoObservation>& observations,
                                               const char* function) const {
  std::vector<int> idx(observations.size());
  std::unordered_set<int> seen;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const StereoObservation& o = observations[i];
    if (!seen.insert(o.id).second) throw InvalidArgument(std::string(function) + ": feature observed twice", {}, std::to_string(o.id));
    idx[i] = index_of(o.id);
    if (idx[i] < 0) throw InvalidArgument(std::string(function) + ": unknown feature id", {}, std::to_string(o.id));
    if (!o.has_left && !o.has_right)
      throw InvalidArgument(std::string(function) + ": observation without a camera", {}, std::to_string(o.id));
    if ((o.has_left && !o.left.allFinite()) || (o.has_right && !o.right.allFinite()))
      throw InvalidArgument(std::string(function) + ": non-finite measurement", {}, std::to_string(o.id));
  }
  return idx;
}

MatX StereoEkf::stacked_head_rows(const std::vector<Linearisation>& rows) const {
  int m = 0;
  for (const Linearisation& r : rows) m += r.m;
  MatX Hh(m, nh_);
  int row = 0;
  for (const Linearisation& r : rows) {
    Hh.middleRows(row, r.m) = r.Hh;
    row += r.m;
  }
  return Hh;
}

MatX StereoEkf::cross_covariance(const std::vector<Linearisation>& rows, const MatX& Hh) const {
  const auto m = Hh.rows();
  // head block column: rows 0..nh (symmetric diagonal block) and nh..n (stored below)
  MatX PHt(n_, m);
  PHt.topRows(nh_).noalias() = sym_block(0, nh_) * Hh.transpose();
  if (n_ > nh_) PHt.bottomRows(n_ - nh_).noalias() = P_.block(nh_, 0, n_ - nh_, nh_) * Hh.transpose();
  int row = 0;
  for (const Linearisation& r : rows) {
    add_block_columns(PHt.middleCols(row, r.m), r.off, r.dim, r.Hf.transpose());
    row += r.m;
  }
  return PHt;
}

MatX StereoEkf::innovation_covariance(const std::vector<Linearisation>& rows, const MatX& Hh, const MatX& PHt) const {
  MatX S = Hh * PHt.topRows(nh_);
  int row = 0;
  for (const Linearisation& r : rows) {
    S.middleRows(row, r.m).noalias() += r.Hf * PHt.middleRows(r.off, r.dim);
    row += r.m;
  }
  S = 0.5 * (S + S.transpose()).eval();
  row = 0;
  for (const Linearisation& r : rows) {  // R: the landmark's block, or sigma_pixel^2 I
    if (r.R.size() > 0)
      S.block(row, row, r.m, r.m) += r.R;
    else
      S.diagonal().segment(row, r.m).array() += opt_.sigma_pixel * opt_.sigma_pixel;
    row += r.m;
  }
  return S;
}

std::vector<StereoEkf::Linearisation> StereoEkf::gate(const std::vector<StereoObservation>& observations,
                                                      const std::vector<int>& idx, std::vector<char>& matched,
                                                      UpdateReport& rep) {
  const auto t0 = Clock::now();
  std::vector<Linearisation> accepted;
  accepted.reserve(observations.size());
  double lin_us = 0;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const auto tl = Clock::now();
    Linearisation r = linearise(observations[i], idx[i]);
    lin_us += us_since(tl);
    if (r.m == 0) continue;
    const MatX S = feature_innovation_covariance(r.Hh, r.Hf, features_[static_cast<std::size_t>(idx[i])]);
    if (passes_gate(r.nu.head(r.m), S)) {
      matched[static_cast<std::size_t>(idx[i])] = 1;
      accepted.push_back(std::move(r));
    } else {
      ++rep.rejected;
      rep.rejected_ids.push_back(observations[i].id);
    }
  }
  timings_.linearise_us = lin_us;
  timings_.gate_us = us_since(t0) - lin_us;
  return accepted;
}

Eigen::VectorXd StereoEkf::joint_update(const std::vector<Linearisation>& accepted, UpdateReport& rep) {
  const auto t0 = Clock::now();
  const MatX Hh = stacked_head_rows(accepted);
  const MatX PHt = cross_covariance(accepted, Hh);
  const MatX S = innovation_covariance(accepted, Hh, PHt);
  Eigen::VectorXd nu(PHt.cols());
  int row = 0;
  for (const Linearisation& r : accepted) {
    nu.segment(row, r.m) = r.nu.head(r.m);
    row += r.m;
  }
  Eigen::LLT<MatX> llt(S);
  if (llt.info() != Eigen::Success) throw Error("StereoEkf::update: the innovation covariance is not positive definite");
  // W = P H^T L^-T, dx = W L^-1 nu, P <- P - W W^T
  MatX Wt = PHt.transpose();
  llt.matrixL().solveInPlace(Wt);
  Eigen::VectorXd a = nu;
  llt.matrixL().solveInPlace(a);
  rep.nis = a.squaredNorm();
  const Eigen::VectorXd dx = Wt.transpose() * a;
  const MatX W = Wt.transpose();
  P_.topLeftCorner(n_, n_).selfadjointView<Eigen::Lower>().rankUpdate(W, -1.0);
  timings_.update_us = us_since(t0);
  return dx;
}

void StereoEkf::correct(const Eigen::VectorXd& dx) {
  const auto t0 = Clock::now();
  MatX J;
  head_ = head_correct(opt_.variant, head_, dx.head(nh_), &J);
  const Vec3 th = opt_.variant == Variant::ErrorState ? Vec3(dx.segment<3>(3)) : Vec3::Zero();
  const Mat3 E = cga::to_eigen(cga::exp_rotor(cga::to_vec3(th)).matrix()), Jl = cga::to_eigen(cga::so3_left_jacobian(cga::to_vec3(th)));
  for (Feature& f : features_) f.y = corrected_feature(f, dx, E, Jl);
  for (MapLandmark& l : landmarks_) {  // additive centre, frame carried by the tangent correction
    l.centre += dx.segment<3>(l.offset);
    l.frame = retract_frame(l.frame, dx.segment<2>(l.offset + 3));
  }
  if (opt_.variant != Variant::ErrorState) {
    const MatX Ph = sym_block(0, nh_);
    P_.topLeftCorner(nh_, nh_) = J * Ph * J.transpose();
    if (n_ > nh_) {
      auto C = P_.block(nh_, 0, n_ - nh_, nh_);
      const MatX Cn = C * J.transpose();
      C = Cn;
    }
  }
  timings_.correct_us = us_since(t0);
}

void StereoEkf::count_failures(const std::vector<char>& matched, const std::vector<int>& not_searched,
                               UpdateReport& rep) {
  const auto t0 = Clock::now();
  std::vector<int> to_delete;
  for (std::size_t k = 0; k < features_.size(); ++k) {
    Feature& f = features_[k];
    if (matched[k]) {
      f.failures = 0;
      ++f.times_matched;
      f.last_matched = frame_;
      ++rep.predicted_in_view;
      continue;
    }
    if (!in_view(predict_stereo(opt_.variant, head_, view_, f.type, f.y, false))) continue;  // kept (Sec. 4.4)
    ++rep.predicted_in_view;
    if (std::find(not_searched.begin(), not_searched.end(), f.id) != not_searched.end()) continue;  // not a failure
    const bool established = opt_.keep_if_matched > 0 && f.times_matched >= opt_.keep_if_matched;
    if (++f.failures >= opt_.max_failures && !established) to_delete.push_back(f.id);
  }
  for (int id : to_delete) remove_feature(id);
  rep.deleted = static_cast<int>(to_delete.size());
  rep.too_few_features = rep.accepted < opt_.min_matched;
  timings_.manage_us += us_since(t0);
}

UpdateReport StereoEkf::update(const std::vector<StereoObservation>& observations, const std::vector<int>& not_searched) {
  const std::vector<int> idx = check_observations(observations, "StereoEkf::update");  // nothing changes before this
  UpdateReport rep;
  rep.observed = static_cast<int>(observations.size());
  std::vector<char> matched(features_.size(), 0);
  const std::vector<Linearisation> accepted = gate(observations, idx, matched, rep);
  rep.accepted = static_cast<int>(accepted.size());
  for (const Linearisation& r : accepted) rep.rows += r.m;
  if (rep.rows > 0)
    correct(joint_update(accepted, rep));
  else
    timings_.update_us = 0;
  count_failures(matched, not_searched, rep);
  return rep;
}

std::vector<int> StereoEkf::consensus(const std::vector<StereoObservation>& observations,
                                     const std::vector<int>& hypotheses, double threshold_px) const {
  if (!(threshold_px > 0)) throw InvalidArgument("StereoEkf::consensus: the threshold must be > 0", {}, std::to_string(threshold_px));
  const std::vector<int> idx = check_observations(observations, "StereoEkf::consensus");
  for (int h : hypotheses)
    if (h < 0 || h >= static_cast<int>(observations.size()))
      throw InvalidArgument("StereoEkf::consensus: hypothesis index out of range", {}, std::to_string(h));
  auto within = [&](const StereoObservation& o, const StereoPrediction& p) {
    if (o.has_left && p.front[0] && (o.left - p.z.head<2>()).norm() > threshold_px) return false;
    if (o.has_right && p.front[1] && (o.right - p.z.tail<2>()).norm() > threshold_px) return false;
    return (o.has_left && p.front[0]) || (o.has_right && p.front[1]);
  };
  std::vector<int> best;
  int best_nh = -1;  // hypotheses among `best`
  const std::vector<int> hyp_sorted = [&] {
    std::vector<int> v = hypotheses;
    std::sort(v.begin(), v.end());
    return v;
  }();
  for (int h : hypotheses) {
    const Linearisation r = linearise(observations[static_cast<std::size_t>(h)], idx[static_cast<std::size_t>(h)]);
    if (r.m == 0) continue;
    // The EKF correction of this observation alone (P H^T and S as in update()).
    const std::vector<Linearisation> one{r};
    const MatX PHt = cross_covariance(one, r.Hh);
    const Eigen::LDLT<MatX> ldlt(innovation_covariance(one, r.Hh, PHt));
    if (ldlt.info() != Eigen::Success) continue;
    const Eigen::VectorXd dx = PHt * ldlt.solve(Eigen::VectorXd(r.nu.head(r.m)));
    // The hypothesised state (same correction rule as update()).
    const VecX head = head_correct(opt_.variant, head_, dx.head(nh_));
    const Vec3 th = opt_.variant == Variant::ErrorState ? Vec3(dx.segment<3>(3)) : Vec3::Zero();
    const Mat3 E = cga::to_eigen(cga::exp_rotor(cga::to_vec3(th)).matrix()), Jl = cga::to_eigen(cga::so3_left_jacobian(cga::to_vec3(th)));
    std::vector<int> support;
    int nh_support = 0;
    for (std::size_t i = 0; i < observations.size(); ++i) {
      const Feature& g = features_[static_cast<std::size_t>(idx[i])];
      const Vec6 y = corrected_feature(g, dx, E, Jl);
      const StereoPrediction q = predict_stereo(opt_.variant, head, view_, g.type, y, false);
      if (!within(observations[i], q)) continue;
      support.push_back(static_cast<int>(i));
      if (std::binary_search(hyp_sorted.begin(), hyp_sorted.end(), static_cast<int>(i))) ++nh_support;
    }
    if (nh_support > best_nh || (nh_support == best_nh && support.size() > best.size())) {
      best = std::move(support);
      best_nh = nh_support;
    }
  }
  return best;
}

// ---- landmarks ----

int StereoEkf::landmark_index_of(int id) const { return index_by_id(landmarks_, id); }

const MapLandmark* StereoEkf::find_landmark(int id) const {
  const int k = landmark_index_of(id);
  return k < 0 ? nullptr : &landmarks_[static_cast<std::size_t>(k)];
}

Eigen::Matrix<double, 5, 5> StereoEkf::landmark_covariance(int id) const {
  const int k = landmark_index_of(id);
  if (k < 0) throw InvalidArgument("StereoEkf::landmark_covariance: unknown landmark id", {}, std::to_string(id));
  return sym_block(landmarks_[static_cast<std::size_t>(k)].offset, kLandmarkDim);
}

StereoEkf::Linearisation StereoEkf::linearise_landmark_at(const LandmarkObservation& z, int k) const {
  const MapLandmark& l = landmarks_[static_cast<std::size_t>(k)];
  const LandmarkLinearisation L = linearise_landmark(opt_.variant, head_, l.centre, l.frame, z);
  Linearisation r;
  r.k = k;
  r.off = l.offset;
  r.dim = kLandmarkDim;
  r.m = kLandmarkDim;
  r.nu = L.nu;
  r.Hh = L.H_head;
  r.Hf = L.H_lmk;
  r.R = L.R;
  return r;
}

double StereoEkf::landmark_distance2(int id, const LandmarkObservation& z) const {
  validate_landmark_observation(z, "StereoEkf::landmark_distance2");
  const int k = landmark_index_of(id);
  if (k < 0) throw InvalidArgument("StereoEkf::landmark_distance2: unknown landmark id", {}, std::to_string(id));
  const Linearisation r = linearise_landmark_at(z, k);
  double d2 = 0;
  passes_gate(r.nu, block_innovation_covariance(r.Hh, r.Hf, r.off, r.dim, r.R), &d2);
  return d2;
}

std::optional<int> StereoEkf::add_landmark(const LandmarkObservation& z) {
  validate_landmark_observation(z, "StereoEkf::add_landmark");
  if (landmark_count() >= opt_.max_landmarks) return std::nullopt;
  const auto t0 = Clock::now();
  MapLandmark l;
  Eigen::Matrix<double, 5, Eigen::Dynamic> Jh;
  Eigen::Matrix<double, 5, 6> Jz;
  landmark_from_observation(opt_.variant, head_, z, l.centre, l.frame, &Jh, &Jz);
  const int d = kLandmarkDim;
  const MatX Jhd = Jh;
  const MatX Phh = append_block(Jhd);
  const MatX Pyy = Jhd * Phh * Jhd.transpose() + Jz * z.covariance * Jz.transpose();
  P_.block(n_, n_, d, d) = 0.5 * (Pyy + Pyy.transpose());
  l.id = next_landmark_id_++;
  l.label = z.label;
  l.offset = n_;
  l.last_matched = frame_;
  landmarks_.push_back(std::move(l));
  n_ += d;
  timings_.manage_us += us_since(t0);
  return landmarks_.back().id;
}

void StereoEkf::reset_head(const cga::Motord& world_T_head, const Eigen::Matrix<double, 12, 12>& cov) {
  if (!is_finite(world_T_head) || !cov.allFinite())
    throw InvalidArgument("StereoEkf::reset_head: non-finite pose or covariance");
  if ((cov - cov.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1 + cov.cwiseAbs().maxCoeff()))
    throw InvalidArgument("StereoEkf::reset_head: covariance is not symmetric");
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>>(cov).eigenvalues().minCoeff() < 0)
    throw InvalidArgument("StereoEkf::reset_head: covariance is not positive semi-definite");
  HeadState h;
  h.world_T_head = cga::orthogonalize(world_T_head);
  const VecX x = head_to_params(opt_.variant, h);
  const MatX T = head_perturbation_map(opt_.variant, x);
  head_ = x;
  P_.topLeftCorner(nh_, nh_) = T * cov * T.transpose();
  if (n_ > nh_) P_.block(nh_, 0, n_ - nh_, nh_).setZero();
}

void StereoEkf::remove_landmark(int id) {
  const int k = landmark_index_of(id);
  if (k < 0) throw InvalidArgument("StereoEkf::remove_landmark: unknown landmark id", {}, std::to_string(id));
  const int off = landmarks_[static_cast<std::size_t>(k)].offset;
  landmarks_.erase(landmarks_.begin() + k);
  erase_block(off, kLandmarkDim);
}

LandmarkUpdateReport StereoEkf::update_landmarks(const std::vector<LandmarkObservation>& observations, bool add_new) {
  for (const LandmarkObservation& z : observations)  // nothing changes before this
    validate_landmark_observation(z, "StereoEkf::update_landmarks");
  const auto t0 = Clock::now();
  const StageTimings saved = timings_;
  LandmarkUpdateReport rep;
  const std::size_t no = observations.size();
  rep.observed = static_cast<int>(no);
  rep.landmark_ids.assign(no, -1);
  rep.distances.assign(no, std::numeric_limits<double>::infinity());
  // Association: label, then the smallest Mahalanobis distance of the predicted geometry.
  std::vector<Linearisation> lin(no);
  std::vector<int> best(no, -1);
  for (std::size_t i = 0; i < no; ++i)
    for (std::size_t k = 0; k < landmarks_.size(); ++k) {
      if (landmarks_[k].label != observations[i].label) continue;
      Linearisation r = linearise_landmark_at(observations[i], static_cast<int>(k));
      double d2 = 0;
      passes_gate(r.nu, block_innovation_covariance(r.Hh, r.Hf, r.off, r.dim, r.R), &d2);
      if (!(d2 >= rep.distances[i])) {  // NaN never wins
        rep.distances[i] = d2;
        best[i] = static_cast<int>(k);
        lin[i] = std::move(r);
      }
    }
  // Decide: inside the gate -> update (the nearer of two claims), beyond the
  // new-landmark quantile (or no landmark of the label) -> new, else dropped.
  std::vector<char> is_new(no, 0), accept(no, 0);
  for (std::size_t i = 0; i < no; ++i) {
    const double d2 = rep.distances[i];
    if (best[i] >= 0 && d2 <= gate_[kLandmarkDim])
      accept[i] = 1;
    else if (add_new && (best[i] < 0 || d2 > landmark_new_))
      is_new[i] = 1;
  }
  for (std::size_t i = 0; i < no; ++i)
    for (std::size_t j = 0; j < no; ++j)
      if (i != j && accept[i] && accept[j] && best[i] == best[j] &&
          (rep.distances[j] < rep.distances[i] || (rep.distances[j] == rep.distances[i] && j < i)))
        accept[i] = 0;
  std::vector<Linearisation> accepted;
  for (std::size_t i = 0; i < no; ++i)
    if (accept[i]) {
      rep.landmark_ids[i] = landmarks_[static_cast<std::size_t>(best[i])].id;
      accepted.push_back(lin[i]);
    }
  rep.accepted = static_cast<int>(accepted.size());
  rep.rows = kLandmarkDim * rep.accepted;
  if (rep.rows > 0) {
    UpdateReport joint;
    correct(joint_update(accepted, joint));  // the filter's one joint update and correction
    rep.nis = joint.nis;
    for (const Linearisation& r : accepted) {
      MapLandmark& l = landmarks_[static_cast<std::size_t>(r.k)];
      ++l.times_matched;
      l.last_matched = frame_;
    }
  }
  for (std::size_t i = 0; i < no; ++i)
    if (is_new[i]) {
      const std::optional<int> id = add_landmark(observations[i]);  // at the corrected state
      if (id) {
        rep.landmark_ids[i] = *id;
        ++rep.added;
      }
    }
  rep.rejected = rep.observed - rep.accepted - rep.added;
  timings_ = saved;
  timings_.landmark_us = us_since(t0);
  return rep;
}

cga::Motord StereoEkf::world_T_head() const {
  return head().world_T_head;
}

Eigen::Matrix<double, 6, 6> StereoEkf::pose_covariance() const {
  const auto J = pose_error_jacobian(opt_.variant, head_);
  return J * sym_block(0, nh_) * J.transpose();
}

double StereoEkf::motor_constraint_error() const {
  if (opt_.variant != Variant::Motor) return 0.0;
  return horopter::slam::motor_constraint_error(Vec8(head_.head<8>()));
}

Vec3 StereoEkf::feature_position(int id) const {
  const int k = index_of(id);
  if (k < 0) throw InvalidArgument("StereoEkf::feature_position: unknown feature id", {}, std::to_string(id));
  return horopter::slam::feature_position(features_[k].type, features_[k].y);
}

Mat3 StereoEkf::feature_covariance(int id) const {
  const int k = index_of(id);
  if (k < 0) throw InvalidArgument("StereoEkf::feature_covariance: unknown feature id", {}, std::to_string(id));
  const Feature& f = features_[k];
  Mat3X J;
  horopter::slam::feature_position(f.type, f.y, &J);
  const Mat3 Pyy = J * sym_block(f.offset, feature_dim(f.type)) * J.transpose();
  if (!feature_is_invariant(opt_.variant, f.type)) return Pyy;
  // X = Exp(theta) X_est + xi_X: dX = -[X]x theta + xi_X
  const Mat3 K = -skew(f.y.head<3>());
  const Mat3 Ptt = sym_block(3, 3);
  const Mat3 Pxt = P_.block(f.offset, 3, 3, 3);
  return Pyy + K * Ptt * K.transpose() + Pxt * K.transpose() + K * Pxt.transpose();
}

MatX StereoEkf::covariance() const { return sym_block(0, n_); }

FilterSnapshot StereoEkf::snapshot() const {
  FilterSnapshot s;
  s.variant = opt_.variant;
  s.head = head_;
  s.features = features_;
  s.covariance = covariance();
  s.frame = frame_;
  s.next_id = next_id_;
  s.landmarks = landmarks_;
  s.next_landmark_id = next_landmark_id_;
  return s;
}

}  // namespace horopter::slam
