#pragma once
// The run loop's observers: what runs after a step besides the physics (the force sampler, the
// frame writer, the checkpointer, the thread tuner, the progress line), each acting after the
// steps its trigger names, as LAMMPS's fixes at end_of_step or HOOMD-blue's writers and updaters.
// They run on one thread of the step's team while the others wait (Simulation::advance).
#include <vector>

namespace chipdem {

// After the steps whose count is `phase` past a multiple of `period`; period 0: never.
struct Trigger {
  long period = 1;
  long phase = 0;
  bool operator()(long steps) const { return period > 0 && steps % period == phase; }
};

class RunObserver {
 public:
  explicit RunObserver(Trigger trigger) : trigger_(trigger) {}
  virtual ~RunObserver() = default;
  // After every step, before the trigger is asked: what must see each step (a sum over them).
  virtual void eachStep() {}
  // Whether to act after the step that brought the count to `steps`.
  virtual bool due(long steps) const { return trigger_(steps); }
  virtual void act() = 0;
  // false: the team's steps should end here (the thread tuner's new team size).
  virtual bool keepsTeam() const { return true; }

 private:
  Trigger trigger_;
};

// Each observer in order after the step that brought the count to `steps`; false when one of
// them wants the team's steps to end.
inline bool observeStep(const std::vector<RunObserver*>& observers, long steps) {
  bool keep_team = true;
  for (RunObserver* o : observers) {
    o->eachStep();
    if (o->due(steps)) o->act();
    keep_team = o->keepsTeam() && keep_team;
  }
  return keep_team;
}

}  // namespace chipdem
