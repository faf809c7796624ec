#include "horopter/recognition/gabor_jets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <type_traits>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::recognition {

namespace {

/// n is a product of 2, 3 and 5 (a size cv::dft handles fast).
bool smooth235(int n) {
  for (const int p : {2, 3, 5})
    while (n % p == 0) n /= p;
  return n == 1;
}

/// The smallest size >= n that is a multiple of `step` and 2-3-5 smooth.
int padded_size(int n, int step) {
  int m = (n + step - 1) / step * step;
  while (!smooth235(m)) m += step;
  return m;
}

void require(bool ok, const char* what, double value) {
  if (!ok) {
    std::ostringstream v;
    v << value;
    throw InvalidArgument(std::string("jet_layout: ") + what, {}, v.str());
  }
}

}  // namespace

std::string JetLayout::description() const {
  std::ostringstream s;
  s.precision(17);
  const JetOptions& o = options;
  s << "window " << o.width << "x" << o.height << " reference_width " << o.reference_width << " grid " << o.grid_step
    << " offset " << o.grid_offset_x << "," << o.grid_offset_y << " ellipse inscribed points " << points.size()
    << " sigma " << o.sigma << " set "
    << (o.frequency_set == GaborFrequencies::wiskott ? "wiskott" : "paper_literal") << " high "
    << (o.high_frequency == HighFrequencyPolicy::drop ? "drop" : "clamp") << " kernels";
  for (const GaborKernel& k : kernels) s << " " << k.nu << ":" << k.mu << ":" << k.k;
  return s.str();
}

JetLayout jet_layout(const JetOptions& o) {
  require(o.width >= 8 && o.width <= 4096, "width must be in [8, 4096]", o.width);
  require(o.height >= 8 && o.height <= 4096, "height must be in [8, 4096]", o.height);
  require(o.reference_width >= 1 && o.reference_width <= 4096, "reference_width must be in [1, 4096]",
          o.reference_width);
  require(o.grid_step >= 1 && o.grid_step <= 64, "grid_step must be in [1, 64]", o.grid_step);
  require(o.grid_offset_x >= 0 && o.grid_offset_x < o.grid_step, "grid_offset_x must be in [0, grid_step)",
          o.grid_offset_x);
  require(o.grid_offset_y >= 0 && o.grid_offset_y < o.grid_step, "grid_offset_y must be in [0, grid_step)",
          o.grid_offset_y);
  require(o.frequencies >= 1 && o.frequencies <= 16, "frequencies must be in [1, 16]", o.frequencies);
  require(o.orientations >= 1 && o.orientations <= 64, "orientations must be in [1, 64]", o.orientations);
  require(std::isfinite(o.sigma) && o.sigma > 0.5 && o.sigma < 100, "sigma must be in (0.5, 100)", o.sigma);
  JetLayout l;
  l.options = o;
  const double scale = static_cast<double>(o.reference_width) / o.width;
  const double pi = std::numbers::pi;
  for (int nu = 0; nu < o.frequencies; ++nu) {
    double k = std::pow(2.0, -(nu + 2) / 2.0) * scale;
    if (o.frequency_set == GaborFrequencies::wiskott) k *= pi;
    if (k >= pi) {
      if (o.high_frequency == HighFrequencyPolicy::drop) continue;
      k = pi / std::numbers::sqrt2;
    }
    for (int mu = 0; mu < o.orientations; ++mu)
      l.kernels.push_back(GaborKernel{nu, mu, k, mu * pi / o.orientations});
  }
  require(!l.kernels.empty(), "every kernel reaches k >= pi at this width (none left)", o.width);
  const double cx = (o.width - 1) / 2.0, cy = (o.height - 1) / 2.0, a = o.width / 2.0, b = o.height / 2.0;
  for (int y = o.grid_offset_y; y < o.height; y += o.grid_step)
    for (int x = o.grid_offset_x; x < o.width; x += o.grid_step) {
      const double u = (x - cx) / a, v = (y - cy) / b;
      if (u * u + v * v <= 1.0) l.points.push_back(GridPoint{x, y});
    }
  require(!l.points.empty(), "no grid point inside the ellipse", o.grid_step);
  return l;
}

std::complex<double> gabor_kernel_value(const GaborKernel& kernel, double sigma, double dx, double dy) {
  const double k2 = kernel.k * kernel.k, s2 = sigma * sigma;
  const double envelope = k2 / s2 * std::exp(-k2 * (dx * dx + dy * dy) / (2 * s2));
  const double phase = kernel.k * (std::cos(kernel.phi) * dx + std::sin(kernel.phi) * dy);
  return envelope * (std::complex<double>(std::cos(phase), std::sin(phase)) - std::exp(-s2 / 2));
}

