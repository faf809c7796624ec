#include "horopter/sim/texture.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"
#include "horopter/sim/random.hpp"

namespace horopter::sim {
namespace {

cv::Vec3b rgb(const Eigen::Vector3f& c) {
  auto q = [](float x) { return static_cast<unsigned char>(std::clamp(std::lround(x * 255.f), 0L, 255L)); };
  return {q(c.x()), q(c.y()), q(c.z())};
}

Eigen::Vector3f mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double t) {
  return a + static_cast<float>(t) * (b - a);
}

// Periodic value noise on an n x n lattice (tiles seamlessly), smooth interpolation.
double value_noise(const std::vector<double>& lattice, int n, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const double tx = x - fx, ty = y - fy;
  auto L = [&](int i, int j) { return lattice[static_cast<std::size_t>(((j % n + n) % n) * n + ((i % n + n) % n))]; };
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const double a = L(x0, y0) + sx * (L(x0 + 1, y0) - L(x0, y0));
  const double b = L(x0, y0 + 1) + sx * (L(x0 + 1, y0 + 1) - L(x0, y0 + 1));
  return a + sy * (b - a);
}

}  // namespace

cv::Mat make_texture(const TextureSpec& s) {
  using Kind = TextureSpec::Kind;
  if (s.kind == Kind::Image) {
    cv::Mat bgr = cv::imread(s.path, cv::IMREAD_COLOR);
    if (bgr.empty()) throw IoError("texture: cannot read the image file", s.path);
    cv::Mat out;
    cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
    return out;
  }
  if (s.size < 2 || s.size > 4096) throw InvalidArgument("texture: size must be in 2..4096", {}, std::to_string(s.size));
  const int N = s.size;
  cv::Mat out(N, N, CV_8UC3);
  SplitMix64 g(s.seed);
  switch (s.kind) {
    case Kind::Solid:
      out.setTo(cv::Scalar(rgb(s.color_a)[0], rgb(s.color_a)[1], rgb(s.color_a)[2]));
      break;
    case Kind::Checker: {
      const int c = std::max(1, s.cells);
      for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x)
          out.at<cv::Vec3b>(y, x) = rgb(((x * c / N) + (y * c / N)) % 2 == 0 ? s.color_a : s.color_b);
      break;
    }
    case Kind::Noise: {
      std::vector<std::vector<double>> lat;
      std::vector<int> sizes;
      for (int o = 0; o < std::max(1, s.octaves); ++o) {
        const int n = std::max(2, static_cast<int>(std::lround(s.scale)) << o);
        std::vector<double> l(static_cast<std::size_t>(n * n));
        for (double& v : l) v = g.uniform();
        lat.push_back(std::move(l));
        sizes.push_back(n);
      }
      for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
          double v = 0, w = 0, amp = 1;
          for (std::size_t o = 0; o < lat.size(); ++o) {
            const double f = static_cast<double>(sizes[o]) / N;
            v += amp * value_noise(lat[o], sizes[o], x * f, y * f);
            w += amp;
            amp *= 0.55;
          }
          out.at<cv::Vec3b>(y, x) = rgb(mix(s.color_a, s.color_b, std::clamp((v / w - 0.5) * 2.2 + 0.5, 0.0, 1.0)));
        }
      break;
    }
    case Kind::Blocks: {
      // Distinctive poster: a frame plus a seeded grid of grey levels (like a fiducial).
      const int c = std::max(2, s.cells);
      std::vector<double> v(static_cast<std::size_t>(c * c));
      for (double& x : v) x = g.uniform() < 0.5 ? 0.0 : (g.uniform() < 0.5 ? 1.0 : 0.5);
      const int border = N / (c + 2);
      for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
          Eigen::Vector3f col = s.color_b;
          if (x >= border && y >= border && x < N - border && y < N - border) {
            const int i = (x - border) * c / (N - 2 * border), j = (y - border) * c / (N - 2 * border);
            col = mix(s.color_b, s.color_a, v[static_cast<std::size_t>(std::min(j, c - 1) * c + std::min(i, c - 1))]);
          }
          out.at<cv::Vec3b>(y, x) = rgb(col);
        }
      break;
    }
    case Kind::Bricks: {
      const int rows = std::max(1, s.cells);
      const int bh = N / rows, bw = 2 * bh, mortar = std::max(1, bh / 8);
      std::vector<double> shade(static_cast<std::size_t>(rows * (N / bw + 2)));
      for (double& x : shade) x = 0.75 + 0.25 * g.uniform();
      for (int y = 0; y < N; ++y) {
        const int r = y / bh;
        const int off = (r % 2) * bw / 2;
        for (int x = 0; x < N; ++x) {
          const int xs = (x + off) % N;
          const int b = xs / bw;
          const bool m = (y % bh) < mortar || (xs % bw) < mortar;
          out.at<cv::Vec3b>(y, x) =
              rgb(m ? s.color_b : Eigen::Vector3f(s.color_a * static_cast<float>(shade[static_cast<std::size_t>(r * (N / bw + 2) + b)])));
        }
      }
      break;
    }
    case Kind::Image:
      break;
  }
  return out;
}

}  // namespace horopter::sim
