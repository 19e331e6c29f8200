#include "engine/team/thread_tuner.h"

#include <algorithm>

namespace chipdem {

ThreadTuner::ThreadTuner(int max_threads) : max_threads_(max_threads > 1 ? max_threads : 1) {
  if (max_threads_ == 1) phase_ = Phase::Stretch;
}

void ThreadTuner::begin(Phase p, double now_s) {
  phase_ = p;
  phase_start_s_ = window_start_s_ = now_s;
  phase_steps_ = window_steps_ = 0;
  if (p == Phase::TrialOne) current_ = 1;
  if (p == Phase::TrialAll) current_ = max_threads_;
}

void ThreadTuner::chooseAfterTrials(double cost_all, double now_s) {
  const int winner = cost_all < cost_one_ ? max_threads_ : 1;
  // The same team again: look less often. A change: look again soon.
  stretch_s_ = winner == current_before_trials_ ? std::min(2 * stretch_s_, kLongestStretchSeconds)
                                                : kFirstStretchSeconds;
  current_before_trials_ = winner;
  current_ = winner;
  cost_chosen_ = std::min(cost_all, cost_one_);
  begin(Phase::Stretch, now_s);
}

void ThreadTuner::checkStretch(double now_s) {
  if (now_s - phase_start_s_ >= stretch_s_) return begin(Phase::TrialOne, now_s);
  ++window_steps_;
  const double window = now_s - window_start_s_;
  if (window < kTrialSeconds) return;
  if (window / window_steps_ > kDearerFactor * cost_chosen_) {  // the load changed
    stretch_s_ = kFirstStretchSeconds;
    return begin(Phase::TrialOne, now_s);
  }
  window_start_s_ = now_s;
  window_steps_ = 0;
}

void ThreadTuner::stepDone(double now_s) {
  ++steps_;
  if (max_threads_ > 1 && current_ == max_threads_) ++steps_on_all_;
  if (max_threads_ == 1) return;
  if (phase_start_s_ < 0) {  // the first step only starts the clock
    begin(Phase::TrialOne, now_s);
    return;
  }
  ++phase_steps_;
  const double elapsed = now_s - phase_start_s_;
  switch (phase_) {
    case Phase::TrialOne:
      if (elapsed < kTrialSeconds) return;
      cost_one_ = elapsed / phase_steps_;
      return begin(Phase::TrialAll, now_s);
    case Phase::TrialAll:
      if (elapsed < kTrialSeconds) return;
      return chooseAfterTrials(elapsed / phase_steps_, now_s);
    case Phase::Stretch:
      return checkStretch(now_s);
  }
}

}  // namespace chipdem
