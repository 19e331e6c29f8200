// `chipdem calibrate [--resolution-um D] --out DIR`: fits the bonds to the target lamina with
// virtual material tests and writes a material preset, the curves and a report.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "app/calibration_report.h"
#include "app/commands.h"
#include "cli/exit_codes.h"
#include "app/output_folder.h"
#include "engine/calibration/calibration.h"
#include "engine/scene/number_format.h"
#include "engine/scene/material_presets.h"
#include "engine/scene/scene_loader.h"

namespace chipdem::app {
namespace {

struct CalibrateArgs {
  std::string scene_file, out_dir;
  std::vector<std::string> sets;
  double resolution_um = 0;
  int iterations = 12;
  double fit_tolerance = 0.02;
  bool measure_only = false;
  VirtualTestOptions options;
  FractureTestOptions fracture;
  int fracture_rounds = 3;
  bool skip_fracture = false;
};

void printMeasures(std::ostream& o, const MaterialMeasures& m) {
  o << std::setprecision(4) << "E1 " << m.E1_GPa << " GPa, E2 " << m.E2_GPa << " GPa, G12 "
    << m.G12_GPa << " GPa, X_T " << m.XT_MPa << " MPa, Y_T " << m.YT_MPa << " MPa, S12 "
    << m.S12_MPa << " MPa, X_C " << m.XC_MPa << " MPa, Y_C " << m.YC_MPa << " MPa, G_Ic " << m.GIc_J_per_m2
    << " J/m^2, G_IIc " << m.GIIc_J_per_m2 << " J/m^2";
}

void printCurves(std::ostream& o, const MaterialMeasures& m) {
  for (const StressStrainCurve& c : m.curves)
    o << "  " << virtualTestName(c.kind) << ": modulus " << c.modulus_GPa << " GPa, strength "
      << c.strength_MPa << " MPa at strain " << c.strain_at_peak << (c.failed ? "" : " (no load drop)")
      << "; broken fibre/matrix/interface " << c.broken_by_type[0] << "/" << c.broken_by_type[1] << "/"
      << c.broken_by_type[2] << "; " << c.particles << " discs, " << c.steps << " steps\n";
  for (const FractureCurve& c : m.fracture_curves)
    o << "  " << fractureTestName(c.kind) << ": G " << c.G_J_per_m2 << " J/m^2, peak load "
      << c.peak_load_N_per_mm << " N/mm, crack advance "
      << (c.crack_advance_um.empty() ? 0.0 : c.crack_advance_um.back()) << " um"
      << (c.propagated ? "" : " (did not propagate)") << "; " << c.bonds_broken << " bonds broken; "
      << c.particles << " discs, " << c.steps << " steps\n";
}

ExitCode calibrateCommand(const CalibrateArgs& a) {
  SceneSources src;
  if (!a.scene_file.empty()) src.scene_file = a.scene_file;
  src.overrides = a.sets;
  if (a.resolution_um > 0) src.overrides.push_back("specimen.disc_diameter_um=" + formatShortest(a.resolution_um));
  SceneSpec scene;
  try {
    scene = loadScene(src);
  } catch (const SceneError& first) {
    // A resolution without a material preset yet is what calibrating is for: start from the
    // scene's [bonds] keys as they stand.
    src.overrides.push_back("material=none");
    try {
      scene = loadScene(src);
      std::cout << "no material preset at this resolution: starting from the [bonds] keys\n";
    } catch (const SceneError&) {
      std::cerr << "chipdem calibrate: " << first.what() << "\n";
      return kExitBadInput;
    }
  }
  if (!a.out_dir.empty()) {
    if (ExitCode rc = prepareOutputFolder("calibrate", a.out_dir); rc != kExitOk) return rc;
  }
  const MaterialTargets targets;
  if (a.measure_only) {
    MaterialMeasures m = measureMaterial(scene, a.options);
    if (!a.skip_fracture) measureFracture(scene, a.fracture, m);
    printMeasures(std::cout, m);
    std::cout << "\n";
    printCurves(std::cout, m);
    if (!a.out_dir.empty()) {
      writeCalibrationReport(a.out_dir, scene, m, targets, {});
      std::ofstream(std::filesystem::path(a.out_dir) / "report.json")
          << calibrationReportJson(scene, m, targets, m.worstError(targets) == 0);
    }
    return kExitOk;
  }
  if (a.out_dir.empty()) {
    std::cerr << "chipdem calibrate: --out DIR is required\n";
    return kExitBadInput;
  }
  const auto log = [](const CalibrationStep& s) {
    std::cout << "iteration " << s.iteration << ": ";
    printMeasures(std::cout, s.measures);
    std::cout << std::endl;
  };
  CalibrationResult r = calibrateMaterial(scene, targets, a.options, a.iterations, a.fit_tolerance, log);
  calibrateFracture(r, targets, a.options, a.fracture, a.iterations, a.fracture_rounds, a.fit_tolerance, log);
  std::cout << "fracture tests: ";
  printMeasures(std::cout, r.measures);
  std::cout << "\n";
  printCurves(std::cout, r.measures);
  const std::string name = materialPresetFileName("t300-epoxy", scene.specimen.disc_diameter_um);
  const int iterations = static_cast<int>(r.history.size()) - 1;
  std::ofstream(std::filesystem::path(a.out_dir) / name) << materialPresetToml(r.scene, r.measures, targets, iterations);
  writeCalibrationReport(a.out_dir, r.scene, r.measures, targets, r.history);
  std::ofstream(std::filesystem::path(a.out_dir) / "report.json")
      << calibrationReportJson(r.scene, r.measures, targets, r.converged);
  std::cout << (r.converged ? "converged" : "NOT converged") << " in " << iterations << " iterations ("
            << r.measurements << " test triples): wrote " << (std::filesystem::path(a.out_dir) / name).string()
            << " and report.md\n";
  return r.converged ? kExitOk : kExitSimulationFailed;
}

}  // namespace

CommandAction registerCalibrateCommand(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* c = app.add_subcommand("calibrate", "Fit the bond parameters to T300/epoxy with virtual material tests");
  c->add_option("scene", a->scene_file, "Scene whose material starts the fit (default: the embedded scene)")
      ->check(CLI::ExistingFile);
  c->add_option("--resolution-um", a->resolution_um, "Disc diameter to calibrate at, um")->check(CLI::PositiveNumber);
  c->add_option("--set", a->sets, "Override a scene key: key=value (repeatable)");
  c->add_option("--out,-o", a->out_dir, "Output folder: preset, curves, report.md, plots");
  c->add_option("--iterations", a->iterations, "Most fit iterations")->check(CLI::PositiveNumber);
  c->add_option("--fit-tolerance", a->fit_tolerance, "Fit until every fitted property is this close, relative")
      ->check(CLI::Range(1e-4, 0.5));
  c->add_option("--strain-per-transit", a->options.strain_per_transit,
                "Virtual test loading rate: strain per elastic wave transit of the gauge, 1")
      ->check(CLI::PositiveNumber);
  c->add_option("--specimen-discs", a->options.discs_along, "Virtual specimen length along the load, disc diameters")
      ->check(CLI::Range(8, 400));
  c->add_option("--specimen-discs-across", a->options.discs_across, "Virtual specimen height, disc diameters")
      ->check(CLI::Range(8, 400));
  c->add_option("--test-damping-ratio", a->options.lowest_mode_damping_ratio,
                "Virtual test damping, ratio of critical for the specimen's lowest mode, 1")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--drop-fraction", a->options.drop_fraction,
                "Virtual test: a stress fall below (1 - this) of the peak ends the test, 1")
      ->check(CLI::Range(0.0, 1.0));
  c->add_flag("--measure-only", a->measure_only, "Only run the virtual tests on the scene's material and print them");
  c->add_flag("--no-fracture-tests", a->skip_fracture, "With --measure-only: the strength tests alone (no DCB, ENF)");
  c->add_option("--fracture-rounds", a->fracture_rounds,
                "Most rounds of the fracture-energy fit (DCB, ENF), each followed by the strength fit")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--fracture-specimen-discs", a->fracture.discs_along, "Fracture specimen length, disc diameters")
      ->check(CLI::Range(20, 2000));
  c->add_option("--fracture-arm-discs", a->fracture.arm_discs, "Fracture specimen arm height, disc diameters")
      ->check(CLI::Range(2, 200));
  return [a] { return calibrateCommand(*a); };
}

}  // namespace chipdem::app
