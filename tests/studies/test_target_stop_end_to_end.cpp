// probes.target_standard_error through `chipdem study` (case processes of the real executable)
// on the preview preset: the case with a target stops before the cut length, says why in
// summary.csv, and the standard errors summary.csv and the validation measures report are the
// stopped run's own, within the target; --set gives every case the key, as `validate --set`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "engine/io/run_reader.h"
#include "engine/probes/steady_state.h"
#include "studies/csv_fields.h"
#include "studies/study_runner.h"
#include "studies/validation_metrics.h"
#include "studies/validation_set.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

namespace fs = std::filesystem;
using testing_support::freshDir;
using testing_support::studyOptions;

// 45 deg on preview, the scene's 0.3 mm cut (resolved to 50 % near 0.19 mm).
std::string writeStudy(const std::string& dir, const std::string& axis) {
  const std::string path = dir + "/target.toml";
  std::ofstream(path) << "name = \"target\"\npreset = \"preview\"\n[overrides]\n\"specimen.fibre_orientation_deg\" = 45\n"
                      << axis;
  return path;
}

// summary.csv as one map of column -> cell per case id.
std::map<std::string, std::map<std::string, std::string>> summaryCsv(const std::string& path) {
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  std::vector<std::string> header;
  const auto names = splitCsvLine(line);
  for (const CsvField& f : names.value()) header.push_back(f.text);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(file, line)) {
    const std::vector<CsvField> fields = splitCsvLine(line).value();
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < fields.size(); ++c) row[header[c]] = fields[c].text;
    rows[row["case_id"]] = row;
  }
  return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
  return std::stod(row.at(column));
}

TEST(TargetStopEndToEnd, PreviewCaseWithATargetStopsEarlierWithItsReasonAndAnErrorWithinIt) {
  const std::string dir = freshDir("target_stop");
  const std::string study =
      writeStudy(dir, "[[axis]]\nkey = \"probes.target_standard_error\"\nvalues = [0, 0.5]\n");
  std::ostringstream err;
  ASSERT_EQ(runStudy(studyOptions(study, dir + "/out", &err)), kExitOk) << err.str();
  const auto rows = summaryCsv(dir + "/out/summary.csv");
  ASSERT_EQ(rows.size(), 2u);
  const auto& plain = rows.at("ptse0");
  const auto& target = rows.at("ptse0.5");
  EXPECT_EQ(plain.at("status"), "completed");
  EXPECT_EQ(target.at("status"), "completed");
  // The plain case cuts its 0.3 mm; the other stops once resolved, with fewer particle-steps.
  EXPECT_EQ(number(plain, "cut_length_done_mm"), 0.3);
  EXPECT_EQ(plain.at("stop_reason"), "");
  EXPECT_LT(number(target, "cut_length_done_mm"), 0.3);
  EXPECT_LT(number(target, "active_particle_steps"), number(plain, "active_particle_steps"));
  EXPECT_EQ(target.at("stop_reason").rfind("steady force resolved to ", 0), 0u) << target.at("stop_reason");
  // Its reported standard errors are within the target, and they are the run's /summary's.
  EXPECT_LE(number(target, "F_c_sem_N_per_mm"), 0.5 * std::abs(number(target, "F_c_mean_N_per_mm")));
  EXPECT_LE(number(target, "F_t_sem_N_per_mm"), 0.5 * std::abs(number(target, "F_t_mean_N_per_mm")));
  const std::string run_path = dir + "/out/cases/ptse0.5/run.h5";
  io::RunReader run(run_path);
  const io::RunSummary s = *run.readSummary();
  EXPECT_EQ(number(target, "F_c_sem_N_per_mm"), s.sem_F_c_N_per_mm);
  EXPECT_EQ(number(target, "F_t_sem_N_per_mm"), s.sem_F_t_N_per_mm);
  EXPECT_EQ(number(target, "cut_length_done_mm"), *s.steady_window_to_mm);
  EXPECT_EQ(target.at("stop_reason"), s.stop_reason);

  // The validation measures take the same window: the standard errors are the summary's.
  const StudyDefinition definition = loadStudyFile(study);
  const std::vector<StudyCase> cases = expandCases(definition);
  for (const StudyCase& c : cases) {
    SummaryRow row;
    row.mean_F_c_N_per_mm = number(rows.at(c.id), "F_c_mean_N_per_mm");
    row.sem_F_c_N_per_mm = number(rows.at(c.id), "F_c_sem_N_per_mm");
    row.sem_F_t_N_per_mm = number(rows.at(c.id), "F_t_sem_N_per_mm");
    const CaseMetrics m = measureCase(dir + "/out", c, row, MeasureDefinitions{});
    EXPECT_EQ(m.F_c_standard_error_N_per_mm, row.sem_F_c_N_per_mm) << c.id;
    EXPECT_GE(m.contact_share, 0.0) << c.id;
    EXPECT_LE(m.contact_share, 1.0) << c.id;
  }
}

TEST(TargetStopEndToEnd, SetGivesEveryCaseTheTarget) {
  const std::string dir = freshDir("target_stop_set");
  const std::string study = writeStudy(dir, "");
  std::ostringstream err;
  StudyRunOptions o = studyOptions(study, dir + "/out", &err);
  o.overrides = {"probes.target_standard_error=0.5"};
  ASSERT_EQ(runStudy(o), kExitOk) << err.str();
  const auto rows = summaryCsv(dir + "/out/summary.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_LT(number(rows.at("base"), "cut_length_done_mm"), 0.3);
  EXPECT_EQ(rows.at("base").at("stop_reason").rfind("steady force resolved to ", 0), 0u);
  EXPECT_NE(testing_support::readText(dir + "/out/cases/base/scene.toml").find("target_standard_error = 0.5"),
            std::string::npos);
  // A bad value is refused before any case runs, naming --set, the key, the value and the range.
  std::ostringstream bad;
  StudyRunOptions refused = studyOptions(study, dir + "/refused", &bad);
  refused.overrides = {"probes.target_standard_error=1"};
  EXPECT_EQ(runStudy(refused), kExitBadInput);
  EXPECT_NE(bad.str().find("probes.target_standard_error = 1"), std::string::npos) << bad.str();
  EXPECT_NE(bad.str().find("[0, 1)"), std::string::npos) << bad.str();
  EXPECT_FALSE(fs::exists(dir + "/refused/cases"));

  // `chipdem validate --set` gives every case of the validation set the key the same way.
  ValidationSetOptions v;
  v.overrides = {"probes.target_standard_error=0.1"};
  for (const StudyCase& c : expandCases(loadValidationSet(v).study))
    EXPECT_EQ(c.scene.probes.target_standard_error, 0.1) << c.id;
}

}  // namespace
}  // namespace chipdem::studies
