#pragma once
/// @file
/// Progress of a long run of the horopter program (sim, slam, landmarks
/// train) on stderr: "<program>: 120/811 frames, 31.4 frames/s, ETA 22 s",
/// at most one line per `interval` seconds (rewritten in place with '\r' on a
/// terminal, twice a second; one line each otherwise, every 5 s), and a final line
/// "<program>: 811 frames in 25.8 s (31.4 frames/s)". Silenced by --quiet
/// (`quiet`: nothing is printed).

#include <chrono>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>

#include <unistd.h>

namespace horopter::cli {

/// "4.7 s", "24 s", "3 min 20 s", "1 h 05 min": a duration for a person.
inline std::string human_seconds(double s) {
  if (!(s >= 0)) return "?";
  char b[48];
  if (s < 10) {
    std::snprintf(b, sizeof b, "%.1f s", s);
  } else if (s < 60) {
    std::snprintf(b, sizeof b, "%.0f s", s);
  } else if (s < 3600) {
    const long t = static_cast<long>(s + 0.5);
    std::snprintf(b, sizeof b, "%ld min %ld s", t / 60, t % 60);
  } else {
    const long m = static_cast<long>(s / 60 + 0.5);
    std::snprintf(b, sizeof b, "%ld h %02ld min", m / 60, m % 60);
  }
  return b;
}

class Progress {
 public:
  /// `total` units (<= 0: unknown, no ETA); `in_place`: rewrite one line with '\r'.
  Progress(std::string program, long total, std::string unit, bool quiet, std::ostream& out, bool in_place,
           double interval = 0.5)
      : program_(std::move(program)), unit_(std::move(unit)), out_(out), total_(total), quiet_(quiet),
        in_place_(in_place), interval_(interval), start_(std::chrono::steady_clock::now()) {}
  /// On stderr: in place twice a second when stderr is a terminal, else a
  /// line every 5 s (a log file stays short).
  Progress(std::string program, long total, std::string unit, bool quiet, std::ostream& err)
      : Progress(std::move(program), total, std::move(unit), quiet, err, ::isatty(STDERR_FILENO) == 1) {
    if (!in_place_) interval_ = 5.0;
  }

  /// `n` more units done.
  void step(long n = 1) { update(done_ + n, elapsed()); }

  /// `done` units after `seconds`: a line when `interval` has passed since
  /// the last one (or at the first unit).
  void update(long done, double seconds) {
    done_ = done;
    if (quiet_ || (printed_ && seconds - last_ < interval_)) return;
    printed_ = true;
    last_ = seconds;
    std::ostringstream o;
    o << program_ << ": " << done_;
    if (total_ > 0) o << '/' << total_;
    o << ' ' << unit_;
    if (seconds > 0 && done_ > 0) {
      const double rate = done_ / seconds;
      o << ", " << format_rate(rate) << ' ' << unit_ << "/s";
      if (total_ > 0) o << ", ETA " << human_seconds((total_ - done_) / rate);
    }
    if (in_place_) {
      out_ << '\r' << o.str() << "\033[K" << std::flush;  // clear the rest of a longer earlier line
      open_line_ = true;
    } else {
      out_ << o.str() << '\n' << std::flush;
    }
  }

  /// The final line: the units done, the time, the rate, then `note`.
  void finish(const std::string& note = "") { finish_at(elapsed(), note); }
  void finish_at(double seconds, const std::string& note = "") {
    if (quiet_) return;
    if (open_line_) out_ << '\r';
    out_ << program_ << ": " << done_ << ' ' << unit_ << " in " << human_seconds(seconds);
    if (seconds > 0 && done_ > 0) out_ << " (" << format_rate(done_ / seconds) << ' ' << unit_ << "/s)";
    out_ << note << (open_line_ ? "\033[K\n" : "\n") << std::flush;
    open_line_ = false;
  }

  [[nodiscard]] long done() const { return done_; }
  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  static std::string format_rate(double r) {
    char b[32];
    std::snprintf(b, sizeof b, r < 10 ? "%.2f" : "%.1f", r);
    return b;
  }

  std::string program_, unit_;
  std::ostream& out_;
  long total_ = 0, done_ = 0;
  bool quiet_ = false, in_place_ = false, printed_ = false, open_line_ = false;
  double interval_ = 0.5, last_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace horopter::cli
