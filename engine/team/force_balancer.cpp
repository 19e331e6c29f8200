#include "engine/team/force_balancer.h"

#include <algorithm>
#include <cmath>

namespace chipdem {
namespace {

// Each step moves the split a fraction of the way to the one its rates ask for: a thread
// descheduled in one step (its time 100 times the others') moves it little.
constexpr double kBlend = 0.1;
// No thread's share falls below this fraction of an equal one.
constexpr double kMinShareOfEqual = 0.25;

}  // namespace

void ForceBalancer::chunkOf(long n, int t, int threads, long& lo, long& hi) const {
  if (threads != threads_) {
    lo = n * t / threads;
    hi = n * (t + 1) / threads;
    return;
  }
  const auto at = [n](double f) { return std::min(n, static_cast<long>(std::llround(f * static_cast<double>(n)))); };
  lo = t == 0 ? 0 : at(bounds_[t]);
  hi = t == threads - 1 ? n : at(bounds_[t + 1]);
}

void ForceBalancer::update(int threads, const std::vector<double>& seconds) {
  if (threads < 2) return;
  if (threads != threads_) {
    threads_ = threads;
    bounds_.resize(threads + 1);
    for (int t = 0; t <= threads; ++t) bounds_[t] = static_cast<double>(t) / threads;
  }
  // Member scratch: no allocation in the step once the team size is known.
  rate_.resize(threads);
  target_.resize(threads);
  share_.resize(threads);
  held_.assign(threads, 0);
  // Rate of thread t: its share per second; the split that equalises times gives each thread
  // a share in proportion to its rate.
  for (int t = 0; t < threads; ++t) {
    if (!(seconds[t] > 0) || !std::isfinite(seconds[t])) return;  // no measurement: keep the split
    rate_[t] = (bounds_[t + 1] - bounds_[t]) / seconds[t];
  }
  // The target shares: in proportion to the rates, none below the minimum (those that would
  // be are held at it and the rest share what is left, in proportion to their rates).
  const double min_share = kMinShareOfEqual / threads;
  for (bool changed = true; changed;) {
    changed = false;
    double free_rate = 0, left = 1;
    for (int t = 0; t < threads; ++t) {
      if (held_[t]) left -= min_share;
      else free_rate += rate_[t];
    }
    for (int t = 0; t < threads; ++t) {
      target_[t] = held_[t] ? min_share : left * rate_[t] / free_rate;
      if (!held_[t] && target_[t] < min_share) {
        held_[t] = 1;
        changed = true;
      }
    }
  }
  // Old shares and targets both sum to 1 and respect the minimum, so their blend does too.
  double sum = 0;
  for (int t = 0; t < threads; ++t) {
    share_[t] = (1 - kBlend) * (bounds_[t + 1] - bounds_[t]) + kBlend * target_[t];
    sum += share_[t];
  }
  for (int t = 0; t < threads; ++t) bounds_[t + 1] = bounds_[t] + share_[t] / sum;
  bounds_[threads] = 1.0;
}

}  // namespace chipdem
