#pragma once
// The run's summary (engine/cutting/run_summary.h) from its end state: steady-state forces,
// broken bonds, the energy accounts, the outflow, the speed.
#include <optional>

#include "engine/run/force_sampler.h"
#include "engine/run/run_context.h"

namespace chipdem {

// What the loop knows of the run beyond the simulation's state.
struct RunTotals {
  double wall_s = 0;  // all processes of the run
  int max_threads = 1;
  double all_threads_step_share = 0;
  // The cut length at the sample that resolved the steady force (probes.target_standard_error),
  // where the cut ended; none when it ran its whole length.
  std::optional<double> resolved_at_mm;
};

// Fills `sum` but its status and stop reason (set by the loop) and, unless the run completed, its
// message. The steady window is [f L, L], L the cut length: cut.cut_length_mm, or where the
// steady force was resolved.
void summariseRun(const RunContext& run, const ForceSampler& forces, const RunTotals& totals, RunSummary& sum);

}  // namespace chipdem
