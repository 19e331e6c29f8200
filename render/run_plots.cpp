#include "render/run_plots.h"

#include <toml++/toml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <cmath>
#include <iomanip>

namespace chipdem::render {

double steadyStateStartFraction(const io::RunStatic& run) {
  if (!run.scene_resolved_toml.empty()) {
    try {
      toml::table t = toml::parse(run.scene_resolved_toml);
      if (auto v = t["probes"]["steady_state_start_fraction"].value<double>()) return *v;
    } catch (const std::exception&) {
      // An unparsable scene text only costs the default below.
    }
  }
  return 0.4;
}

LinePlot forcePlot(const io::ForceSeries& f, const io::RunSummary* summary, double from_mm,
                   double to_mm) {
  LinePlot p("Cutting forces", "cut length (mm)", "force per unit width (N/mm)");
  const Rgb8 blue{31, 100, 180}, orange{214, 95, 20};
  PlotSeries fc{"F_c (N/mm)", f.cut_length_mm, f.F_c_N_per_mm, {}, PlotSeries::Style::kLine, blue};
  PlotSeries ft{"F_t (N/mm)", f.cut_length_mm, f.F_t_N_per_mm, {}, PlotSeries::Style::kLine, orange};
  if (summary) {
    const double mc = summary->mean_F_c_N_per_mm, sc = summary->std_F_c_N_per_mm;
    const double mt = summary->mean_F_t_N_per_mm, st = summary->std_F_t_N_per_mm;
    p.add(PlotBand{"F_c steady mean +/- std", from_mm, to_mm, mc - sc, mc + sc, mc, blue});
    p.add(PlotBand{"F_t steady mean +/- std", from_mm, to_mm, mt - st, mt + st, mt, orange});
  }
  p.add(std::move(fc));
  p.add(std::move(ft));
  return p;
}

static std::vector<double> toMicrometres(const std::vector<double>& m) {
  std::vector<double> um(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) um[i] = m[i] * 1e6;
  return um;
}

LinePlot contourPressurePlot(const io::ToolContour& c) {
  LinePlot p("Tool contour stresses (flank < 0 < rake face)",
             "position along the tool contour from the edge (um)", "stress (MPa)");
  const auto s = toMicrometres(c.s_m);
  p.add(PlotSeries{"normal pressure (MPa)", s, c.normal_pressure_MPa, {},
                   PlotSeries::Style::kLineAndPoints, Rgb8{31, 100, 180}});
  p.add(PlotSeries{"shear stress (MPa)", s, c.shear_stress_MPa, {},
                   PlotSeries::Style::kLineAndPoints, Rgb8{40, 150, 60}});
  return p;
}

LinePlot contourAbrasionPlot(const io::ToolContour& c) {
  LinePlot p("Tool abrasion index (flank < 0 < rake face)",
             "position along the tool contour from the edge (um)", "abrasion index (J/m^2)");
  p.add(PlotSeries{"abrasion index (J/m^2)", toMicrometres(c.s_m), c.abrasion_index_J_per_m2, {},
                   PlotSeries::Style::kLineAndPoints, Rgb8{180, 40, 50}});
  return p;
}

LinePlot failureCensusPlot(const io::FailureCensus& f, double bin_um) {
  LinePlot p("Broken bonds by mode against distance from the tool edge", "distance from the tool edge (um)",
             "broken bonds per " + std::to_string(static_cast<int>(bin_um)) + " um");
  double far = 0;
  for (std::size_t e = 0; e < f.size(); ++e)
    if (f.mode[e] != 4 && std::isfinite(f.tool_distance_um[e])) far = std::max(far, f.tool_distance_um[e]);
  const std::size_t bins = static_cast<std::size_t>(far / bin_um) + 1;
  struct Mode {
    std::uint8_t code;
    const char* name;
    Rgb8 color;
  };
  for (const Mode m : {Mode{1, "tensile (opening)", Rgb8{31, 100, 180}}, Mode{2, "shear (sliding)", Rgb8{40, 150, 60}},
                       Mode{3, "compressive (crushing)", Rgb8{180, 40, 50}}}) {
    std::vector<double> count(bins, 0.0), centre(bins);
    for (std::size_t b = 0; b < bins; ++b) centre[b] = (b + 0.5) * bin_um;
    for (std::size_t e = 0; e < f.size(); ++e)
      if (f.mode[e] == m.code && std::isfinite(f.tool_distance_um[e]))
        count[static_cast<std::size_t>(f.tool_distance_um[e] / bin_um)] += 1;
    p.add(PlotSeries{m.name, centre, count, {}, PlotSeries::Style::kLineAndPoints, m.color});
  }
  return p;
}

std::string incompleteRunLabel(const io::RunReader& run) {
  const auto summary = run.readSummary();
  if (summary && summary->status != "interrupted") return "";
  double t_s = summary ? summary->simulated_time_s : 0;
  bool known = summary && t_s > 0;
  if (!known) {
    const io::ForceSeries forces = run.readForces();
    if (forces.size() > 0) {
      t_s = forces.time_s.back();
      known = true;
    }
  }
  char buf[96];
  const char* how = summary ? "interrupted" : "killed";
  if (known)
    std::snprintf(buf, sizeof buf, "incomplete run: %s at t = %.2f us", how, t_s * 1e6);
  else
    std::snprintf(buf, sizeof buf, "incomplete run: %s before its first force sample", how);
  return buf;
}

std::vector<std::string> writeRunPlots(const io::RunReader& run, const std::string& out_dir,
                                       int w, int h) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  const fs::path dir(out_dir);
  const io::ForceSeries forces = run.readForces();
  const auto summary = run.readSummary();
  const std::string label = incompleteRunLabel(run);
  const auto titled = [&](LinePlot p) {
    if (!label.empty()) p.setTitle(p.title() + "  [" + label + "]");
    return p;
  };
  if (forces.size() > 0) {
    // The window /summary names (a cut stopped with its steady force resolved ends early);
    // files written before it: the scene's start fraction of the whole cut.
    double cut_mm = run.staticData().geometry.cut_length_m * 1e3;
    double from = steadyStateStartFraction(run.staticData()) * cut_mm;
    if (summary && summary->steady_window_from_mm && summary->steady_window_to_mm) {
      from = *summary->steady_window_from_mm;
      cut_mm = *summary->steady_window_to_mm;
    }
    const bool haveStats = summary && summary->status == "completed";
    LinePlot p = titled(forcePlot(forces, haveStats ? &*summary : nullptr, from, cut_mm));
    p.writePng((dir / "forces.png").string(), w, h);
    written.push_back((dir / "forces.png").string());
    // CSV with the series and the time column, plus the steady-state statistics as comments.
    const fs::path csv = dir / "forces.csv";
    std::ofstream out(csv);
    if (!out) throw std::runtime_error(csv.string() + ": cannot write CSV");
    out << std::setprecision(10);
    if (!label.empty()) out << "# " << label << '\n';
    if (haveStats)
      out << "# steady state from " << from << " mm: mean_F_c_N_per_mm=" << summary->mean_F_c_N_per_mm
          << " std_F_c_N_per_mm=" << summary->std_F_c_N_per_mm
          << " mean_F_t_N_per_mm=" << summary->mean_F_t_N_per_mm
          << " std_F_t_N_per_mm=" << summary->std_F_t_N_per_mm << '\n';
    out << "time_s,cut_length_mm,F_c_N_per_mm,F_t_N_per_mm\n";
    for (std::size_t i = 0; i < forces.size(); ++i)
      out << forces.time_s[i] << ',' << forces.cut_length_mm[i] << ',' << forces.F_c_N_per_mm[i]
          << ',' << forces.F_t_N_per_mm[i] << '\n';
    if (!out) throw std::runtime_error(csv.string() + ": writing CSV failed");
    written.push_back(csv.string());
  }
  if (const auto census = run.readFailures(); census && census->size() > 0) {
    titled(failureCensusPlot(*census, 10)).writePng((dir / "failures.png").string(), w, h);
    written.push_back((dir / "failures.png").string());
  }
  const io::ToolContour contour = run.readToolContour();
  if (contour.size() > 0) {
    titled(contourPressurePlot(contour)).writePng((dir / "tool_contour_pressure.png").string(), w, h);
    written.push_back((dir / "tool_contour_pressure.png").string());
    titled(contourAbrasionPlot(contour)).writePng((dir / "tool_contour_abrasion.png").string(), w, h);
    written.push_back((dir / "tool_contour_abrasion.png").string());
    const fs::path csv = dir / "tool_contour.csv";
    std::ofstream out(csv);
    if (!out) throw std::runtime_error(csv.string() + ": cannot write CSV");
    out << std::setprecision(10);
    out << "s_m,normal_pressure_MPa,shear_stress_MPa,abrasion_index_J_per_m2\n";
    for (std::size_t i = 0; i < contour.size(); ++i)
      out << contour.s_m[i] << ',' << contour.normal_pressure_MPa[i] << ','
          << contour.shear_stress_MPa[i] << ',' << contour.abrasion_index_J_per_m2[i] << '\n';
    if (!out) throw std::runtime_error(csv.string() + ": writing CSV failed");
    written.push_back(csv.string());
  }
  return written;
}

}  // namespace chipdem::render
