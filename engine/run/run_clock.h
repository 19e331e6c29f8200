#pragma once
// The run's wall clock: from this process's start of the run, and with the wall time of the
// earlier processes of a resumed run.
#include <chrono>

namespace chipdem {

class RunClock {
 public:
  using Clock = std::chrono::steady_clock;
  static double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }
  Clock::time_point started() const { return start_; }
  void addEarlierProcesses(double seconds) { earlier_s_ += seconds; }
  double sinceStart() const { return secondsSince(start_); }  // s, this process
  double total() const { return earlier_s_ + sinceStart(); }  // s, the whole run

 private:
  Clock::time_point start_ = Clock::now();
  double earlier_s_ = 0;
};

}  // namespace chipdem
