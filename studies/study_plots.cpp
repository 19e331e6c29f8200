#include "studies/study_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "engine/scene/number_format.h"
#include "render/frame_renderer.h"
#include "render/image_compose.h"
#include "studies/accuracy_table.h"

namespace chipdem::studies {

namespace {

bool plotted(const SummaryRow& row, std::size_t x) {
  return row.status == "completed" && !std::isnan(row.parameter_value[x]);
}

std::set<std::string> valuesOf(const StudySummary& s, std::size_t k) {
  std::set<std::string> values;
  for (const SummaryRow& row : s.rows)
    if (row.status == "completed") values.insert(row.parameter_text[k]);
  return values;
}

// The curve a row belongs to: the values of the other parameters that vary.
std::string groupLabel(const StudySummary& s, const SummaryRow& row, std::size_t x) {
  std::string label;
  for (std::size_t k = 0; k < s.parameter_keys.size(); ++k) {
    if (k == x || valuesOf(s, k).size() < 2) continue;
    label += (label.empty() ? "" : ", ") + parameterLabel(s.parameter_keys[k], row.parameter_text[k]);
  }
  return label;
}

struct Curve {
  std::vector<std::pair<double, const SummaryRow*>> points;
};

std::vector<std::pair<std::string, Curve>> curvesOf(const StudySummary& s, std::size_t x) {
  std::vector<std::pair<std::string, Curve>> curves;  // in order of first appearance
  for (const SummaryRow& row : s.rows) {
    if (!plotted(row, x)) continue;
    const std::string label = groupLabel(s, row, x);
    auto it = std::find_if(curves.begin(), curves.end(), [&](const auto& c) { return c.first == label; });
    if (it == curves.end()) it = curves.insert(curves.end(), {label, Curve{}});
    it->second.points.emplace_back(row.parameter_value[x], &row);
  }
  for (auto& [label, curve] : curves)
    std::stable_sort(curve.points.begin(), curve.points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return curves;
}

// A standard error that is not known is drawn as no bar (NaN).
double knownError(double sem) { return std::isfinite(sem) && sem > 0 ? sem : std::nan(""); }

// F_c as circles, F_t as crosses, each drawn `offset` to its side of x so neither hides the other.
render::PlotSeries seriesOf(const std::string& force, const std::string& label, const Curve& curve, bool thrust,
                            double offset) {
  render::PlotSeries series;
  series.name = force + (label.empty() ? "" : ", " + label);
  series.style = render::PlotSeries::Style::kLineAndPoints;
  series.marker = thrust ? render::PlotSeries::Marker::kCross : render::PlotSeries::Marker::kCircle;
  series.x_offset = thrust ? offset : -offset;
  for (const auto& [x, row] : curve.points) {
    series.x.push_back(x);
    series.y.push_back(thrust ? row->mean_F_t_N_per_mm : row->mean_F_c_N_per_mm);
    series.y_error.push_back(knownError(thrust ? row->sem_F_t_N_per_mm : row->sem_F_c_N_per_mm));
  }
  return series;
}

// F_t / F_c of each case, its standard error from the two (independent errors assumed).
render::PlotSeries ratioSeriesOf(const std::string& label, const Curve& curve) {
  render::PlotSeries series;
  series.name = "F_t/F_c" + (label.empty() ? "" : ", " + label);
  series.style = render::PlotSeries::Style::kLineAndPoints;
  series.marker = render::PlotSeries::Marker::kCircle;
  for (const auto& [x, row] : curve.points) {
    const double fc = row->mean_F_c_N_per_mm, ft = row->mean_F_t_N_per_mm;
    if (!(std::fabs(fc) > 0)) continue;
    const double r = ft / fc;
    const double ec = knownError(row->sem_F_c_N_per_mm), et = knownError(row->sem_F_t_N_per_mm);
    series.x.push_back(x);
    series.y.push_back(r);
    series.y_error.push_back(std::isfinite(ec) && std::isfinite(et) && ft != 0
                                 ? std::fabs(r) * std::hypot(ec / fc, et / ft)
                                 : std::nan(""));
  }
  return series;
}

// The measured points at each row's x, one series per source (in order of first appearance);
// a point that several cases share at one x is drawn once. Every status: the points are data.
std::vector<render::PlotSeries> measuredSeries(const StudySummary& s, std::size_t x, bool thrust) {
  std::vector<render::PlotSeries> series;
  for (const SummaryRow& row : s.rows) {
    const double y = thrust ? row.measured_F_t_N_per_mm : row.measured_F_c_N_per_mm;
    if (!row.has_measured || std::isnan(y) || std::isnan(row.parameter_value[x])) continue;
    const std::string name = std::string(thrust ? "F_t" : "F_c") + ", " +
                             (row.measured_source.empty() ? "measured" : row.measured_source);
    auto it = std::find_if(series.begin(), series.end(), [&](const auto& m) { return m.name == name; });
    if (it == series.end()) {
      it = series.insert(series.end(), render::PlotSeries{});
      it->name = name;
      it->style = render::PlotSeries::Style::kPoints;
      it->marker = thrust ? render::PlotSeries::Marker::kSquare : render::PlotSeries::Marker::kDiamond;
      it->marker_size = 12;
      // Their own style: large markers, no line, in black (F_c) and grey (F_t).
      it->color = thrust ? render::Rgb8{110, 110, 110} : render::Rgb8{0, 0, 0};
    }
    bool drawn = false;
    for (std::size_t k = 0; k < it->x.size(); ++k) drawn = drawn || (it->x[k] == row.parameter_value[x] && it->y[k] == y);
    if (!drawn) it->x.push_back(row.parameter_value[x]), it->y.push_back(y);
  }
  return series;
}

// The y range of every series and error bar, widened by 5 % on each side.
void withForceMargin(render::LinePlot& plot) {
  double lo = INFINITY, hi = -INFINITY;
  for (const render::PlotSeries& series : plot.series())
    for (std::size_t k = 0; k < series.y.size(); ++k) {
      const double e = k < series.y_error.size() && std::isfinite(series.y_error[k]) ? series.y_error[k] : 0;
      lo = std::min(lo, series.y[k] - e), hi = std::max(hi, series.y[k] + e);
    }
  const double margin = hi > lo ? 0.05 * (hi - lo) : 1;
  if (std::isfinite(lo) && std::isfinite(hi)) plot.setYRange(lo - margin, hi + margin);
}

std::string titleFor(const std::string& key, ForceComponent which) {
  const std::string forces = which == ForceComponent::kBoth      ? "Mean F_c and F_t"
                             : which == ForceComponent::kCutting ? "Mean cutting force F_c"
                                                                 : "Mean thrust force F_t";
  std::string what = parameterTitle(key);
  what = what.substr(0, what.find(" ("));
  return forces + " vs " + what + " (bars: standard error)";
}

// A twentieth of the x span between F_c and F_t at one x.
double componentOffset(const StudySummary& s, std::size_t x) {
  double lo = INFINITY, hi = -INFINITY;
  for (const SummaryRow& row : s.rows)
    if (plotted(row, x)) lo = std::min(lo, row.parameter_value[x]), hi = std::max(hi, row.parameter_value[x]);
  return hi > lo ? 0.012 * (hi - lo) : 0.0;
}

}  // namespace

std::vector<std::size_t> plottableParameters(const StudySummary& s) {
  std::vector<std::size_t> keys;
  for (std::size_t k = 0; k < s.parameter_keys.size(); ++k) {
    std::set<double> values;
    for (const SummaryRow& row : s.rows)
      if (plotted(row, k)) values.insert(row.parameter_value[k]);
    if (values.size() >= 2) keys.push_back(k);
  }
  return keys;
}

std::string parameterLabel(const std::string& key, const std::string& value) {
  if (key == "specimen.fibre_orientation_deg") return "theta " + value + " deg";
  if (key == "tool.rake_angle_deg") return "rake " + value + " deg";
  if (key == "cut.depth_of_cut_mm") return "doc " + value + " mm";
  return key + " " + value;
}

std::string parameterTitle(const std::string& key) {
  if (key == "specimen.fibre_orientation_deg") return "fibre orientation (deg)";
  if (key == "tool.rake_angle_deg") return "rake angle (deg)";
  if (key == "cut.depth_of_cut_mm") return "depth of cut (mm)";
  return key;
}

std::string plotStem(const std::string& key) {
  if (key == "specimen.fibre_orientation_deg") return "force_vs_orientation";
  if (key == "tool.rake_angle_deg") return "force_vs_rake";
  if (key == "cut.depth_of_cut_mm") return "force_vs_depth";
  return "force_vs_" + key;
}

render::LinePlot forceVersusParameter(const StudySummary& s, std::size_t x, ForceComponent which) {
  render::LinePlot plot(titleFor(s.parameter_keys[x], which), parameterTitle(s.parameter_keys[x]),
                        "force per unit width (N/mm)");
  double lo = INFINITY, hi = -INFINITY;
  const double offset = which == ForceComponent::kBoth ? componentOffset(s, x) : 0.0;
  for (const auto& [label, curve] : curvesOf(s, x)) {
    for (const auto& point : curve.points) lo = std::min(lo, point.first), hi = std::max(hi, point.first);
    if (which != ForceComponent::kThrust) plot.add(seriesOf("F_c", label, curve, false, offset));
    if (which != ForceComponent::kCutting) plot.add(seriesOf("F_t", label, curve, true, offset));
  }
  bool any_measured = false;
  for (bool thrust : {false, true}) {
    if (which == (thrust ? ForceComponent::kCutting : ForceComponent::kThrust)) continue;
    for (render::PlotSeries& measured : measuredSeries(s, x, thrust)) {
      for (double v : measured.x) lo = std::min(lo, v), hi = std::max(hi, v);
      measured.x_offset = thrust ? offset : -offset;
      plot.add(std::move(measured));
      any_measured = true;
    }
  }
  // A margin so the error bars of the first and last points are not drawn on the frame.
  if (hi > lo) plot.setXRange(lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo));
  if (any_measured) withForceMargin(plot);  // markers are large: one at the extreme would be cut in half
  return plot;
}

render::LinePlot ratioVersusParameter(const StudySummary& s, std::size_t x) {
  std::string what = parameterTitle(s.parameter_keys[x]);
  what = what.substr(0, what.find(" ("));
  render::LinePlot plot("F_t/F_c vs " + what + " (bars: standard error)", parameterTitle(s.parameter_keys[x]),
                        "F_t / F_c");
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& [label, curve] : curvesOf(s, x)) {
    for (const auto& point : curve.points) lo = std::min(lo, point.first), hi = std::max(hi, point.first);
    render::PlotSeries series = ratioSeriesOf(label, curve);
    if (!series.x.empty()) plot.add(std::move(series));
  }
  // Measured ratios where a source gives both forces.
  render::PlotSeries measured;
  measured.name = "F_t/F_c, measured";
  measured.style = render::PlotSeries::Style::kPoints;
  measured.marker = render::PlotSeries::Marker::kDiamond;
  measured.marker_size = 12;
  measured.color = render::Rgb8{0, 0, 0};
  for (const SummaryRow& row : s.rows) {
    if (!row.has_measured || std::isnan(row.parameter_value[x]) || !(std::fabs(row.measured_F_c_N_per_mm) > 0) ||
        std::isnan(row.measured_F_t_N_per_mm))
      continue;
    const double r = row.measured_F_t_N_per_mm / row.measured_F_c_N_per_mm;
    bool drawn = false;
    for (std::size_t k = 0; k < measured.x.size(); ++k) drawn = drawn || (measured.x[k] == row.parameter_value[x] && measured.y[k] == r);
    if (!drawn) measured.x.push_back(row.parameter_value[x]), measured.y.push_back(r);
  }
  if (!measured.x.empty()) plot.add(std::move(measured));
  if (hi > lo) plot.setXRange(lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo));
  withForceMargin(plot);
  return plot;
}

