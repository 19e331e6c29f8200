#include "engine/calibration/calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/scene/number_format.h"

namespace chipdem {
namespace {


// A multiplicative update bounded to a factor 3 per iteration (robust far from the answer).
double scaled(double value, double ratio) { return value * std::clamp(ratio, 1.0 / 3, 3.0); }

}  // namespace

double PropertyTarget::error(double measured, double tolerance) const {
  const double lo = std::min(low, value * (1 - tolerance)), hi = std::max(high, value * (1 + tolerance));
  if (measured < lo) return (lo - measured) / value;
  if (measured > hi) return (measured - hi) / value;
  return 0;
}

double MaterialMeasures::worstError(const MaterialTargets& t) const {
  return std::max({t.E1_GPa.error(E1_GPa, t.tolerance), t.E2_GPa.error(E2_GPa, t.tolerance),
                   t.XT_MPa.error(XT_MPa, t.tolerance), t.YT_MPa.error(YT_MPa, t.tolerance),
                   t.S12_MPa.error(S12_MPa, t.tolerance)});
}

MaterialMeasures measureMaterial(const SceneSpec& scene, const VirtualTestOptions& options) {
  MaterialMeasures m;
  for (VirtualTestKind k : {VirtualTestKind::LongitudinalTension, VirtualTestKind::TransverseTension,
                            VirtualTestKind::InPlaneShear})
    m.curves.push_back(runVirtualTest(scene, k, options));
  m.E1_GPa = m.curves[0].modulus_GPa;
  m.XT_MPa = m.curves[0].strength_MPa;
  m.E2_GPa = m.curves[1].modulus_GPa;
  m.YT_MPa = m.curves[1].strength_MPa;
  m.G12_GPa = m.curves[2].modulus_GPa;
  m.S12_MPa = m.curves[2].strength_MPa;
  return m;
}

CalibrationResult calibrateMaterial(const SceneSpec& start, const MaterialTargets& t,
                                    const VirtualTestOptions& options, int max_iterations,
                                    const std::function<void(const CalibrationStep&)>& log) {
  CalibrationResult r;
  r.scene = start;
  for (int it = 0; it <= max_iterations; ++it) {
    const MaterialMeasures m = measureMaterial(r.scene, options);
    r.history.push_back({it, r.scene.bonds, m});
    if (log) log(r.history.back());
    r.measures = m;
    if (m.worstError(t) <= 0) {
      r.converged = true;
      break;
    }
    if (it == max_iterations) break;
    BondsSpec& b = r.scene.bonds;
    const double fibre_strength = t.XT_MPa.value / m.XT_MPa;
    const double interface_strength = t.YT_MPa.value / m.YT_MPa;
    b.fibre.youngs_modulus_GPa = scaled(b.fibre.youngs_modulus_GPa, t.E1_GPa.value / m.E1_GPa);
    b.fibre.tensile_strength_MPa = scaled(b.fibre.tensile_strength_MPa, fibre_strength);
    b.fibre.shear_strength_MPa = scaled(b.fibre.shear_strength_MPa, fibre_strength);
    b.interface.youngs_modulus_GPa = scaled(b.interface.youngs_modulus_GPa, t.E2_GPa.value / m.E2_GPa);
    b.interface.tensile_strength_MPa = scaled(b.interface.tensile_strength_MPa, interface_strength);
    b.interface.shear_strength_MPa = scaled(b.interface.shear_strength_MPa, interface_strength);
    // In-plane shear fails by the interface beams' bending, whose stress per unit rotation
    // grows with the beam width: when S12 falls outside its range relative to YT, narrow
    // (S12 too low) or widen (too high) the interface beams.
    if (t.S12_MPa.error(m.S12_MPa * interface_strength, t.tolerance) > 0) {
      const double want = std::clamp(m.S12_MPa * interface_strength, t.S12_MPa.low, t.S12_MPa.high);
      const double ratio = want / (m.S12_MPa * interface_strength);
      b.interface.beam_width_ratio =
          std::clamp(b.interface.beam_width_ratio / std::clamp(ratio, 0.7, 1.4), 0.05, 2.0);
    }
  }
  return r;
}

std::string materialPresetToml(const SceneSpec& s, const MaterialMeasures& m, const MaterialTargets& t) {
  std::ostringstream o;
  auto v = [](double x) { return formatShortest(x); };
  o << "# Calibrated by `chipdem calibrate` at disc diameter " << v(s.specimen.disc_diameter_um)
    << " um.\n# Virtual tests: E1 = " << v(m.E1_GPa) << " GPa (target " << v(t.E1_GPa.value)
    << "), E2 = " << v(m.E2_GPa) << " GPa (" << v(t.E2_GPa.low) << "-" << v(t.E2_GPa.high)
    << "), G12 = " << v(m.G12_GPa) << " GPa, X_T = " << v(m.XT_MPa) << " MPa ("
    << v(t.XT_MPa.value) << "), Y_T = " << v(m.YT_MPa) << " MPa (" << v(t.YT_MPa.value)
    << "), S12 = " << v(m.S12_MPa) << " MPa (" << v(t.S12_MPa.low) << "-" << v(t.S12_MPa.high) << ").\n";
  auto section = [&](const char* name, const BondTypeSpec& b) {
    o << "\n[bonds." << name << "]\nyoungs_modulus_GPa = " << v(b.youngs_modulus_GPa)
      << "\nbeam_width_ratio = " << v(b.beam_width_ratio) << "\ntensile_strength_MPa = "
      << v(b.tensile_strength_MPa) << "\nshear_strength_MPa = " << v(b.shear_strength_MPa) << "\n";
  };
  o << "\n[specimen]\ndisc_diameter_um = " << v(s.specimen.disc_diameter_um) << "\n";
  section("fibre", s.bonds.fibre);
  section("matrix", s.bonds.matrix);
  section("interface", s.bonds.interface);
  return o.str();
}

}  // namespace chipdem
