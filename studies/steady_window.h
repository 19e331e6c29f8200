#pragma once
// The steady part of a cut as the engine takes it for /summary's means: the cut length from
// `probes.steady_state_start_fraction` of the cut to its end, ends included; the end is
// cut.cut_length_mm, or where the cut stopped with its steady force resolved
// (probes.target_standard_error).
#include <vector>

#include "engine/io/run_reader.h"
#include "engine/scene/scene_spec.h"

namespace chipdem::studies {

struct SteadyWindow {
  double from_mm = 0, to_mm = 0;
  bool holds(double cut_length_mm) const { return cut_length_mm >= from_mm && cut_length_mm <= to_mm; }
};

inline SteadyWindow steadyWindowOf(const SceneSpec& scene) {
  const double to = scene.cut.cut_length_mm;
  return SteadyWindow{scene.probes.steady_state_start_fraction * to, to};
}

// The window the run's /summary names; the scene's for a file written before it did.
inline SteadyWindow steadyWindowOf(const SceneSpec& scene, const io::RunSummary* summary) {
  if (summary && summary->steady_window_from_mm && summary->steady_window_to_mm)
    return SteadyWindow{*summary->steady_window_from_mm, *summary->steady_window_to_mm};
  return steadyWindowOf(scene);
}

// The samples of `values` whose cut length lies in the window, in order.
inline std::vector<double> inWindow(const std::vector<double>& cut_length_mm, const std::vector<double>& values,
                                    const SteadyWindow& window) {
  std::vector<double> kept;
  for (std::size_t k = 0; k < values.size() && k < cut_length_mm.size(); ++k)
    if (window.holds(cut_length_mm[k])) kept.push_back(values[k]);
  return kept;
}

}  // namespace chipdem::studies