cv::Mat jet_input(const cv::Mat& window, const JetLayout& layout, const char* caller) {
  const std::string who = caller;
  if (window.empty()) throw InvalidArgument(who + ": empty window");
  if (window.cols != layout.options.width || window.rows != layout.options.height)
    throw InvalidArgument(who + ": window size differs from the layout's " + std::to_string(layout.options.width) +
                              "x" + std::to_string(layout.options.height),
                          {}, std::to_string(window.cols) + "x" + std::to_string(window.rows));
  cv::Mat grey;
  const int depth = window.depth();
  if (depth != CV_8U && depth != CV_32F && depth != CV_64F)
    throw InvalidArgument(who + ": window depth must be 8-bit, float or double", {}, std::to_string(depth));
  if (window.channels() == 3)
    cv::cvtColor(window, grey, cv::COLOR_BGR2GRAY);
  else if (window.channels() == 1)
    grey = window;
  else
    throw InvalidArgument(who + ": window must have 1 or 3 channels", {}, std::to_string(window.channels()));
  cv::Mat d;
  grey.convertTo(d, CV_64F);
  if (!cv::checkRange(d)) throw InvalidArgument(who + ": window has a non-finite pixel");
  d -= cv::mean(d)[0];
  return d;
}

GaborJetExtractor::GaborJetExtractor(const JetOptions& options) : layout_(jet_layout(options)) {
  const JetOptions& o = layout_.options;
  double k_min = layout_.kernels.front().k;
  for (const GaborKernel& k : layout_.kernels) k_min = std::min(k_min, k.k);
  const int pad = static_cast<int>(std::ceil(3 * o.sigma / k_min));
  padded_ = cv::Size(padded_size(o.width + pad, o.grid_step), padded_size(o.height + pad, o.grid_step));
  folded_ = cv::Size(padded_.width / o.grid_step, padded_.height / o.grid_step);
  const int nx = padded_.width, ny = padded_.height;
  const double two_pi = 2 * std::numbers::pi, scale = 1.0 / (static_cast<double>(nx) * ny);
  for (const GaborKernel& kern : layout_.kernels) {
    // The sampled kernel on the torus of the padded size: offsets in [-n/2, n/2).
    cv::Mat psi(ny, nx, CV_64FC2);
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c) {
        const int dx = c < (nx + 1) / 2 ? c : c - nx, dy = r < (ny + 1) / 2 ? r : r - ny;
        const std::complex<double> v = gabor_kernel_value(kern, o.sigma, dx, dy);
        psi.at<cv::Vec2d>(r, c) = cv::Vec2d(v.real(), v.imag());
      }
    cv::Mat spec;
    cv::dft(psi, spec, cv::DFT_COMPLEX_OUTPUT);
    double peak = 0;
    for (int i = 0; i < nx * ny; ++i) {
      const cv::Vec2d s = spec.at<cv::Vec2d>(i / nx, i % nx);
      peak = std::max(peak, std::hypot(s[0], s[1]));
    }
    std::vector<SpectrumEntry> entries;
    for (int v = 0; v < ny; ++v)
      for (int u = 0; u < nx; ++u) {
        const cv::Vec2d s = spec.at<cv::Vec2d>(v, u);
        const std::complex<double> w(s[0], s[1]);
        if (std::abs(w) < 1e-12 * peak) continue;
        // e^{+2πi (u ox / nx + v oy / ny)}: the fold samples x = ox + step·i.
        const double ph = two_pi * (static_cast<double>(u) * o.grid_offset_x / nx +
                                    static_cast<double>(v) * o.grid_offset_y / ny);
        entries.push_back(SpectrumEntry{v * nx + u, (v % folded_.height) * folded_.width + (u % folded_.width),
                                        w * std::complex<double>(std::cos(ph), std::sin(ph)) * scale});
      }
    std::vector<SpectrumEntryF> entries_f;
    entries_f.reserve(entries.size());
    for (const SpectrumEntry& e : entries)
      entries_f.push_back(SpectrumEntryF{e.source, e.folded, static_cast<float>(e.weight.real()),
                                         static_cast<float>(e.weight.imag())});
    spectra_.push_back(std::move(entries));
    spectra_f_.push_back(std::move(entries_f));
  }
  for (const GridPoint& p : layout_.points)
    point_index_.push_back((p.y - o.grid_offset_y) / o.grid_step * folded_.width + (p.x - o.grid_offset_x) / o.grid_step);
}

