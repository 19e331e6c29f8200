#include "engine/calibration/calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/scene/number_format.h"

namespace chipdem {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

bool fitsS12(const BondsSpec& b) { return b.interface.failure_rule == "hashin-matrix"; }

// Log of the fitted parameters, in the order of the properties they are paired with.
Vector logParameters(const BondsSpec& b) {
  Vector x(fittedParameterCount(b));
  x[0] = std::log(b.fibre.youngs_modulus_GPa);
  x[1] = std::log(b.interface.youngs_modulus_GPa);
  x[2] = std::log(b.interface.beam_width_ratio);
  x[3] = std::log(b.fibre.tensile_strength_MPa);
  x[4] = std::log(b.fibre.compressive_strength_MPa);
  if (fitsS12(b)) {
    x[5] = std::log(b.interface.transverse_strength_MPa);
    x[6] = std::log(b.interface.in_plane_shear_strength_MPa);
  } else {
    x[5] = std::log(b.interface.tensile_strength_MPa);
  }
  return x;
}

// 4 significant digits: the preset files stay readable, far below the fit's tolerance.
double round4(double v) {
  const double scale = std::pow(10.0, 3 - std::floor(std::log10(v)));
  return std::round(v * scale) / scale;
}

// Writes x into the bonds (4 significant digits); the shear strengths keep their ratio to the
// tensile strengths of `start`. The matrix and interface compressive strengths stay (no lamina
// test reads them alone: Y_C is measured, not fitted). The beam width stays inside the scene
// schema's range (0, 2].
BondsSpec withParameters(const BondsSpec& start, const Vector& x) {
  BondsSpec b = start;
  b.fibre.youngs_modulus_GPa = round4(std::exp(x[0]));
  b.interface.youngs_modulus_GPa = round4(std::exp(x[1]));
  b.interface.beam_width_ratio = round4(std::min(2.0, std::exp(x[2])));
  b.fibre.tensile_strength_MPa = round4(std::exp(x[3]));
  b.fibre.shear_strength_MPa =
      round4(start.fibre.shear_strength_MPa / start.fibre.tensile_strength_MPa * std::exp(x[3]));
  b.fibre.compressive_strength_MPa = round4(std::exp(x[4]));
  if (fitsS12(start)) {
    b.interface.transverse_strength_MPa = round4(std::exp(x[5]));
    b.interface.in_plane_shear_strength_MPa = round4(std::exp(x[6]));
    // Matrix bonds on the same rule fail on the same lamina stress: the same Y_T and S12.
    if (start.matrix.failure_rule == "hashin-matrix") {
      b.matrix.transverse_strength_MPa = b.interface.transverse_strength_MPa;
      b.matrix.in_plane_shear_strength_MPa = b.interface.in_plane_shear_strength_MPa;
    }
    return b;
  }
  b.interface.tensile_strength_MPa = round4(std::exp(x[5]));
  b.interface.shear_strength_MPa =
      round4(start.interface.shear_strength_MPa / start.interface.tensile_strength_MPa * std::exp(x[5]));
  return b;
}

// log(measured / target) of the fitted properties.
Vector residual(const MaterialMeasures& m, const MaterialTargets& t, int parameters) {
  auto r = [](double measured, const PropertyTarget& p) { return std::log(std::max(measured, 1e-12) / p.value); };
  Vector f(parameters);
  f[0] = r(m.E1_GPa, t.E1_GPa);
  f[1] = r(m.E2_GPa, t.E2_GPa);
  f[2] = r(m.G12_GPa, t.G12_GPa);
  f[3] = r(m.XT_MPa, t.XT_MPa);
  f[4] = r(m.XC_MPa, t.XC_MPa);
  f[5] = r(m.YT_MPa, t.YT_MPa);
  if (parameters > 6) f[6] = r(m.S12_MPa, t.S12_MPa);
  return f;
}

// A step of at most a factor 2 on any parameter: the log-linear model is trusted that far.
Vector bounded(const Vector& step) {
  const double largest = step.cwiseAbs().maxCoeff();
  const double limit = std::log(2.0);
  return largest > limit ? Vector(step * (limit / largest)) : step;
}

}  // namespace

