#include "studies/accuracy_plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace chipdem::studies {

namespace {

bool plotted(const AccuracyRow& r, const std::string& group_id) {
  return r.group_id == group_id && r.status == "completed" && !r.is_reference && std::isfinite(r.force_error_percent);
}

std::string costTitle(CostMeasure measure) {
  return measure == CostMeasure::kCpuTime ? "CPU time (s)" : "wall time (s)";
}

double plottedError(const AccuracyRow& r) { return std::max(r.force_error_percent, kSmallestPlottedErrorPercent); }

std::string groupTitle(const std::vector<AccuracyRow>& rows, const std::string& group_id) {
  for (const AccuracyRow& r : rows)
    if (r.group_id == group_id) return r.group.empty() ? "" : " (" + r.group + ")";
  return "";
}

}  // namespace

render::LinePlot paretoPlot(const std::vector<AccuracyRow>& rows, const std::string& group_id) {
  const CostMeasure measure = costMeasureOf(rows, group_id);
  render::LinePlot plot("Force error against cost, one knob at a time" + groupTitle(rows, group_id),
                        costTitle(measure), "max(|F_c|, |F_t|) error vs the knob's reference (%)");
  plot.setLogScale(true, true);
  std::vector<std::string> knobs;
  for (const AccuracyRow& r : rows)
    if (plotted(r, group_id) && std::find(knobs.begin(), knobs.end(), r.knob) == knobs.end()) knobs.push_back(r.knob);
  for (const std::string& knob : knobs) {
    render::PlotSeries series;
    series.name = knob;
    series.style = render::PlotSeries::Style::kPoints;
    for (const AccuracyRow& r : rows) {
      if (!plotted(r, group_id) || r.knob != knob) continue;
      series.x.push_back(costOf(r, measure));
      series.y.push_back(plottedError(r));
      series.point_labels.push_back(r.value + (r.is_base ? " (base)" : ""));
    }
    plot.add(series);
  }
  render::PlotSeries front;
  front.name = "Pareto front";
  front.color = render::Rgb8{90, 90, 90};
  front.line_width = 1.0f;
  for (std::size_t i : paretoFront(rows, group_id, measure)) {
    front.x.push_back(costOf(rows[i], measure));
    front.y.push_back(plottedError(rows[i]));
  }
  if (front.x.size() >= 2) plot.add(front);
  // Room around the points (a factor on log axes) so that no point or label sits on the frame.
  double x_lo = INFINITY, x_hi = 0, y_lo = INFINITY, y_hi = 0;
  for (const render::PlotSeries& series : plot.series())
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      x_lo = std::min(x_lo, series.x[i]), x_hi = std::max(x_hi, series.x[i]);
      y_lo = std::min(y_lo, series.y[i]), y_hi = std::max(y_hi, series.y[i]);
    }
  if (x_hi > 0) plot.setXRange(x_lo / 1.5, x_hi * 2.5);  // labels extend to the right
  if (y_hi > 0) plot.setYRange(y_lo / 1.5, y_hi * 1.5);
  return plot;
}

std::vector<std::string> writeAccuracyReport(const StudySummary& summary, const StudyDefinition& study,
                                             const std::string& out_dir, int w, int h) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  if (!study.hasAccuracyReference()) return files;
  const std::vector<AccuracyRow> rows = accuracyTable(summary, accuracyKnobs(study));
  const std::string csv = (fs::path(out_dir) / "accuracy.csv").string();
  const std::string md = (fs::path(out_dir) / "accuracy.md").string();
  writeAccuracyCsv(rows, csv);
  writeAccuracyMarkdown(rows, study.name, md);
  files.insert(files.end(), {csv, md});
  std::vector<std::string> groups;
  for (const AccuracyRow& r : rows)
    if (plotted(r, r.group_id) && std::find(groups.begin(), groups.end(), r.group_id) == groups.end())
      groups.push_back(r.group_id);
  if (groups.empty()) return files;
  fs::create_directories(fs::path(out_dir) / "plots");
  for (const std::string& group : groups) {
    const std::string stem = (fs::path(out_dir) / "plots" / ("pareto_" + group)).string();
    const render::LinePlot plot = paretoPlot(rows, group);
    plot.writePng(stem + ".png", w, h);
    plot.writeCsv(stem + ".csv");
    files.insert(files.end(), {stem + ".png", stem + ".csv"});
  }
  return files;
}

}  // namespace chipdem::studies
