// The step's phase clock (engine/team/phase_times.h): each mark books the time since the
// thread's last mark to its phase; a timed run gives the bits of an untimed one; every thread
// of a team books its drift, contacts and gathers; no thread books more than the call took;
// the CSV is whole or not there.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/team/phase_times.h"
#include "engine/integrator/simulation.h"
#include "tests/physics/granular_packing.h"

namespace chipdem {
namespace {

TEST(PhaseClock, OffBooksNothing) {
  PhaseClock clock;
  clock.size(2);
  clock.start(0);
  clock.mark(0, TeamPhase::Bonds);
  clock.countStep();
  EXPECT_TRUE(clock.report().seconds.empty());
  EXPECT_EQ(clock.report().steps, 0);
}

TEST(PhaseClock, AMarkBooksTheTimeSinceTheLastToItsPhase) {
  PhaseClock clock;
  clock.enable(true);
  clock.size(2);
  clock.start(1);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  clock.mark(1, TeamPhase::Contacts);
  clock.mark(1, TeamPhase::Tool);  // at once: next to nothing
  clock.countStep();
  const PhaseTimesReport r = clock.report();
  ASSERT_EQ(r.seconds.size(), 2u);
  EXPECT_EQ(r.steps, 1);
  PhaseTimesReport none = r;
  none.steps = 0;
  EXPECT_EQ(none.usPerStep(1, TeamPhase::Contacts), 0.0);  // no step: no rate
  const double contacts = r.seconds[1][static_cast<int>(TeamPhase::Contacts)];
  EXPECT_GE(contacts, 0.020);
  EXPECT_LT(r.seconds[1][static_cast<int>(TeamPhase::Tool)], contacts);
  EXPECT_EQ(r.threadSeconds(0), 0.0);
  clock.clear();
  EXPECT_EQ(clock.report().threadSeconds(1), 0.0);
  EXPECT_EQ(clock.report().steps, 0);
}

TEST(PhaseClock, NamesAreDistinctAndLowerCase) {
  std::set<std::string> names;
  for (int k = 0; k < kTeamPhaseCount; ++k) {
    const std::string name = teamPhaseName(static_cast<TeamPhase>(k));
    for (char c : name) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '-') << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kTeamPhaseCount));
}

struct TimedRun {
  World world = granularPacking();
  PhaseTimesReport report;
  double wall_seconds = 0;
};

void runTeam(bool timed, int threads, TimedRun& r) {
  omp_set_num_threads(threads);
  Simulation sim(r.world, packingParams(2e-7));
  sim.enablePhaseTimes(timed);
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(40, [] { return true; });
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.report = sim.phaseTimes();
  omp_set_num_threads(omp_get_num_procs());
}

TEST(PhaseTimes, ATimedRunGivesTheBitsOfAnUntimedOne) {
  TimedRun timed, untimed;
  runTeam(true, 2, timed);
  runTeam(false, 2, untimed);
  EXPECT_EQ(timed.world.particles.x, untimed.world.particles.x);
  EXPECT_EQ(timed.world.particles.vy, untimed.world.particles.vy);
  EXPECT_EQ(timed.world.particles.omega, untimed.world.particles.omega);
  EXPECT_TRUE(untimed.report.seconds.empty());
}

TEST(PhaseTimes, EveryThreadOfATeamBooksItsWorkAndNoMoreThanTheCallTook) {
  TimedRun r;
  runTeam(true, 2, r);
  ASSERT_EQ(r.report.seconds.size(), 2u);
  EXPECT_EQ(r.report.steps, 40);
  for (int t = 0; t < 2; ++t) {
    for (TeamPhase phase : {TeamPhase::Drift, TeamPhase::Contacts, TeamPhase::EarlyGather})
      EXPECT_GT(r.report.seconds[t][static_cast<int>(phase)], 0.0) << "thread " << t << " " << teamPhaseName(phase);
    for (double s : r.report.seconds[t]) EXPECT_GE(s, 0.0);
    EXPECT_LE(r.report.threadSeconds(t), r.wall_seconds) << "thread " << t;
  }
}

TEST(PhaseTimes, OneThreadBooksTheStepsWithoutATeam) {
  TimedRun r;
  runTeam(true, 1, r);
  ASSERT_GE(r.report.seconds.size(), 1u);
  EXPECT_EQ(r.report.steps, 40);
  EXPECT_GT(r.report.seconds[0][static_cast<int>(TeamPhase::Contacts)], 0.0);
  EXPECT_GT(r.report.seconds[0][static_cast<int>(TeamPhase::BetweenSteps)], 0.0);
  EXPECT_LE(r.report.threadSeconds(0), r.wall_seconds);
}

TEST(PhaseTimes, TheTableAndTheCsvNameEveryPhase) {
  PhaseTimesReport r;
  r.steps = 10;
  r.seconds.resize(2);
  r.seconds[1][static_cast<int>(TeamPhase::Bonds)] = 1e-3;
  EXPECT_DOUBLE_EQ(r.usPerStep(1, TeamPhase::Bonds), 100.0);  // 1 ms over 10 steps
  EXPECT_EQ(r.usPerStep(0, TeamPhase::Bonds), 0.0);
  const std::string table = formatPhaseTimes(r);
  for (int k = 0; k < kTeamPhaseCount; ++k)
    EXPECT_NE(table.find(teamPhaseName(static_cast<TeamPhase>(k))), std::string::npos) << table;
  EXPECT_NE(table.find("100.00"), std::string::npos) << table;  // 1 ms over 10 steps, in us

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "chipdem_phase_times_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "phase_times.csv").string();
  writePhaseTimesCsv(r, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "phase,thread,seconds,us_per_step,share_percent");
  int rows = 0;
  bool bonds_row = false;
  while (std::getline(f, line)) {
    ++rows;
    if (line.rfind("bonds,1,", 0) == 0) {
      bonds_row = true;
      EXPECT_NE(line.find(",100,100"), std::string::npos) << line;  // 100 us per step, 100 %
    }
  }
  EXPECT_EQ(rows, 2 * kTeamPhaseCount);
  EXPECT_TRUE(bonds_row);
  std::filesystem::remove_all(dir);
}

TEST(PhaseTimes, AnUnwritableCsvIsAnErrorNamingTheFile) {
  PhaseTimesReport r;
  r.seconds.resize(1);
  try {
    writePhaseTimesCsv(r, "/nonexistent-folder/phase_times.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/phase_times.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chipdem
