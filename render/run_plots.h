#pragma once
// The plots of one run (what `chipdem plot` writes), built on LinePlot.
#include <string>
#include <vector>

#include "engine/io/run_reader.h"
#include "render/line_plot.h"

namespace chipdem::render {

// Share of the cut before steady state: probes.steady_state_start_fraction from the run's
// resolved scene; 0.4 (the scene default) when absent.
double steadyStateStartFraction(const io::RunStatic& run);

// F_c and F_t (N/mm) against cut length (mm), with the steady-state mean +- std band of each
// when a summary is given.
LinePlot forcePlot(const io::ForceSeries& forces, const io::RunSummary* summary,
                   double steady_from_mm, double steady_to_mm);
// Normal pressure and shear stress (MPa) against position along the tool contour (um).
LinePlot contourPressurePlot(const io::ToolContour& contour);
// Abrasion index (J/m^2) against position along the tool contour (um).
LinePlot contourAbrasionPlot(const io::ToolContour& contour);

// Broken bonds by failure mode against the distance of their midpoint from the tool's edge, in
// bins of bin_um (the outflow cuts left out).
LinePlot failureCensusPlot(const io::FailureCensus& census, double bin_um);

// The label of an incomplete run, drawn on its frames and in its plots' titles: "incomplete
// run: killed at t = 3.20 us" (no /summary: the process was killed), "incomplete run:
// interrupted at t = ..." (status interrupted); the time is the last force sample's (the
// summary's for an interrupted run). Empty for a completed or failed run.
std::string incompleteRunLabel(const io::RunReader& run);

// Writes forces.png/.csv, failures.png, tool_contour_pressure.png, tool_contour_abrasion.png and
// tool_contour.csv into out_dir (skipping series the file lacks); returns the files written.
// An incomplete run's label (above) ends every plot's title.
std::vector<std::string> writeRunPlots(const io::RunReader& run, const std::string& out_dir,
                                       int width_px = 960, int height_px = 540);

}  // namespace chipdem::render