std::vector<std::string> writeForcePlots(const StudySummary& s, std::size_t x, const std::string& plots_dir, int w,
                                         int h) {
  namespace fs = std::filesystem;
  fs::create_directories(plots_dir);
  const std::string stem = (fs::path(plots_dir) / plotStem(s.parameter_keys[x])).string();
  const render::LinePlot both = forceVersusParameter(s, x, ForceComponent::kBoth);
  const render::LinePlot ratio = ratioVersusParameter(s, x);
  // One image: the forces above, their ratio in a panel below.
  const int top = h * 64 / 100;
  auto sheet = render::blankRgb(w, h, 255);
  render::blit(both.render(w, top), sheet, 0, h - top);
  render::blit(ratio.render(w, h - top), sheet, 0, 0);
  render::writePng(sheet, stem + ".png");
  both.writeCsv(stem + ".csv");
  ratio.writeCsv(stem + "_ratio.csv");
  std::vector<std::string> files{stem + ".png", stem + ".csv", stem + "_ratio.csv"};
  if (curvesOf(s, x).size() <= 3) return files;
  forceVersusParameter(s, x, ForceComponent::kCutting).writePng(stem + "_F_c.png", w, h);
  forceVersusParameter(s, x, ForceComponent::kThrust).writePng(stem + "_F_t.png", w, h);
  files.insert(files.end(), {stem + "_F_c.png", stem + "_F_t.png"});
  return files;
}

std::vector<std::string> writeStudyPlots(const StudySummary& s, const std::string& plots_dir, int w, int h) {
  std::vector<std::string> files;
  for (std::size_t x : plottableParameters(s)) {
    const auto written = writeForcePlots(s, x, plots_dir, w, h);
    files.insert(files.end(), written.begin(), written.end());
  }
  return files;
}

std::vector<std::string> writeOneAtATimePlots(const StudySummary& s, const StudyDefinition& study,
                                              const std::string& plots_dir, int w, int h) {
  const std::vector<AccuracyKnob> knobs = accuracyKnobs(study);
  std::vector<std::string> files;
  for (std::size_t x = 0; x < s.parameter_keys.size(); ++x) {
    StudySummary line = s;  // the cases on x's line through the base point
    line.rows.clear();
    for (const SummaryRow& row : s.rows)
      if (otherKnobsAtBase(row, x, knobs)) line.rows.push_back(row);
    const auto keys = plottableParameters(line);
    if (std::find(keys.begin(), keys.end(), x) == keys.end()) continue;
    const auto written = writeForcePlots(line, x, plots_dir, w, h);
    files.insert(files.end(), written.begin(), written.end());
  }
  return files;
}

}  // namespace chipdem::studies
