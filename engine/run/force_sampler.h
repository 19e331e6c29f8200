#pragma once
// The force sampler: the tool's reaction summed over every step and written as its mean over
// each sample interval, with the energy accounts, into run.h5's /forces and /energy. It stops
// the run when the energy balance fails once the tool is engaged.
#include <vector>

#include "engine/run/run_context.h"
#include "engine/run/run_observer.h"

namespace chipdem {

struct RunLoopState;

// The samples so far, for the steady-state statistics.
struct ForceSeries {
  std::vector<double> cut_length_mm, F_c, F_t;  // mm, N/mm, N/mm
};

class ForceSampler : public RunObserver {
 public:
  ForceSampler(const RunContext& run, long sample_steps);
  void eachStep() override;
  void act() override { sample(true); }
  // check: stop on the energy balance (throws SimulationError); not for the partial sample
  // after a stop, which only records.
  void sample(bool check);
  bool hasPartialSample() const { return acc_.steps > 0; }

  double lastF_c() const { return last_F_c_; }  // N/mm, of the last sample
  double lastF_t() const { return last_F_t_; }
  double balanceError() const { return balance_error_; }  // of the last sample
  const ForceSeries& series() const { return series_; }
  // The sampler's part of a checkpoint (engine/io/checkpoint.h), and back; restore takes the
  // series out of `loop`.
  void save(RunLoopState& loop) const;
  void restore(RunLoopState& loop);

 private:
  // The tool's reaction summed over the steps of one sample interval, N.
  struct Sums {
    double F_c = 0, F_t = 0;
    long steps = 0;
  };
  void checkEnergyBalance(double cut_mm, const EnergySnapshot& e) const;

  const RunContext& run_;
  Sums acc_;
  double last_F_c_ = 0, last_F_t_ = 0, balance_error_ = 0;
  ForceSeries series_;
};

}  // namespace chipdem
