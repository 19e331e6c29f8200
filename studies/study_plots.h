#pragma once
// DIR/plots/: steady-state F_c and F_t (N/mm; bars: the standard error of each mean, from batch
// means, engine/probes/steady_state.h) against each swept numeric key that takes more than one
// value (fibre orientation, rake angle, depth of cut, or any other), one curve per combination
// of the other swept keys; F_c as circles and F_t as crosses, drawn a little to either side of
// their x so neither hides the other; below them a panel of F_t/F_c. Only completed cases are
// plotted; the measured points the rows carry (--measured) are drawn beside them as large black
// or grey markers without a line, a series per source, named in the legend.
#include <string>
#include <vector>

#include "render/line_plot.h"
#include "studies/study_definition.h"
#include "studies/study_summary.h"

namespace chipdem::studies {

enum class ForceComponent { kBoth, kCutting, kThrust };

// Keys (indices into summary.parameter_keys) that have more than one numeric value among the
// completed rows: the x axes of the plots.
std::vector<std::size_t> plottableParameters(const StudySummary& summary);

// Short names for labels: "theta 45 deg", "rake 10 deg", "doc 0.05 mm", else "<key> <value>".
std::string parameterLabel(const std::string& key, const std::string& value);

// "fibre orientation (deg)", "rake angle (deg)", "depth of cut (mm)", else the key itself.
std::string parameterTitle(const std::string& key);
// File stem: "force_vs_orientation", "force_vs_rake", "force_vs_depth", else "force_vs_<key>".
std::string plotStem(const std::string& key);

// The plot of `which` force component(s) against parameter `x`, a curve (per component) for each
// combination of the other varying parameters ("rake 10 deg, doc 0.05 mm").
render::LinePlot forceVersusParameter(const StudySummary& summary, std::size_t x, ForceComponent which);

// F_t/F_c against parameter x, a curve per combination of the others, with the measured ratios.
render::LinePlot ratioVersusParameter(const StudySummary& summary, std::size_t x);

// Writes <stem>.png (forces above, the ratio below), <stem>.csv and <stem>_ratio.csv for parameter x (plus <stem>_F_c.png / _F_t.png when there are
// more than three curves per component) into plots_dir; returns the files written.
std::vector<std::string> writeForcePlots(const StudySummary& summary, std::size_t x, const std::string& plots_dir,
                                         int width_px = 960, int height_px = 540);

// Writes <stem>.png and <stem>.csv per plottable parameter (plus <stem>_F_c.png / _F_t.png when
// there are more than three curves per component) into plots_dir; returns the files written.
std::vector<std::string> writeStudyPlots(const StudySummary& summary, const std::string& plots_dir,
                                         int width_px = 960, int height_px = 540);

// combine = "one-at-a-time": for each swept key, the plot over the cases on its line through the
// base point (every other knob at its base; the crossed keys give the curves).
std::vector<std::string> writeOneAtATimePlots(const StudySummary& summary, const StudyDefinition& study,
                                              const std::string& plots_dir, int width_px = 960, int height_px = 540);

}  // namespace chipdem::studies
