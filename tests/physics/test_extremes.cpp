// Short cuts at the edges of the parameter space (issue 5, docs/accuracy.md "Stable region").
// Each case ends in the outcome the table below states:
// - sound: completed; finite forces; energy balance error under numerics.max_energy_balance_error;
//   no two discs not joined by an intact bond overlapping by more than
//   numerics.max_overlap_fraction; no disc escaping the domain (engine/integrator/domain.h): every
//   disc of the last frame is inside it, except those that left through its outflow boundary
//   (engine/integrator/outflow.h), which the run counts and books, each slower at its crossing than
//   the ejection-speed bound (twice the recoil speed of a bond broken at its strength, plus
//   twice the cutting speed; tests/physics/test_fibre_recoil.cpp checks the recoil speed);
//   whether a case ejects is chaotic, so the count may be zero;
// - stopped: a disc crossed faster than the bound, which bond release cannot explain: the run
//   stops there with a diagnostic naming the disc, its speed and the bound (status failed, its
//   output readable), as it does for an overlap or an energy error beyond their bounds. Results
//   are bit-identical for a build, so the case stops every time; an engine change that moves
//   this chaotic outcome must re-measure it (docs/accuracy.md);
// - refused: the scene is rejected before the run, naming the keys and why.
// Never a crash, never an unflagged result outside the bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/io/run_reader.h"
#include "engine/run/cutting_run.h"
#include "engine/cutting/cutting_setup.h"
#include "engine/integrator/domain.h"
#include "engine/scene/scene_error.h"
#include "engine/scene/scene_loader.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;

enum class Outcome { Sound, Stopped, Refused };

struct Extreme {
  const char* name;
  std::vector<std::string> overrides;
  Outcome outcome = Outcome::Sound;
  const char* reason = "";  // part of the refusal
};

std::ostream& operator<<(std::ostream& o, const Extreme& e) { return o << e.name; }

SceneSources sourcesFor(const Extreme& e) {
  SceneSources src;
  src.preset = "preview";
  src.overrides = {"cut.cut_length_mm=0.03"};
  src.overrides.insert(src.overrides.end(), e.overrides.begin(), e.overrides.end());
  return src;
}

RunOutcome runExtreme(const Extreme& e, const SceneSpec& scene) {
  const fs::path dir = fs::path(CHIPDEM_BINARY_DIR) / "test_output" / "extremes" / e.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  return runCut(scene, opt);
}

// The checks of a sound result.
void expectSound(const SceneSpec& scene, const RunOutcome& out) {
  const RunSummary& s = out.summary;
  EXPECT_EQ(s.status, RunStatus::Completed) << s.message;
  EXPECT_TRUE(std::isfinite(s.mean_F_c_N_per_mm) && std::isfinite(s.mean_F_t_N_per_mm));
  EXPECT_LT(s.energy_balance_error, scene.numerics.max_energy_balance_error);
  io::RunReader run(out.h5_path);
  for (double f : run.readForces().F_c_N_per_mm) EXPECT_TRUE(std::isfinite(f));
  const auto last = run.readFrame(run.frameCount() - 1);
  // Overlaps of discs not held by an intact bond, from the file.
  const auto bonds = run.readBonds();
  EXPECT_TRUE(bonds.has_value());
  if (!bonds) return;
  const auto& r = run.staticData().radius_m;
  // No disc outside the domain but those the outflow boundary took out (they rest where they
  // crossed), and the file says as much as the engine.
  const Domain domain = cuttingDomain(buildCuttingSetup(scene));
  std::vector<char> inside(r.size());
  long outside = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    inside[i] = domain.contains(last.position_m[i][0], last.position_m[i][1]);
    outside += !inside[i];
  }
  const auto written = run.readSummary();
  EXPECT_EQ(written->discs_outflow, s.discs_outflow);
  EXPECT_EQ(outside, s.discs_outflow);
  EXPECT_GT(written->outflow_speed_bound_m_per_s, 0);
  EXPECT_LE(written->fastest_outflow_m_per_s, written->outflow_speed_bound_m_per_s) << s.message;
  if (outside > 0) {
    EXPECT_EQ(s.message.rfind(std::to_string(outside) + " discs left through the outflow boundary", 0), 0u)
        << s.message;
    EXPECT_GT(written->outflow_energy_J_per_mm, 0);
  }
  std::vector<std::vector<int>> bonded(r.size());
  for (std::size_t k = 0; k < bonds->size(); ++k)
    if (std::isnan(bonds->broken_time_s[k])) bonded[bonds->i[k]].push_back(bonds->j[k]);
  double worst = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = i + 1; j < r.size(); ++j) {
      if (!inside[i] || !inside[j]) continue;  // out of the model
      if (std::find(bonded[i].begin(), bonded[i].end(), int(j)) != bonded[i].end()) continue;
      const double dist = std::hypot(last.position_m[j][0] - last.position_m[i][0],
                                     last.position_m[j][1] - last.position_m[i][1]);
      worst = std::max(worst, (r[i] + r[j] - dist) / std::min(r[i], r[j]));
    }
  EXPECT_LE(worst, scene.numerics.max_overlap_fraction);
}

class Extremes : public ::testing::TestWithParam<Extreme> {};

