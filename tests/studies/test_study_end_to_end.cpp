// The smoke study end to end (case processes of the real chipdem executable), resume after a
// killed case process, --case + --collect against a plain run, a failing case, changed
// parameters on disk.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "engine/io/run_reader.h"
#include "studies/case_store.h"
#include "studies/study_runner.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

namespace fs = std::filesystem;
using testing_support::freshDir;
using testing_support::studyOptions;
using Table = std::vector<std::vector<std::string>>;

const std::string kSmoke = std::string(CHIPDEM_SOURCE_DIR) + "/share/studies/smoke.toml";

std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

Table readCsv(const std::string& path) {
  Table table;
  std::ifstream file(path);
  for (std::string line; std::getline(file, line);) table.push_back(csvFields(line));
  return table;
}

std::size_t column(const Table& t, const std::string& name) {
  for (std::size_t c = 0; c < t.at(0).size(); ++c)
    if (t[0][c] == name) return c;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// The table without the columns that measure this machine rather than the cut.
Table withoutTimings(Table t) {
  for (const char* name : {"wall_time_s", "cpu_time_s", "particle_steps_per_s"}) {
    const std::size_t c = column(t, name);
    for (auto& row : t) row.erase(row.begin() + static_cast<long>(c));
  }
  return t;
}

std::string writeStudy(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/study.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(SmokeStudy, RunsEndToEndWithSummaryPlotsAndContactSheet) {
  const std::string out = freshDir("smoke");
  std::ostringstream err;
  StudyRunOptions o = studyOptions(kSmoke, out, &err);
  o.render = true;
  ASSERT_EQ(runStudy(o), kExitOk) << err.str();

  const Table t = readCsv(out + "/summary.csv");
  ASSERT_EQ(t.size(), 4u);  // header + one row per case
  const std::vector<std::string> ids{"theta000", "theta045", "theta090"};
  for (std::size_t r = 1; r < t.size(); ++r) {
    EXPECT_EQ(t[r][column(t, "case_id")], ids[r - 1]);
    EXPECT_EQ(t[r][column(t, "status")], "completed");
    io::RunReader run(out + "/cases/" + ids[r - 1] + "/run.h5");
    const auto s = run.readSummary();
    ASSERT_TRUE(s);
    EXPECT_EQ(std::stod(t[r][column(t, "specimen.fibre_orientation_deg")]), run.staticData().geometry.fibre_orientation_deg);
    EXPECT_EQ(std::stod(t[r][column(t, "F_c_mean_N_per_mm")]), s->mean_F_c_N_per_mm);
    EXPECT_EQ(std::stod(t[r][column(t, "F_t_std_N_per_mm")]), s->std_F_t_N_per_mm);
    EXPECT_EQ(std::stol(t[r][column(t, "bonds_broken_interface")]), s->bonds_broken_interface);
    EXPECT_EQ(std::stol(t[r][column(t, "bonds_broken_shear")]), s->bonds_broken_shear);
    EXPECT_EQ(std::stol(t[r][column(t, "chip_particles")]), s->chip_particles);
    EXPECT_EQ(std::stod(t[r][column(t, "wall_time_s")]), s->wall_time_s);
    // The case process' CPU time: recorded, and of the run's order (one thread below 1,000 discs).
    const double cpu_s = std::stod(t[r][column(t, "cpu_time_s")]);
    EXPECT_GT(cpu_s, 0);
    EXPECT_LT(cpu_s, 4 * s->wall_time_s + 5);
    EXPECT_GT(std::stod(t[r][column(t, "chip_area_mm2")]), 0);
    EXPECT_GE(std::stod(t[r][column(t, "subsurface_damage_depth_um")]), 0);
    EXPECT_TRUE(fs::exists(out + "/cases/" + ids[r - 1] + "/frames"));
  }
  for (const char* file : {"summary.h5", "plots/force_vs_orientation.png", "plots/force_vs_orientation.csv",
                           "contact_sheet.png"})
    EXPECT_GT(fs::file_size(out + "/" + file), 100u) << file;
  EXPECT_FALSE(fs::exists(out + "/plots/force_vs_rake.png"));  // rake does not vary

  const hid_t file = H5Fopen((out + "/summary.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t set = H5Dopen2(file, "/cases/F_c_mean_N_per_mm", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  std::vector<double> fc(3);
  const hid_t space = H5Dget_space(set);
  EXPECT_EQ(H5Sget_simple_extent_npoints(space), 3);
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, fc.data());
  EXPECT_EQ(fc[1], std::stod(t[2][column(t, "F_c_mean_N_per_mm")]));
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(file);

  // Running it again skips every case and keeps the results.
  const auto before = fs::last_write_time(out + "/cases/theta045/run.h5");
  ASSERT_EQ(runStudy(o), kExitOk) << err.str();
  EXPECT_EQ(fs::last_write_time(out + "/cases/theta045/run.h5"), before);
}

TEST(StudyResume, KilledCaseIsRerunAndCaseCollectMatchesAPlainRun) {
  const std::string out = freshDir("resume");
  std::ostringstream err;
  StudyRunOptions o = studyOptions(kSmoke, out, &err);
  o.jobs = 1;
  ExitCode first = kExitOk;
  std::thread study([&] { first = runStudy(o); });
  const std::string pid_file = casePidPath(out, "theta045");
  for (int i = 0; i < 600 && !fs::exists(pid_file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  pid_t pid = 0;
  std::ifstream(pid_file) >> pid;
  ASSERT_GT(pid, 0);
  kill(pid, SIGKILL);
  study.join();
  EXPECT_EQ(first, kExitCasesFailed);
  EXPECT_NE(err.str().find("theta045"), std::string::npos) << err.str();

  ASSERT_EQ(runStudy(o), kExitOk) << err.str();
  const Table plain = readCsv(out + "/summary.csv");
  ASSERT_EQ(plain.size(), 4u);
  for (std::size_t r = 1; r < plain.size(); ++r) EXPECT_EQ(plain[r][column(plain, "status")], "completed");
  EXPECT_EQ(std::distance(fs::directory_iterator(out + "/cases"), fs::directory_iterator{}), 3);

  // As a job array would: one --case per id, then --collect.
  const std::string array = freshDir("resume_array");
  std::ostringstream ids;
  ASSERT_EQ(listStudyCases(kSmoke, ids, err), kExitOk);
  std::istringstream lines(ids.str());
  std::vector<std::string> all;
  for (std::string id; std::getline(lines, id);) all.push_back(id);
  StudyRunOptions collect = studyOptions(kSmoke, array, &err);
  collect.collect = true;
  for (std::size_t k = 0; k < all.size(); ++k) {
    StudyRunOptions one = studyOptions(kSmoke, array, &err);
    one.only_case = all[k];
    ASSERT_EQ(runStudy(one), kExitOk) << all[k] << ": " << err.str();
    EXPECT_FALSE(fs::exists(array + "/summary.csv"));  // --case writes no summary
    if (k + 2 != all.size()) continue;
    // One case still missing: --collect writes the plots of the others, names the missing one
    // and leaves its result cells empty.
    std::ostringstream partial;
    StudyRunOptions early = collect;
    early.err = &partial;
    EXPECT_EQ(runStudy(early), kExitCasesFailed);
    EXPECT_NE(partial.str().find(all.back() + ": missing"), std::string::npos) << partial.str();
    EXPECT_TRUE(fs::exists(array + "/plots/force_vs_orientation.png"));
    const Table t = readCsv(array + "/summary.csv");
    ASSERT_EQ(t.size(), all.size() + 1);
    EXPECT_EQ(t.back()[column(t, "status")], "missing");
    EXPECT_EQ(t.back()[column(t, "F_c_mean_N_per_mm")], "");
    EXPECT_EQ(t.back()[column(t, "bonds_broken")], "");
    EXPECT_NE(t[1][column(t, "F_c_mean_N_per_mm")], "");
    fs::remove(array + "/summary.csv");
  }
  ASSERT_EQ(runStudy(collect), kExitOk) << err.str();
  EXPECT_EQ(withoutTimings(readCsv(array + "/summary.csv")), withoutTimings(plain));
}

TEST(StudyResume, KilledCaseContinuesFromItsCheckpoint) {
  const std::string out = freshDir("resume_checkpoint");
  const std::string text =
      "preset = \"preview\"\n[overrides]\n\"cut.cut_length_mm\" = 0.1\n"
      "\"output.checkpoint_interval_us\" = 0.5\n"
      "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [90]\n";
  const std::string study = writeStudy(out, text);
  std::ostringstream err;
  const StudyRunOptions plain_options = studyOptions(study, out + "/plain", &err);
  ASSERT_EQ(runStudy(plain_options), kExitOk) << err.str();
  const Table plain = readCsv(out + "/plain/summary.csv");

  const StudyRunOptions o = studyOptions(study, out + "/killed", &err);
  ExitCode first = kExitOk;
  std::thread run([&] { first = runStudy(o); });
  const std::string id = plain[1][column(plain, "case_id")];
  const fs::path checkpoint = fs::path(caseDir(o.out_dir, id)) / "checkpoint.h5";
  const std::string pid_file = casePidPath(o.out_dir, id);
  for (int i = 0; i < 600 && !(fs::exists(checkpoint) && fs::exists(pid_file)); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  pid_t pid = 0;
  std::ifstream(pid_file) >> pid;
  ASSERT_GT(pid, 0);
  kill(pid, SIGKILL);
  run.join();
  ASSERT_EQ(first, kExitCasesFailed) << "the case finished before the kill: " << err.str();
  ASSERT_TRUE(fs::exists(checkpoint));
  // Mark run.h5: a resumed case appends to it, a case run afresh would write a new file.
  {
    const hid_t f = H5Fopen(caseRunPath(o.out_dir, id).c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "test_marker", H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT);
    const int one = 1;
    H5Awrite(a, H5T_NATIVE_INT, &one);
    H5Aclose(a);
    H5Sclose(space);
    H5Fclose(f);
  }
  ASSERT_EQ(runStudy(o), kExitOk) << err.str();
  {
    const hid_t f = H5Fopen(caseRunPath(o.out_dir, id).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_GT(H5Aexists(f, "test_marker"), 0) << "the case was run again from the start";
    H5Fclose(f);
  }
  EXPECT_FALSE(fs::exists(checkpoint));
  EXPECT_EQ(withoutTimings(readCsv(out + "/killed/summary.csv")), withoutTimings(plain));
}

TEST(StudyFailures, FailingCaseIsRecordedAndChangedParametersAreRefused) {
  const std::string out = freshDir("failing");
  const std::string text =
      "preset = \"preview\"\n[overrides]\n\"cut.cut_length_mm\" = 0.06\n"
      "[[axis]]\nkey = \"numerics.max_energy_balance_error\"\nvalues = [0.1, 1e-9]\n";
  const std::string study = writeStudy(out, text);
  std::ostringstream err;
  const StudyRunOptions o = studyOptions(study, out + "/results", &err);
  ASSERT_EQ(runStudy(o), kExitCasesFailed) << err.str();
  const Table t = readCsv(out + "/results/summary.csv");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1][column(t, "case_id")], "nmebe0.1");
  EXPECT_EQ(t[1][column(t, "status")], "completed");
  EXPECT_EQ(t[2][column(t, "case_id")], "nmebe1e-09");
  EXPECT_EQ(t[2][column(t, "status")], "failed");
  EXPECT_NE(t[2][column(t, "message")].find("energy balance"), std::string::npos) << t[2][column(t, "message")];
  EXPECT_NE(err.str().find("nmebe1e-09: failed"), std::string::npos) << err.str();

  // The same study with another cut length: refused, naming the cases and the key.
  writeStudy(out, std::string(text).replace(text.find("0.06"), 4, "0.07"));
  std::ostringstream changed;
  StudyRunOptions again = o;
  again.err = &changed;
  EXPECT_EQ(runStudy(again), kExitBadInput);
  EXPECT_NE(changed.str().find("case nmebe0.1"), std::string::npos) << changed.str();
  EXPECT_NE(changed.str().find("cut.cut_length_mm"), std::string::npos) << changed.str();
  again.collect = true;
  EXPECT_EQ(runStudy(again), kExitBadInput);
}

TEST(StudyCommandLine, UnknownCaseIsBadInput) {
  const std::string out = freshDir("unknown_case");
  std::ostringstream err;
  StudyRunOptions o = studyOptions(kSmoke, out, &err);
  o.only_case = "theta050";
  EXPECT_EQ(runStudy(o), kExitBadInput);
  EXPECT_NE(err.str().find("theta000 theta045 theta090"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace chipdem::studies