int fittedParameterCount(const BondsSpec& b) { return fitsS12(b) ? 7 : 6; }

double PropertyTarget::error(double measured, double tolerance) const {
  const double lo = std::min(low, value * (1 - tolerance)), hi = std::max(high, value * (1 + tolerance));
  if (measured < lo) return (lo - measured) / value;
  if (measured > hi) return (measured - hi) / value;
  return 0;
}

double MaterialMeasures::worstError(const MaterialTargets& t) const {
  return std::max({t.E1_GPa.error(E1_GPa, t.tolerance), t.E2_GPa.error(E2_GPa, t.tolerance),
                   t.G12_GPa.error(G12_GPa, t.tolerance), t.XT_MPa.error(XT_MPa, t.tolerance),
                   t.YT_MPa.error(YT_MPa, t.tolerance), t.S12_MPa.error(S12_MPa, t.tolerance),
                   t.XC_MPa.error(XC_MPa, t.tolerance),
                   fracture_curves.empty() ? 0.0 : t.GIc_J_per_m2.error(GIc_J_per_m2, t.tolerance),
                   fracture_curves.empty() ? 0.0 : t.GIIc_J_per_m2.error(GIIc_J_per_m2, t.tolerance)});
}

MaterialMeasures measureMaterial(const SceneSpec& scene, const VirtualTestOptions& options) {
  MaterialMeasures m;
  for (VirtualTestKind k : {VirtualTestKind::LongitudinalTension, VirtualTestKind::TransverseTension,
                            VirtualTestKind::InPlaneShear, VirtualTestKind::LongitudinalCompression,
                            VirtualTestKind::TransverseCompression})
    m.curves.push_back(runVirtualTest(scene, k, options));
  m.E1_GPa = m.curves[0].modulus_GPa;
  m.XT_MPa = m.curves[0].strength_MPa;
  m.E2_GPa = m.curves[1].modulus_GPa;
  m.YT_MPa = m.curves[1].strength_MPa;
  m.G12_GPa = m.curves[2].modulus_GPa;
  m.S12_MPa = m.curves[2].strength_MPa;
  m.XC_MPa = m.curves[3].strength_MPa;
  m.YC_MPa = m.curves[4].strength_MPa;
  return m;
}

void measureFracture(const SceneSpec& scene, const FractureTestOptions& options, MaterialMeasures& m) {
  m.fracture_curves.clear();
  for (FractureTestKind k : {FractureTestKind::DoubleCantileverBeam, FractureTestKind::EndNotchedFlexure})
    m.fracture_curves.push_back(runFractureTest(scene, k, options));
  m.GIc_J_per_m2 = m.fracture_curves[0].G_J_per_m2;
  m.GIIc_J_per_m2 = m.fracture_curves[1].G_J_per_m2;
}

CalibrationResult calibrateMaterial(const SceneSpec& start, const MaterialTargets& t,
                                    const VirtualTestOptions& options, int max_iterations,
                                    double fit_tolerance,
                                    const std::function<void(const CalibrationStep&)>& log) {
  CalibrationResult r;
  r.scene = start;
  const BondsSpec& base = start.bonds;
  auto evaluate = [&](const Vector& x) {
    SceneSpec s = start;
    s.bonds = withParameters(base, x);
    ++r.measurements;
    return measureMaterial(s, options);
  };
  const int n = fittedParameterCount(base);
  Vector x = logParameters(base);
  MaterialMeasures m = evaluate(x);
  Vector f = residual(m, t, n);
  // Jacobian by forward differences of 10 % in each parameter.
  Matrix J(n, n);
  const double h = std::log(1.1);
  for (int it = 0;; ++it) {
    r.scene.bonds = withParameters(base, x);
    r.measures = m;
    r.history.push_back({it, r.scene.bonds, m});
    if (log) log(r.history.back());
    if (f.cwiseAbs().maxCoeff() <= std::log1p(fit_tolerance)) {
      r.converged = true;
      break;
    }
    if (it == max_iterations) break;
    if (it == 0)
      for (int k = 0; k < n; ++k) {
        Vector probe = x;
        probe[k] += h;
        J.col(k) = (residual(evaluate(probe), t, n) - f) / h;
      }
    const Vector step = bounded(J.colPivHouseholderQr().solve(-f));
    const Vector x_next = x + step;
    const MaterialMeasures m_next = evaluate(x_next);
    const Vector f_next = residual(m_next, t, n);
    // Broyden's update: the secant condition J step = f_next - f along the step taken.
    J += ((f_next - f) - J * step) * step.transpose() / step.squaredNorm();
    x = x_next;
    f = f_next;
    m = m_next;
  }
  return r;
}