TEST_P(Extremes, SoundOrExplained) {
  const Extreme& e = GetParam();
  SceneSpec scene;
  try {
    scene = loadScene(sourcesFor(e));
  } catch (const SceneError& error) {
    ASSERT_EQ(e.outcome, Outcome::Refused) << "refused unexpectedly: " << error.what();
    EXPECT_NE(std::string(error.what()).find(e.reason), std::string::npos) << error.what();
    return;
  }
  ASSERT_NE(e.outcome, Outcome::Refused) << "accepted, expected a refusal naming: " << e.reason;
  const RunOutcome out = runExtreme(e, scene);
  if (e.outcome == Outcome::Stopped) {
    ASSERT_EQ(out.summary.status, RunStatus::Failed) << "expected a stop: " << out.summary.message;
    const bool ejected = out.summary.message.find("for ejection by brittle failure: numerical") != std::string::npos;
    const bool overlap = out.summary.message.find("exceeds numerics.max_overlap_fraction") != std::string::npos;
    EXPECT_TRUE(ejected || overlap) << out.summary.message;
    if (ejected) {
      EXPECT_GT(out.summary.fastest_outflow_m_per_s, out.summary.outflow_speed_bound_m_per_s);
    }
    io::RunReader run(out.h5_path);  // and the file it leaves reads back
    EXPECT_GE(run.frameCount(), 1);
    return;
  }
  expectSound(scene, out);
}

INSTANTIATE_TEST_SUITE_P(
    Edges, Extremes,
    ::testing::Values(
        // An edge as large as the depth of cut, and a cut one disc deep: discs squeezed under the
        // edge, within the ejection bound since the sections crush on their axial compression
        // only and crack faces are no stiffer than their bonds (they were thrown out faster
        // before).
        Extreme{"edge_radius_4d", {"tool.edge_radius_um=56", "cut.depth_of_cut_mm=0.06"}},
        Extreme{"depth_one_disc", {"cut.depth_of_cut_mm=0.014", "tool.edge_radius_um=5"}},
        // A disc freed ahead of the rake face is squeezed out between it and the chip at 860 m/s
        // with the presets' fracture energies (the same at half the time step; 226 m/s
        // at 7 um): above the fibre-recoil bound, so the run stops (docs/accuracy.md).
        Extreme{"rake_minus30", {"tool.rake_angle_deg=-30"}, Outcome::Stopped},
        // Eject discs by brittle failure (fibre recoil), within the bound (docs/accuracy.md).
        Extreme{"rake_plus45", {"tool.rake_angle_deg=45"}},
        Extreme{"clearance_30", {"tool.clearance_angle_deg=30"}},
        Extreme{"theta_89_9", {"specimen.fibre_orientation_deg=89.9"}},
        Extreme{"theta_90", {"specimen.fibre_orientation_deg=90"}},
        Extreme{"theta_90_1", {"specimen.fibre_orientation_deg=90.1"}},
        Extreme{"speed_0_1_mass_1e4", {"cut.cutting_speed_m_per_s=0.1", "numerics.mass_scaling_factor=1e4"}},
        // Eject one or two discs with the calibrated preset (share/materials); chaotic.
        Extreme{"clearance_2", {"tool.clearance_angle_deg=2"}},
        Extreme{"theta_179_9", {"specimen.fibre_orientation_deg=179.9"}},
        Extreme{"safety_just_below", {"numerics.time_step_safety_factor=0.95"}},
        // Nothing ejected when last measured.
        Extreme{"edge_radius_0", {"tool.edge_radius_um=0"}},
        Extreme{"depth_10x", {"cut.depth_of_cut_mm=0.5", "tool.rake_face_length_mm=1.0"}},
        Extreme{"theta_0", {"specimen.fibre_orientation_deg=0"}},
        Extreme{"theta_0_1", {"specimen.fibre_orientation_deg=0.1"}},
        Extreme{"speed_100", {"cut.cutting_speed_m_per_s=100"}},
        // The hertz normal law on the disc-disc and the tool's contacts (engine/laws/hertz_normal.h).
        Extreme{"hertz_normal_law", {"contacts.normal_law=hertz"}},
        // Fibre/matrix stiffness ratio 1000 (230 / 0.23 GPa) with the preset's failure strains:
        // the compressive strengths scaled by 0.23 / E of their type (matrix 4 GPa, interface
        // 11.42), the hashin-matrix Y_T and S12 (80.15, 90.24 MPa, the lamina's transverse
        // stress, carried by the interface) by 0.23 / 11.42.
        Extreme{"stiffness_ratio_1000",
                {"bonds.interface.youngs_modulus_GPa=0.23", "bonds.matrix.youngs_modulus_GPa=0.23",
                 "bonds.matrix.compressive_strength_MPa=14.375", "bonds.interface.compressive_strength_MPa=4.028",
                 "bonds.interface.transverse_strength_MPa=1.614", "bonds.interface.in_plane_shear_strength_MPa=1.817",
                 "bonds.matrix.transverse_strength_MPa=1.614", "bonds.matrix.in_plane_shear_strength_MPa=1.817"}},
        // Refused: ratio 1000 with the default strengths fails in compression only at 109 % strain.
        Extreme{"stiffness_ratio_1000_same_strengths",
                {"bonds.interface.youngs_modulus_GPa=0.23", "bonds.matrix.youngs_modulus_GPa=0.23"},
                Outcome::Refused, "bond reaches its compressive strength only at a strain of"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Extremes, TimeStepAboveTheStabilityLimitIsDetected) {
  // The Gershgorin bound is conservative; at twice it the scheme is unstable and the engine
  // must stop with a diagnostic instead of writing garbage.
  const Extreme e{"safety_above", {"numerics.time_step_safety_factor=2"}};
  const RunOutcome out = runExtreme(e, loadScene(sourcesFor(e)));
  EXPECT_EQ(out.summary.status, RunStatus::Failed);
  EXPECT_NE(out.summary.message.find("simulation stopped at step"), std::string::npos)
      << out.summary.message;
  io::RunReader run(out.h5_path);  // and the file it leaves reads back
  EXPECT_GE(run.frameCount(), 1);
}

}  // namespace
}  // namespace chipdem
