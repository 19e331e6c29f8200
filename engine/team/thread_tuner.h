#pragma once
// Picks the team size of a run's steps by timing them (numerics.threads = 0, the default).
// Results do not depend on the thread count (bit-identical for any count), only the speed does,
// and on a shared machine more threads can be far slower: one descheduled thread stalls every
// barrier of the step (a 2-thread step measured at 35 ms against 0.3 ms on one thread with four
// other jobs on two cores). So the run times a short trial on one thread and one on all of them,
// runs the faster for a stretch, and tries again: the stretch doubles while the same team keeps
// winning, and a stretch ends early when its steps get much dearer than the trial said.
namespace chipdem {

class ThreadTuner {
 public:
  // max_threads <= 1: always one thread.
  explicit ThreadTuner(int max_threads);

  int threads() const { return current_; }  // for the next step
  // After every step, with the wall clock in seconds (any fixed origin).
  void stepDone(double now_s);

  // Share of the steps run on all threads so far.
  double allThreadsShare() const { return steps_ ? double(steps_on_all_) / double(steps_) : 0.0; }

  static constexpr double kTrialSeconds = 0.02;  // per trial and per check window (>= 1 step)
  static constexpr double kFirstStretchSeconds = 0.5;
  static constexpr double kLongestStretchSeconds = 8;
  static constexpr double kDearerFactor = 2;  // a window this much dearer than the trial ends the stretch

 private:
  enum class Phase { TrialOne, TrialAll, Stretch };
  void begin(Phase p, double now_s);
  void chooseAfterTrials(double cost_all, double now_s);
  void checkStretch(double now_s);

  int max_threads_;
  int current_ = 1;
  int current_before_trials_ = 1;  // the team of the last stretch
  Phase phase_ = Phase::TrialOne;
  double phase_start_s_ = -1;  // < 0: the clock's origin is not known yet
  long phase_steps_ = 0;
  double window_start_s_ = 0;
  long window_steps_ = 0;
  double cost_one_ = 0;     // s per step in the last trial on one thread
  double cost_chosen_ = 0;  // s per step of the team chosen, in its trial
  double stretch_s_ = kFirstStretchSeconds;
  long steps_ = 0, steps_on_all_ = 0;
};

}  // namespace chipdem
