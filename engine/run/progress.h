#pragma once
// A one-line live progress display (step, simulated time, ETA) for terminals.
#include <chrono>
#include <cstdio>
#include <string>

namespace chipdem {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled), start_(Clock::now()), last_(start_) {}
  // `fraction` in [0, 1]; redraws at most 4 times a second.
  void update(double fraction, const std::string& text) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 1e-6 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%5.1f%%  %s  ETA %.0f s   ", 100 * fraction, text.c_str(), eta);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  Clock::time_point start_, last_;
};

}  // namespace chipdem
