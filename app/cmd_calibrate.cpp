// `chipdem calibrate [--resolution-um D] --out DIR`: fits the bonds to the target lamina with
// virtual material tests and writes a material preset, the curves and a report.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "engine/calibration/calibration.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/number_format.h"

namespace chipdem::app {
namespace {

struct CalibrateArgs {
  std::string scene_file, out_dir;
  std::vector<std::string> sets;
  double resolution_um = 0;
  int iterations = 12;
  bool measure_only = false;
};

void printMeasures(std::ostream& o, const MaterialMeasures& m) {
  o << std::setprecision(4) << "E1 " << m.E1_GPa << " GPa, E2 " << m.E2_GPa << " GPa, G12 "
    << m.G12_GPa << " GPa, X_T " << m.XT_MPa << " MPa, Y_T " << m.YT_MPa << " MPa, S12 "
    << m.S12_MPa << " MPa";
}

void writeCurves(const std::string& dir, const MaterialMeasures& m) {
  for (const StressStrainCurve& c : m.curves) {
    std::ofstream f(std::filesystem::path(dir) / (std::string(virtualTestName(c.kind)) + ".csv"));
    f << "strain,stress_MPa\n";
    for (std::size_t k = 0; k < c.strain.size(); ++k) f << c.strain[k] << "," << c.stress_MPa[k] << "\n";
  }
}

int calibrateCommand(const CalibrateArgs& a) {
  SceneSources src;
  if (!a.scene_file.empty()) src.scene_file = a.scene_file;
  src.overrides = a.sets;
  if (a.resolution_um > 0) src.overrides.push_back("specimen.disc_diameter_um=" + formatShortest(a.resolution_um));
  SceneSpec scene;
  try {
    scene = loadScene(src);
  } catch (const SceneError& e) {
    std::cerr << "chipdem calibrate: " << e.what() << "\n";
    return kExitBadInput;
  }
  const MaterialTargets targets;
  const VirtualTestOptions options;
  if (a.measure_only) {
    const MaterialMeasures m = measureMaterial(scene, options);
    printMeasures(std::cout, m);
    std::cout << "\n";
    if (!a.out_dir.empty()) {
      std::filesystem::create_directories(a.out_dir);
      writeCurves(a.out_dir, m);
    }
    return kExitOk;
  }
  if (a.out_dir.empty()) {
    std::cerr << "chipdem calibrate: --out DIR is required\n";
    return kExitBadInput;
  }
  std::filesystem::create_directories(a.out_dir);
  const CalibrationResult r = calibrateMaterial(scene, targets, options, a.iterations, [](const CalibrationStep& s) {
    std::cout << "iteration " << s.iteration << ": ";
    printMeasures(std::cout, s.measures);
    std::cout << std::endl;
  });
  const std::string name = "t300-epoxy-d" + formatShortest(scene.specimen.disc_diameter_um) + "um.toml";
  std::ofstream(std::filesystem::path(a.out_dir) / name) << materialPresetToml(r.scene, r.measures, targets);
  writeCurves(a.out_dir, r.measures);
  std::cout << (r.converged ? "converged" : "NOT converged") << " within " << targets.tolerance * 100
            << " %: wrote " << (std::filesystem::path(a.out_dir) / name).string() << "\n";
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
  c->add_option("--out,-o", a->out_dir, "Output folder: preset, curves");
  c->add_option("--iterations", a->iterations, "Most fit iterations")->check(CLI::PositiveNumber);
  c->add_flag("--measure-only", a->measure_only, "Only run the virtual tests on the scene's material and print them");
  return [a] { return calibrateCommand(*a); };
}

}  // namespace chipdem::app
