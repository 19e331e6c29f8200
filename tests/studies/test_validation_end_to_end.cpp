// `chipdem validate` end to end on the preview preset with a short cut (the real set's six
// cases, case processes of the real executable): the verdict and the exit agree, the report has
// every case and criterion with keys in units, each measure equals what the test computes from
// the case's run.h5 itself, and running again (resume) gives the same report byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/io/run_reader.h"
#include "studies/validation_runner.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

namespace fs = std::filesystem;

using testing_support::readText;

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

ValidationRunOptions previewOptions(const std::string& out, std::ostream* err) {
  ValidationRunOptions o;
  o.set.preset = "preview";
  o.set.reference_preset = "default";
  // A short cut on a smaller domain (the set's absorbing sides stay): the plumbing, not the physics.
  o.set.overrides = {"cut.cut_length_mm=0.05", "specimen.margin_below_cut_mm=0.1", "specimen.margin_ahead_mm=0.05"};
  o.out_dir = out;
  o.jobs = 2;
  o.executable = CHIPDEM_EXECUTABLE;
  o.err = err;
  return o;
}

// The contact share as the definition says, from the run file alone.
double contactShareOf(const io::RunReader& run, const SceneSpec& scene) {
  const io::ForceSeries f = run.readForces();
  const double to = scene.cut.cut_length_mm, from = scene.probes.steady_state_start_fraction * to;
  double sum = 0;
  std::vector<double> window;
  for (std::size_t k = 0; k < f.size(); ++k)
    if (f.cut_length_mm[k] >= from && f.cut_length_mm[k] <= to) window.push_back(f.F_c_N_per_mm[k]), sum += f.F_c_N_per_mm[k];
  const double mean = sum / static_cast<double>(window.size());
  return static_cast<double>(std::count_if(window.begin(), window.end(), [&](double v) { return v > 0.1 * mean; })) /
         static_cast<double>(window.size());
}

double damageDepthOf(const io::RunReader& run) {
  std::vector<double> depths;
  const io::FailureCensus f = *run.readFailures();
  for (std::size_t k = 0; k < f.size(); ++k)
    if (f.mode[k] != 4 && f.tool_dy_um[k] < 0) depths.push_back(-f.tool_dy_um[k] * 1e-3);
  if (depths.empty()) return 0;
  std::sort(depths.begin(), depths.end());
  return depths[static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(depths.size()))) - 1];
}

void expectMeasuredFromTheRun(const CaseMetrics& m, const StudyCase& c, const std::string& out) {
  io::RunReader run(out + "/cases/" + c.id + "/run.h5");
  const io::RunSummary s = *run.readSummary();
  EXPECT_EQ(m.status, s.status) << c.id;
  EXPECT_EQ(m.F_c_N_per_mm, s.mean_F_c_N_per_mm) << c.id;
  EXPECT_EQ(m.F_t_N_per_mm, s.mean_F_t_N_per_mm) << c.id;
  EXPECT_EQ(m.energy_balance_error, s.energy_balance_error) << c.id;
  EXPECT_DOUBLE_EQ(m.contact_share, contactShareOf(run, c.scene)) << c.id;
  EXPECT_DOUBLE_EQ(m.subsurface_damage_depth_mm, damageDepthOf(run)) << c.id;
  const io::EnergySeries e = *run.readEnergy();
  EXPECT_DOUBLE_EQ(m.energy.friction, e.friction_dissipated_J_per_mm.back() / e.tool_work_J_per_mm.back()) << c.id;
  EXPECT_GE(m.chip_segments, 0);
}

TEST(ValidationEndToEnd, PreviewShortCutReportsEveryCaseAndCriterionFromTheRuns) {
  const std::string out = std::string(CHIPDEM_STUDY_TEST_OUT) + "/validate_preview";
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string measured = out + "/measured.csv";
  std::ofstream(measured) << "specimen.fibre_orientation_deg,F_c_N_per_mm,F_t_N_per_mm,source\n90,40,15,test values\n";
  std::ostringstream err;
  ValidationRunOptions o = previewOptions(out + "/v", &err);
  o.measured_file = measured;
  const ExitCode exit = runValidation(o);
  ASSERT_TRUE(exit == kExitOk || exit == kExitCriteriaFailed) << err.str();

  // The verdict the exit says is the one the runs give.
  const ValidationSet set = loadValidationSet(o.set);
  const PreparedStudy study = prepareStudy(set.study, measured);
  const ValidationReport report = validationReport(set, study, o.out_dir);
  EXPECT_EQ(exit == kExitOk, report.pass());
  ASSERT_EQ(report.cases.size(), 6u);
  for (std::size_t i = 0; i < study.cases.size(); ++i) expectMeasuredFromTheRun(report.cases[i], study.cases[i], o.out_dir);

  const std::string json = readText(o.out_dir + "/report.json");
  EXPECT_EQ(json, validationJson(report));
  EXPECT_NE(json.find(std::string("\"pass\": ") + (report.pass() ? "true" : "false") + ",\n"), std::string::npos);
  for (const StudyCase& c : study.cases) EXPECT_NE(json.find("\"case_id\": \"" + c.id + "\", \"parameters\""), std::string::npos) << c.id;
  for (const char* key : {"\"F_c_N_per_mm\"", "\"F_c_standard_error_N_per_mm\"", "\"F_t_N_per_mm\"",
                          "\"F_t_standard_error_N_per_mm\"", "\"contact_share\"", "\"chip_segments\"",
                          "\"mean_segment_length_mm\"", "\"subsurface_damage_depth_mm\"", "\"energy_share_fracture\"",
                          "\"energy_share_friction\"", "\"energy_share_damping\"", "\"energy_share_outflow\"",
                          "\"energy_balance_error\"", "\"measured_F_c_N_per_mm\"", "\"F_c_minus_measured_N_per_mm\""})
    EXPECT_EQ(occurrences(json, std::string(key) + ":"), 6u) << key;
  for (const char* name : {"contact", "resolved", "converged", "magnitude", "stable"})
    EXPECT_EQ(occurrences(json, "{\"name\": \"" + std::string(name) + "\""), 1u) << name;
  EXPECT_EQ(occurrences(json, "\"measured\": "), occurrences(json, "\"limit\": "));
  const std::string md = readText(o.out_dir + "/report.md");
  EXPECT_NE(md.find(report.pass() ? "**PASS**" : "**FAIL**"), std::string::npos);
  EXPECT_NE(readText(o.out_dir + "/summary.csv").find("F_c_minus_measured_N_per_mm"), std::string::npos);
  EXPECT_FALSE(fs::exists(o.out_dir + "/report.json.tmp"));

  // Again: every case is on disk, nothing runs, the same report.
  EXPECT_EQ(runValidation(o), exit);
  EXPECT_EQ(readText(o.out_dir + "/report.json"), json);
}

}  // namespace
}  // namespace chipdem::studies
