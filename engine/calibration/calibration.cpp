#include "engine/calibration/calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/scene/number_format.h"

namespace chipdem {
namespace {

double relative(double measured, double target) { return std::abs(measured - target) / target; }

// A multiplicative update bounded to a factor 3 per iteration (robust far from the answer).
double scaled(double value, double ratio) { return value * std::clamp(ratio, 1.0 / 3, 3.0); }

}  // namespace

double MaterialMeasures::worstError(const MaterialTargets& t) const {
  return std::max({relative(E1_GPa, t.E1_GPa), relative(E2_GPa, t.E2_GPa),
                   relative(XT_MPa, t.XT_MPa), relative(YT_MPa, t.YT_MPa),
                   relative(S12_MPa, t.S12_MPa)});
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
    if (m.worstError(t) <= t.tolerance) {
      r.converged = true;
      break;
    }
    if (it == max_iterations) break;
    BondsSpec& b = r.scene.bonds;
    b.fibre.youngs_modulus_GPa = scaled(b.fibre.youngs_modulus_GPa, t.E1_GPa / m.E1_GPa);
    b.fibre.tensile_strength_MPa = scaled(b.fibre.tensile_strength_MPa, t.XT_MPa / m.XT_MPa);
    b.fibre.shear_strength_MPa = scaled(b.fibre.shear_strength_MPa, t.XT_MPa / m.XT_MPa);
    b.interface.youngs_modulus_GPa = scaled(b.interface.youngs_modulus_GPa, t.E2_GPa / m.E2_GPa);
    b.interface.tensile_strength_MPa = scaled(b.interface.tensile_strength_MPa, t.YT_MPa / m.YT_MPa);
    // Shear fails by beam bending, whose stress per unit rotation grows with the beam width:
    // narrower beams raise S12 relative to YT.
    const double shear_vs_tension = (m.S12_MPa / m.YT_MPa) / (t.S12_MPa / t.YT_MPa);
    b.interface.beam_width_ratio =
        std::clamp(b.interface.beam_width_ratio * std::clamp(shear_vs_tension, 0.5, 2.0), 0.05, 2.0);
    b.interface.shear_strength_MPa = scaled(b.interface.shear_strength_MPa, t.S12_MPa / m.S12_MPa);
  }
  return r;
}

std::string materialPresetToml(const SceneSpec& s, const MaterialMeasures& m, const MaterialTargets& t) {
  std::ostringstream o;
  auto v = [](double x) { return formatShortest(x); };
  o << "# Calibrated by `chipdem calibrate` at disc diameter " << v(s.specimen.disc_diameter_um)
    << " um.\n# Virtual tests: E1 = " << v(m.E1_GPa) << " GPa (target " << v(t.E1_GPa) << "), E2 = "
    << v(m.E2_GPa) << " GPa (" << v(t.E2_GPa) << "), G12 = " << v(m.G12_GPa) << " GPa, X_T = "
    << v(m.XT_MPa) << " MPa (" << v(t.XT_MPa) << "), Y_T = " << v(m.YT_MPa) << " MPa ("
    << v(t.YT_MPa) << "), S12 = " << v(m.S12_MPa) << " MPa (" << v(t.S12_MPa) << ").\n";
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
