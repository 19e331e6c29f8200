#pragma once
// One cutting run from a scene to DIR/run.h5 (+ run.xdmf): the loop over steps with the
// probes (forces, energy, contour), frames, progress and clean finishing on any outcome.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "engine/team/phase_times.h"
#include "engine/cutting/run_size.h"
#include "engine/cutting/run_summary.h"
#include "engine/scene/scene_spec.h"

namespace chipdem {

struct RunOptions {
  std::string out_dir;
  std::string scene_source = "<embedded default>";
  std::string resolved_scene_toml;
  bool show_progress = false;                        // a live line on stderr (terminals)
  const std::atomic<bool>* stop_requested = nullptr; // set by a signal handler
  std::function<void(const std::string&)> info;      // one-line messages (may be empty)
  // Continue from out_dir/checkpoint.h5 and append to out_dir/run.h5; the scene must be the
  // one stored in the checkpoint (resolved_scene_toml is compared with it).
  bool resume = false;
  // Tests: behave as if a stop signal came after this many steps in total (0: never).
  long stop_after_steps = 0;
  bool phase_times = false;  // time each thread's phases (RunOutcome::phase_times)
  // Refuse (RunTooLarge) a scene above these; empty: only what no run can hold is refused.
  std::optional<RunSizeLimits> size_limits;
  // Called once before the first step, when the stop request starts to be answered at a step's
  // end (before it, a caller may rather stop at once: nothing is worth saving yet).
  std::function<void()> steps_begin;
};

struct RunOutcome {
  RunSummary summary;
  std::string h5_path, xdmf_path;
  PhaseTimesReport phase_times;  // the steps of this call, when RunOptions::phase_times
};

// Runs the cut; never throws for simulation failures (they end up in summary.status and
// message); throws h5::IoError when outputs cannot be written and CheckpointError
// (engine/io/checkpoint.h) when a resume finds no usable checkpoint, RunTooLarge
// (engine/cutting/run_size.h) for a scene above options.size_limits.
RunOutcome runCut(const SceneSpec& scene, const RunOptions& options);

}  // namespace chipdem
