#pragma once
// The thread tuner on the run (engine/team/thread_tuner.h): it times every step, and the team's
// steps end when it picks another team size, which the loop then sets before the next ones.
// Off (one fixed team) when the scene names a thread count or only one thread is allowed.
#include <omp.h>

#include "engine/run/run_clock.h"
#include "engine/run/run_observer.h"
#include "engine/team/thread_tuner.h"

namespace chipdem {

class ThreadTuning : public RunObserver {
 public:
  ThreadTuning(bool tune, int max_threads, const RunClock& clock)
      : RunObserver(Trigger{tune ? 1 : 0}), tune_(tune), max_threads_(max_threads),
        team_(max_threads), tuner_(tune ? max_threads : 1), clock_(clock) {}
  void act() override { tuner_.stepDone(clock_.sinceStart()); }
  bool keepsTeam() const override { return !wantsOtherTeam(); }
  // Before a stretch of steps: the team size the tuner picked.
  void setTeamSize() {
    if (wantsOtherTeam()) omp_set_num_threads(team_ = tuner_.threads());
  }
  // After the run: the thread count as the caller had it.
  void restoreThreads() const {
    if (tune_) omp_set_num_threads(max_threads_);
  }
  // Of the steps, run on all threads (1 or 0 without tuning: a fixed team of several or one).
  double allThreadsStepShare() const {
    return tune_ ? tuner_.allThreadsShare() : (max_threads_ > 1 ? 1.0 : 0.0);
  }

 private:
  bool wantsOtherTeam() const { return tune_ && tuner_.threads() != team_; }

  bool tune_;
  int max_threads_, team_;
  ThreadTuner tuner_;
  const RunClock& clock_;
};

}  // namespace chipdem