void calibrateFracture(CalibrationResult& r, const MaterialTargets& t, const VirtualTestOptions& options,
                       const FractureTestOptions& fracture, int max_iterations, int max_rounds, double fit_tolerance,
                       const std::function<void(const CalibrationStep&)>& log) {
  const auto onTarget = [&](double measured, const PropertyTarget& p) { return p.error(measured, t.tolerance) == 0; };
  for (int round = 0;; ++round) {
    measureFracture(r.scene, fracture, r.measures);
    const MaterialMeasures& m = r.measures;
    const bool met = onTarget(m.GIc_J_per_m2, t.GIc_J_per_m2) && onTarget(m.GIIc_J_per_m2, t.GIIc_J_per_m2);
    if ((met && r.converged) || round == max_rounds || m.GIc_J_per_m2 <= 0 || m.GIIc_J_per_m2 <= 0) {
      r.converged = r.converged && met;
      return;
    }
    SceneSpec next = r.scene;
    const double scale_I = t.GIc_J_per_m2.value / m.GIc_J_per_m2, scale_II = t.GIIc_J_per_m2.value / m.GIIc_J_per_m2;
    for (BondTypeSpec* b : {&next.bonds.matrix, &next.bonds.interface}) {
      b->fracture_energy_mode_I_J_per_m2 = round4(b->fracture_energy_mode_I_J_per_m2 * scale_I);
      b->fracture_energy_mode_II_J_per_m2 = round4(b->fracture_energy_mode_II_J_per_m2 * scale_II);
    }
    const std::vector<CalibrationStep> before = r.history;
    const int measurements = r.measurements;
    r = calibrateMaterial(next, t, options, max_iterations, fit_tolerance, log);
    r.history.insert(r.history.begin(), before.begin(), before.end());
    r.measurements += measurements;
  }
}

std::string calibrationReportJson(const SceneSpec& scene, const MaterialMeasures& m, const MaterialTargets& t,
                                  bool converged) {
  std::ostringstream o;
  auto v = [](double x) { return std::isfinite(x) ? formatShortest(x) : std::string("null"); };
  bool first = true;
  auto property = [&](const char* name, double measured, const PropertyTarget* p, const char* unit) {
    o << (first ? "" : ",\n") << "    \"" << name << "\": {\"measured\": " << v(measured);
    if (p) {
      const double lo = std::min(p->low, p->value * (1 - t.tolerance)), hi = std::max(p->high, p->value * (1 + t.tolerance));
      o << ", \"target_min\": " << v(lo) << ", \"target_max\": " << v(hi)
        << ", \"on_target\": " << (p->error(measured, t.tolerance) == 0 ? "true" : "false");
    } else {
      o << ", \"target_min\": null, \"target_max\": null";
    }
    o << ", \"unit\": \"" << unit << "\"}";
    first = false;
  };
  o << "{\n  \"disc_diameter_um\": " << v(scene.specimen.disc_diameter_um) << ",\n  \"converged\": "
    << (converged ? "true" : "false") << ",\n  \"properties\": {\n";
  property("E1_GPa", m.E1_GPa, &t.E1_GPa, "GPa");
  property("E2_GPa", m.E2_GPa, &t.E2_GPa, "GPa");
  property("G12_GPa", m.G12_GPa, &t.G12_GPa, "GPa");
  property("X_T_MPa", m.XT_MPa, &t.XT_MPa, "MPa");
  property("Y_T_MPa", m.YT_MPa, &t.YT_MPa, "MPa");
  property("S12_MPa", m.S12_MPa, &t.S12_MPa, "MPa");
  property("X_C_MPa", m.XC_MPa, &t.XC_MPa, "MPa");
  property("Y_C_MPa", m.YC_MPa, nullptr, "MPa");
  if (!m.fracture_curves.empty()) {
    property("G_Ic_J_per_m2", m.GIc_J_per_m2, &t.GIc_J_per_m2, "J/m^2");
    property("G_IIc_J_per_m2", m.GIIc_J_per_m2, &t.GIIc_J_per_m2, "J/m^2");
  }
  o << "\n  }\n}\n";
  return o.str();
}

