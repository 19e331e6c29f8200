#include "app/calibration_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/scene/number_format.h"
#ifdef CHIPDEM_HAVE_RENDER
#include "render/line_plot.h"
#endif

namespace chipdem::app {
namespace {

std::string fixed(double x, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << x;
  return o.str();
}

std::string range(const PropertyTarget& p) {
  return p.low == p.high ? formatShortest(p.value) : formatShortest(p.low) + "-" + formatShortest(p.high);
}

void row(std::ostream& o, const char* name, const char* unit, double measured, const PropertyTarget& p,
         double tolerance, const char* fitted) {
  const double error = p.error(measured, tolerance);
  o << "| " << name << " | " << unit << " | " << fixed(measured, 1) << " | " << range(p) << " | "
    << fixed(100 * (measured / p.value - 1), 1) << " % | " << (error > 0 ? "no" : "yes") << " | " << fitted << " |\n";
}

void writeCurveCsv(const std::filesystem::path& dir, const StressStrainCurve& c) {
  std::ofstream f(dir / (std::string(virtualTestName(c.kind)) + ".csv"));
  f << (c.kind == VirtualTestKind::InPlaneShear ? "shear_strain_1" : "strain_1") << ",stress_MPa,broken_bond_share_1\n";
  for (std::size_t k = 0; k < c.strain.size(); ++k)
    f << formatShortest(c.strain[k]) << "," << formatShortest(c.stress_MPa[k]) << ","
      << formatShortest(c.broken_share[k]) << "\n";
}

void writeFractureCsv(const std::filesystem::path& dir, const FractureCurve& c) {
  std::ofstream f(dir / (std::string(fractureTestName(c.kind)) + ".csv"));
  f << "displacement_um,load_N_per_mm,crack_advance_um,fracture_energy_J_per_m2\n";
  for (std::size_t k = 0; k < c.displacement_um.size(); ++k)
    f << formatShortest(c.displacement_um[k]) << "," << formatShortest(c.load_N_per_mm[k]) << ","
      << formatShortest(c.crack_advance_um[k]) << "," << formatShortest(c.fracture_energy_J_per_m2[k]) << "\n";
}

#ifdef CHIPDEM_HAVE_RENDER
// The load-displacement curve and the R-curve (energy taken over crack area against the
// crack's advance), side by side in two files.
void writeFracturePngs(const std::filesystem::path& dir, const FractureCurve& c) {
  const std::string name = fractureTestName(c.kind);
  render::LinePlot load(name, "displacement, um", "load, N/mm");
  render::PlotSeries s;
  s.name = "virtual test";
  s.x = c.displacement_um;
  s.y = c.load_N_per_mm;
  load.add(s);
  load.writePng((dir / (name + ".png")).string());
  render::LinePlot r(name + ": R-curve", "crack advance, um", "G, J/m^2");
  render::PlotSeries curve;
  curve.name = "energy taken / crack area";
  for (std::size_t k = 0; k < c.crack_advance_um.size(); ++k)
    if (c.crack_advance_um[k] > 0) curve.x.push_back(c.crack_advance_um[k]), curve.y.push_back(c.fracture_energy_J_per_m2[k]);
  render::PlotSeries g;
  g.name = "G (slope)";
  g.style = render::PlotSeries::Style::kPoints;
  g.x = {curve.x.empty() ? 0.0 : curve.x.back()};
  g.y = {c.G_J_per_m2};
  r.add(curve).add(g);
  r.writePng((dir / (name + "-r-curve.png")).string());
}

void writeCurvePng(const std::filesystem::path& dir, const StressStrainCurve& c) {
  const bool shear = c.kind == VirtualTestKind::InPlaneShear;
  render::LinePlot plot(virtualTestName(c.kind), shear ? "engineering shear strain, %" : "strain, %",
                        shear ? "shear stress, MPa" : "stress, MPa");
  render::PlotSeries s;
  s.name = "virtual test";
  for (std::size_t k = 0; k < c.strain.size(); ++k) {
    s.x.push_back(100 * c.strain[k]);
    s.y.push_back(c.stress_MPa[k]);
  }
  render::PlotSeries peak;
  peak.name = "strength";
  peak.style = render::PlotSeries::Style::kPoints;
  peak.x = {100 * c.strain_at_peak};
  peak.y = {c.strength_MPa};
  plot.add(s).add(peak);
  plot.writePng((dir / (std::string(virtualTestName(c.kind)) + ".png")).string());
}
#endif

}  // namespace

void writeCalibrationReport(const std::string& dir_name, const SceneSpec& scene, const MaterialMeasures& m,
                            const MaterialTargets& t, const std::vector<CalibrationStep>& history) {
  const std::filesystem::path dir(dir_name);
  std::filesystem::create_directories(dir);
  for (const StressStrainCurve& c : m.curves) {
    writeCurveCsv(dir, c);
#ifdef CHIPDEM_HAVE_RENDER
    writeCurvePng(dir, c);
#endif
  }
  for (const FractureCurve& c : m.fracture_curves) {
    writeFractureCsv(dir, c);
#ifdef CHIPDEM_HAVE_RENDER
    writeFracturePngs(dir, c);
#endif
  }
  std::ofstream o(dir / "report.md");
  o << "# Calibration at disc diameter " << formatShortest(scene.specimen.disc_diameter_um) << " um\n\n"
    << "| property | unit | measured | target | vs target value | within " << formatShortest(100 * t.tolerance)
    << " % | fitted |\n|---|---|---|---|---|---|---|\n";
  row(o, "E1", "GPa", m.E1_GPa, t.E1_GPa, t.tolerance, "fibre E");
  row(o, "E2", "GPa", m.E2_GPa, t.E2_GPa, t.tolerance, "interface E");
  row(o, "G12", "GPa", m.G12_GPa, t.G12_GPa, t.tolerance, "interface beam width");
  row(o, "X_T", "MPa", m.XT_MPa, t.XT_MPa, t.tolerance, "fibre strengths");
  const bool hashin = scene.bonds.interface.failure_rule == "hashin-matrix";
  row(o, "Y_T", "MPa", m.YT_MPa, t.YT_MPa, t.tolerance,
      hashin ? "interface transverse strength" : "interface strengths");
  row(o, "S12", "MPa", m.S12_MPa, t.S12_MPa, t.tolerance,
      hashin ? "interface in-plane shear strength" : "no (follows Y_T)");
  row(o, "X_C", "MPa", m.XC_MPa, t.XC_MPa, t.tolerance, "fibre compressive strength");
  o << "| Y_C | MPa | " << fixed(m.YC_MPa, 1) << " | - | - | - | no (measured only) |\n";
  if (!m.fracture_curves.empty()) {
    row(o, "G_Ic", "J/m^2", m.GIc_J_per_m2, t.GIc_J_per_m2, t.tolerance, "matrix and interface mode-I energies");
    row(o, "G_IIc", "J/m^2", m.GIIc_J_per_m2, t.GIIc_J_per_m2, t.tolerance, "matrix and interface mode-II energies");
  }
  o << "\nCurves: `longitudinal-tension.csv`, `transverse-tension.csv`, `in-plane-shear.csv`, "
       "`longitudinal-compression.csv`, `transverse-compression.csv`, `double-cantilever-beam.csv` and "
       "`end-notched-flexure.csv` (load, displacement, crack advance and the R-curve)"
#ifdef CHIPDEM_HAVE_RENDER
    << " and the `.png` plots beside them"
#endif
    << ".\n";
  if (history.empty()) return;
  o << "\n## Fit history\n\n| iteration | fibre E GPa | interface E GPa | interface width 1 | fibre tensile MPa | "
       "interface tensile MPa | interface Y_T MPa | interface S12 MPa | E1 | E2 | G12 | X_T | Y_T | S12 |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CalibrationStep& s : history) {
    const BondsSpec& b = s.bonds;
    const MaterialMeasures& q = s.measures;
    o << "| " << s.iteration << " | " << fixed(b.fibre.youngs_modulus_GPa, 1) << " | "
      << fixed(b.interface.youngs_modulus_GPa, 2) << " | " << fixed(b.interface.beam_width_ratio, 3) << " | "
      << fixed(b.fibre.tensile_strength_MPa, 0) << " | " << fixed(b.interface.tensile_strength_MPa, 1) << " | "
      << fixed(b.interface.transverse_strength_MPa, 1) << " | " << fixed(b.interface.in_plane_shear_strength_MPa, 1)
      << " | " << fixed(q.E1_GPa, 1) << " | " << fixed(q.E2_GPa, 2) << " | " << fixed(q.G12_GPa, 2) << " | "
      << fixed(q.XT_MPa, 0) << " | " << fixed(q.YT_MPa, 1) << " | " << fixed(q.S12_MPa, 1) << " |\n";
  }
}

}  // namespace chipdem::app