template <class T>
cv::Mat GaborJetExtractor::run(const cv::Mat& window, bool complex_out) const {
  constexpr int depth = cv::DataType<T>::depth;
  const cv::Mat in = jet_input(window, layout_, "GaborJetExtractor");
  cv::Mat padded = cv::Mat::zeros(padded_, CV_MAKETYPE(depth, 1));
  in.convertTo(padded(cv::Rect(0, 0, in.cols, in.rows)), CV_MAKETYPE(depth, 1));
  cv::Mat spec;
  cv::dft(padded, spec, cv::DFT_COMPLEX_OUTPUT);
  const T* s = spec.ptr<T>();
  const int n_k = static_cast<int>(layout_.kernels.size()), n_p = static_cast<int>(layout_.points.size());
  cv::Mat out = complex_out ? cv::Mat(n_p, n_k, CV_64FC2) : cv::Mat(1, n_p * n_k, CV_32F);
  cv::Mat folded(folded_, CV_MAKETYPE(depth, 2)), response;
  for (int j = 0; j < n_k; ++j) {
    folded.setTo(cv::Scalar::all(0));
    T* f = folded.ptr<T>();
    if constexpr (std::is_same_v<T, float>) {
      for (const SpectrumEntryF& e : spectra_f_[static_cast<std::size_t>(j)]) {
        const float ar = s[2 * e.source], ai = s[2 * e.source + 1];
        f[2 * e.folded] += ar * e.re - ai * e.im;
        f[2 * e.folded + 1] += ar * e.im + ai * e.re;
      }
    } else {
      for (const SpectrumEntry& e : spectra_[static_cast<std::size_t>(j)]) {
        const T wr = e.weight.real(), wi = e.weight.imag();
        const T ar = s[2 * e.source], ai = s[2 * e.source + 1];
        f[2 * e.folded] += ar * wr - ai * wi;
        f[2 * e.folded + 1] += ar * wi + ai * wr;
      }
    }
    cv::dft(folded, response, cv::DFT_INVERSE);
    const T* r = response.ptr<T>();
    for (int p = 0; p < n_p; ++p) {
      const int i = point_index_[static_cast<std::size_t>(p)];
      if (complex_out)
        out.at<cv::Vec2d>(p, j) = cv::Vec2d(static_cast<double>(r[2 * i]), static_cast<double>(r[2 * i + 1]));
      else
        out.at<float>(0, p * n_k + j) = static_cast<float>(std::hypot(r[2 * i], r[2 * i + 1]));
    }
  }
  return out;
}

cv::Mat GaborJetExtractor::jets(const cv::Mat& window) const { return run<float>(window, false); }

cv::Mat GaborJetExtractor::complex_jets(const cv::Mat& window) const { return run<double>(window, true); }

cv::Mat spatial_jets(const cv::Mat& window, const JetLayout& layout, double truncate, bool single) {
  const cv::Mat in = jet_input(window, layout, "spatial_jets");
  const int w = in.cols, h = in.rows;
  const int n_k = static_cast<int>(layout.kernels.size()), n_p = static_cast<int>(layout.points.size());
  cv::Mat out(n_p, n_k, single ? CV_32FC2 : CV_64FC2);
  cv::Mat in_f;
  in.convertTo(in_f, CV_32F);
  for (int j = 0; j < n_k; ++j) {
    const GaborKernel& kern = layout.kernels[static_cast<std::size_t>(j)];
    const int r_max = std::max(w, h);
    const int r = truncate > 0 ? std::min(r_max, static_cast<int>(std::floor(truncate * layout.options.sigma / kern.k)))
                               : r_max;
    const int side = 2 * r + 1;
    cv::Mat kd(side, side, CV_64FC2), kf;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const std::complex<double> v = gabor_kernel_value(kern, layout.options.sigma, dx, dy);
        kd.at<cv::Vec2d>(dy + r, dx + r) = cv::Vec2d(v.real(), v.imag());
      }
    kd.convertTo(kf, CV_32FC2);
    for (int p = 0; p < n_p; ++p) {
      const GridPoint& g = layout.points[static_cast<std::size_t>(p)];
      const int y0 = std::max(0, g.y - r), y1 = std::min(h - 1, g.y + r);
      const int x0 = std::max(0, g.x - r), x1 = std::min(w - 1, g.x + r);
      if (single) {
        float re = 0, im = 0;
        for (int y = y0; y <= y1; ++y) {
          const float* ip = in_f.ptr<float>(y);
          const cv::Vec2f* kp = kf.ptr<cv::Vec2f>(g.y - y + r);
          for (int x = x0; x <= x1; ++x) {
            const cv::Vec2f kv = kp[g.x - x + r];
            re += ip[x] * kv[0];
            im += ip[x] * kv[1];
          }
        }
        out.at<cv::Vec2f>(p, j) = cv::Vec2f(re, im);
      } else {
        double re = 0, im = 0;
        for (int y = y0; y <= y1; ++y) {
          const double* ip = in.ptr<double>(y);
          const cv::Vec2d* kp = kd.ptr<cv::Vec2d>(g.y - y + r);
          for (int x = x0; x <= x1; ++x) {
            const cv::Vec2d kv = kp[g.x - x + r];
            re += ip[x] * kv[0];
            im += ip[x] * kv[1];
          }
        }
        out.at<cv::Vec2d>(p, j) = cv::Vec2d(re, im);
      }
    }
  }
  return out;
}

}  // namespace horopter::recognition