std::string materialPresetToml(const SceneSpec& s, const MaterialMeasures& m, const MaterialTargets& t,
                               int iterations) {
  std::ostringstream o;
  auto v = [](double x) { return formatShortest(x); };
  auto p = [](double x) {  // 4 significant digits for the header
    std::ostringstream q;
    q.precision(4);
    q << x;
    return q.str();
  };
  o << "# T300/epoxy bond parameters for disc diameter " << v(s.specimen.disc_diameter_um)
    << " um, fitted by `chipdem calibrate --resolution-um " << v(s.specimen.disc_diameter_um)
    << "` in " << iterations << " iterations (docs/calibration.md).\n"
    << "# Measured by the virtual tests on this preset (target in brackets):\n"
    << "#   E1  = " << p(m.E1_GPa) << " GPa (" << v(t.E1_GPa.value) << ")\n"
    << "#   E2  = " << p(m.E2_GPa) << " GPa (" << v(t.E2_GPa.low) << "-" << v(t.E2_GPa.high) << ")\n"
    << "#   G12 = " << p(m.G12_GPa) << " GPa (" << v(t.G12_GPa.low) << "-" << v(t.G12_GPa.high) << ")\n"
    << "#   X_T = " << p(m.XT_MPa) << " MPa (" << v(t.XT_MPa.value) << ")\n"
    << "#   Y_T = " << p(m.YT_MPa) << " MPa (" << v(t.YT_MPa.value) << ")\n"
    << "#   S12 = " << p(m.S12_MPa) << " MPa (" << v(t.S12_MPa.low) << "-" << v(t.S12_MPa.high)
    << (fitsS12(s.bonds) ? ")\n" : "; not fitted: with bond-stress interface bonds S12 / Y_T is about 0.6)\n")
    << "#   X_C = " << p(m.XC_MPa) << " MPa (" << v(t.XC_MPa.value) << ")\n"
    << "#   Y_C = " << p(m.YC_MPa) << " MPa (measured, no target)\n"
    << "#   G_Ic  = " << p(m.GIc_J_per_m2) << " J/m^2 (" << v(t.GIc_J_per_m2.low) << "-" << v(t.GIc_J_per_m2.high) << ")\n"
    << "#   G_IIc = " << p(m.GIIc_J_per_m2) << " J/m^2 (" << v(t.GIIc_J_per_m2.low) << "-" << v(t.GIIc_J_per_m2.high) << ")\n";
  auto section = [&](const char* name, const BondTypeSpec& b) {
    o << "\n[bonds." << name << "]\nyoungs_modulus_GPa = " << v(b.youngs_modulus_GPa)
      << "\nbeam_width_ratio = " << v(b.beam_width_ratio) << "\ntensile_strength_MPa = "
      << v(b.tensile_strength_MPa) << "\nshear_strength_MPa = " << v(b.shear_strength_MPa)
      << "\ncompressive_strength_MPa = " << v(b.compressive_strength_MPa)
      << "\nfailure_rule = \"" << b.failure_rule << "\"\ntransverse_strength_MPa = "
      << v(b.transverse_strength_MPa) << "\nin_plane_shear_strength_MPa = " << v(b.in_plane_shear_strength_MPa)
      << "\nfracture_energy_mode_I_J_per_m2 = " << v(b.fracture_energy_mode_I_J_per_m2)
      << "\nfracture_energy_mode_II_J_per_m2 = " << v(b.fracture_energy_mode_II_J_per_m2)
      << "\nmixed_mode_exponent = " << v(b.mixed_mode_exponent)
      << "\ncrushing_fracture_energy_J_per_m2 = " << v(b.crushing_fracture_energy_J_per_m2) << "\n";
  };
  section("fibre", s.bonds.fibre);
  section("matrix", s.bonds.matrix);
  section("interface", s.bonds.interface);
  return o.str();
}

}  // namespace chipdem
