// `chipdem compare` (issue 8): a run against itself, against another fibre orientation, a study
// against itself and with one case changed, bad input (missing file, run vs study, frame times).
// One tiny two-case study (preview lattice, 0.05 mm cut, theta 45 and 135, the same disc count) is simulated once; its
// case runs serve as the runs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studies/compare_runs.h"
#include "studies/study_runner.h"
#include "tests/studies/study_test_support.h"

namespace chipdem::studies {
namespace {

namespace fs = std::filesystem;

// One folder per test process: ctest runs each test in its own process, possibly in parallel.
const fs::path kRoot = fs::path(CHIPDEM_STUDY_TEST_OUT) / ("compare_" + std::to_string(::getpid()));

using testing_support::readText;

class Compare : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(kRoot);
    fs::create_directories(kRoot);
    const fs::path study = kRoot / "tiny.toml";
    std::ofstream(study) << "name = \"tiny\"\npreset = \"preview\"\n[overrides]\n\"cut.cut_length_mm\" = 0.05\n"
                            "[[axis]]\nkey = \"specimen.fibre_orientation_deg\"\nvalues = [45, 135]\n";
    std::ostringstream err;
    StudyRunOptions o;
    o.study_file = study.string();
    o.out_dir = (kRoot / "ref").string();
    o.jobs = 2;
    o.executable = CHIPDEM_EXECUTABLE;
    o.err = &err;
    ASSERT_EQ(runStudy(o), kExitOk) << err.str();
  }

  static void TearDownTestSuite() {
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(kRoot);
  }

  static std::string refStudy() { return (kRoot / "ref").string(); }
  static std::string caseRun(const std::string& id) { return (kRoot / "ref" / "cases" / id / "run.h5").string(); }

  static CompareOptions options(const std::string& out) {
    CompareOptions o;
    o.out_dir = (kRoot / out).string();
    fs::remove_all(o.out_dir);
    o.width_px = 320;
    o.height_px = 180;
    return o;
  }

  // A copy of the reference study.
  static std::string copyStudy(const std::string& name) {
    const fs::path to = kRoot / name;
    fs::remove_all(to);
    fs::copy(kRoot / "ref", to, fs::copy_options::recursive);
    return to.string();
  }

  // Runs the real executable; returns the exit code, stdout+stderr in `output`.
  static int chipdem(const std::string& args, std::string& output) {
    const fs::path log = kRoot / "cli.log";
    const std::string cmd = std::string(CHIPDEM_EXECUTABLE) + " " + args + " > " + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    output = readText(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(Compare, RunWithItselfPassesWithZeroDifference) {
  const CompareOptions o = options("self");
  std::ostringstream out, err;
  ASSERT_EQ(compareCommand(caseRun("theta045"), caseRun("theta045"), o, out, err), 0) << out.str() << err.str();
  const CompareReport r = compare(caseRun("theta045"), caseRun("theta045"), o);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_TRUE(r.pass());
  EXPECT_GT(r.runs[0].frames.size(), 2u);
  EXPECT_EQ(r.runs[0].max_image_error, 0.0);
  EXPECT_EQ(r.runs[0].F_c.series_rel_diff, 0.0);
  EXPECT_EQ(r.runs[0].F_t.mean_rel_diff, 0.0);
  EXPECT_TRUE(r.movie.empty());
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "diff"));
  EXPECT_NE(readText(fs::path(o.out_dir) / "report.md").find("PASS"), std::string::npos);
  EXPECT_NE(readText(fs::path(o.out_dir) / "report.json").find("\"pass\": true"), std::string::npos);
}

TEST_F(Compare, OtherFibreOrientationFailsAndNamesFramesAndForces) {
  const CompareOptions o = options("orientation");
  std::ostringstream out, err;
  // Run folders (holding run.h5) work as well as the files.
  const std::string a = fs::path(caseRun("theta045")).parent_path().string();
  const std::string b = fs::path(caseRun("theta135")).parent_path().string();
  ASSERT_EQ(compareCommand(a, b, o, out, err), 1) << out.str() << err.str();
  const std::string md = readText(fs::path(o.out_dir) / "report.md");
  EXPECT_NE(md.find("FAIL"), std::string::npos);
  EXPECT_NE(md.find("Frames over the image threshold"), std::string::npos) << md;
  EXPECT_NE(md.find("- frame "), std::string::npos) << md;
  EXPECT_NE(md.find(" differs: steady-state mean"), std::string::npos) << md;
  const std::string json = readText(fs::path(o.out_dir) / "report.json");
  EXPECT_NE(json.find("\"pass\": false"), std::string::npos);
  EXPECT_NE(json.find("\"diff_png\""), std::string::npos);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(fs::path(o.out_dir) / "diff" / "run")) pngs += e.path().extension() == ".png";
  EXPECT_GT(pngs, 0);
  const bool movie = fs::exists(fs::path(o.out_dir) / "flipbook.mp4") || fs::exists(fs::path(o.out_dir) / "flipbook.ogv");
  EXPECT_TRUE(movie) << err.str();
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "flipbook_frames"));
}

TEST_F(Compare, StudyWithItselfPasses) {
  CompareOptions o = options("study_self");
  o.movie = false;
  const std::string copy = copyStudy("study_copy");
  std::ostringstream out, err;
  EXPECT_EQ(compareCommand(refStudy(), copy, o, out, err), 0) << out.str() << err.str();
  const CompareReport r = compare(refStudy(), copy, o);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const auto& c : r.runs) EXPECT_EQ(c.max_image_error, 0.0) << c.id;
}

