#pragma once
/*
 * Progress: a throttled progress line on a stream (stderr) during long runs - simulated
 * time, wall time, speed against real time and the estimated time to finish. On a
 * terminal the line is rewritten in place; in a log file each report is a new line.
 */
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace slosh6 {

class Progress {
 public:
  Progress(std::ostream& out, bool inPlace, double interval, double start, double end)
      : out_(out),
        inPlace_(inPlace),
        interval_(interval),
        start_(start),
        end_(end),
        began_(std::chrono::steady_clock::now()),
        last_(began_) {}

  /// Report if the interval has passed (or always, with force).
  void update(double t, bool force = false) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    const double wall = elapsed();
    const double done = t - start_;
    const double speed = wall > 0.0 ? done / wall : 0.0;
    const double eta = speed > 0.0 ? (end_ - t) / speed : 0.0;
    char line[160];
    std::snprintf(line, sizeof line,
                  "t = %.3f / %.3f s (%3.0f%%)  wall %s  x%.3g real time  ETA %s", t, end_,
                  end_ > start_ ? 100.0 * done / (end_ - start_) : 100.0, clock(wall).c_str(),
                  speed, clock(eta).c_str());
    out_ << (inPlace_ ? "\r" : "") << line << (inPlace_ ? "" : "\n") << std::flush;
    printed_ = true;
  }
  /// End an in-place line before other output.
  void finish() {
    if (inPlace_ && printed_) out_ << "\n" << std::flush;
    printed_ = false;
  }
  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
  }

 private:
  static std::string clock(double seconds) {
    char s[32];
    const long total = std::lround(seconds);
    if (total >= 3600) {
      std::snprintf(s, sizeof s, "%ldh%02ldm", total / 3600, (total / 60) % 60);
    } else if (total >= 60) {
      std::snprintf(s, sizeof s, "%ldm%02lds", total / 60, total % 60);
    } else {
      std::snprintf(s, sizeof s, "%.1fs", seconds);
    }
    return s;
  }

  std::ostream& out_;
  bool inPlace_;
  double interval_, start_, end_;
  std::chrono::steady_clock::time_point began_, last_;
  bool printed_ = false;
};

}  // namespace slosh6
