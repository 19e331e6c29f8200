#pragma once
// One cutting run from a scene to DIR/run.h5 (+ run.xdmf): the loop over steps with the
// probes (forces, energy, contour), frames, progress and clean finishing on any outcome.
#include <atomic>
#include <functional>
#include <string>

#include "engine/run/run_summary.h"
#include "engine/scene/scene_spec.h"

namespace chipdem {

struct RunOptions {
  std::string out_dir;
  std::string scene_source = "<embedded default>";
  std::string resolved_scene_toml;
  bool show_progress = false;                        // a live line on stderr (terminals)
  const std::atomic<bool>* stop_requested = nullptr; // set by a signal handler
  std::function<void(const std::string&)> info;      // one-line messages (may be empty)
};

struct RunOutcome {
  RunSummary summary;
  std::string h5_path, xdmf_path;
};

// Runs the cut; never throws for simulation failures (they end up in summary.status and
// message); throws h5::IoError when outputs cannot be written.
RunOutcome runCut(const SceneSpec& scene, const RunOptions& options);

}  // namespace chipdem