TEST_F(Compare, StudyWithOneCaseChangedReportsExactlyThatCase) {
  CompareOptions o = options("study_changed");
  o.movie = false;
  const std::string changed = copyStudy("study_changed_in");
  fs::copy_file(caseRun("theta135"), fs::path(changed) / "cases" / "theta045" / "run.h5",
                fs::copy_options::overwrite_existing);
  std::ostringstream out, err;
  EXPECT_EQ(compareCommand(refStudy(), changed, o, out, err), 1) << out.str() << err.str();
  const CompareReport r = compare(refStudy(), changed, o);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const auto& c : r.runs) EXPECT_EQ(c.pass(), c.id != "theta045") << c.id;
  EXPECT_NE(out.str().find("theta045: FAIL"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("theta135: pass"), std::string::npos) << out.str();
  EXPECT_TRUE(fs::exists(fs::path(o.out_dir) / "diff" / "theta045"));
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "diff" / "theta135"));
}

TEST_F(Compare, StudyCaseOnOneSideIsReported) {
  CompareOptions o = options("study_missing_case");
  o.movie = false;
  const std::string fewer = copyStudy("study_fewer");
  {  // NEW's summary without the theta135 row
    std::istringstream in(readText(fs::path(fewer) / "summary.csv"));
    std::ofstream csv(fs::path(fewer) / "summary.csv");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("theta135", 0) != 0) csv << line << '\n';
  }
  std::ostringstream out, err;
  EXPECT_EQ(compareCommand(refStudy(), fewer, o, out, err), 1) << out.str() << err.str();
  EXPECT_NE(out.str().find("theta135: only in REF"), std::string::npos) << out.str();
  EXPECT_NE(readText(fs::path(o.out_dir) / "report.md").find("`theta135` is only in REF"), std::string::npos);
}

TEST_F(Compare, BadInputExitsTwoWithAMessage) {
  std::string output;
  const std::string out = " --out " + (kRoot / "bad").string() + " --size 320x180 -q";
  EXPECT_EQ(chipdem("compare " + caseRun("theta045") + " " + (kRoot / "nope.h5").string() + out, output), 2);
  EXPECT_NE(output.find("NEW: no such file or folder"), std::string::npos) << output;

  EXPECT_EQ(chipdem("compare " + caseRun("theta045") + " " + refStudy() + out, output), 2);
  EXPECT_NE(output.find("cannot compare a run with a study"), std::string::npos) << output;

  // The same scene with frames twice as often: the frame times cannot be matched.
  const std::string denser = (kRoot / "denser").string();
  ASSERT_EQ(chipdem("run " + (kRoot / "ref" / "cases" / "theta045" / "scene.toml").string() + " --out " + denser +
                        " --set output.frame_interval_us=0.25 --quiet",
                    output),
            0)
      << output;
  EXPECT_EQ(chipdem("compare " + caseRun("theta045") + " " + denser + out, output), 2);
  EXPECT_NE(output.find("frame times do not match"), std::string::npos) << output;

  // As many frames, at other times (0.99 us apart instead of 1 us, the last one at the end of the
  // cut just past 6 us: 8 frames each; the count depends on the cut's duration, which the time
  // step and so the material preset set).
  const std::string shifted = (kRoot / "shifted").string();
  ASSERT_EQ(chipdem("run " + (kRoot / "ref" / "cases" / "theta045" / "scene.toml").string() + " --out " + shifted +
                        " --set output.frame_interval_us=0.99 --quiet",
                    output),
            0)
      << output;
  const int code = chipdem("compare " + caseRun("theta045") + " " + shifted + out, output);
  EXPECT_EQ(code, 2);
  EXPECT_NE(output.find("frame times do not match: frame 1 is at t = "), std::string::npos) << output;

  // Another fibre angle with another disc count: the scenes cannot be matched.
  const std::string other = (kRoot / "theta090").string();
  ASSERT_EQ(chipdem("run " + (kRoot / "ref" / "cases" / "theta045" / "scene.toml").string() + " --out " + other +
                        " --set specimen.fibre_orientation_deg=90 --quiet",
                    output),
            0)
      << output;
  EXPECT_EQ(chipdem("compare " + caseRun("theta045") + " " + other + out, output), 2);
  EXPECT_NE(output.find("scene geometry does not match"), std::string::npos) << output;
  EXPECT_NE(output.find("discs"), std::string::npos) << output;
}

TEST_F(Compare, CommandLineExitCodes) {
  std::string output;
  const std::string out = " --out " + (kRoot / "cli").string() + " --size 320x180 -q --no-movie";
  EXPECT_EQ(chipdem("compare " + caseRun("theta135") + " " + caseRun("theta135") + out, output), 0) << output;
  EXPECT_NE(output.find("PASS"), std::string::npos) << output;
  EXPECT_EQ(chipdem("compare " + caseRun("theta045") + " " + caseRun("theta135") + out + " --threshold 1e9 --force-rtol 1e9",
                    output),
            0)
      << output;
  EXPECT_EQ(chipdem("compare " + caseRun("theta045") + " " + caseRun("theta135") + out, output), 1) << output;
}

}  // namespace
}  // namespace chipdem::studies
