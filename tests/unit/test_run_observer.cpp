// The run loop's observers (engine/run/run_observer.h): when a trigger fires, and that
// observeStep runs them in order, each step's part first, and ends the team when one asks.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/run/run_observer.h"

namespace chipdem {
namespace {

TEST(Trigger, FiresAtItsPhasePastEachMultipleOfItsPeriod) {
  const Trigger every_third{3};
  EXPECT_FALSE(every_third(1));
  EXPECT_TRUE(every_third(3));
  EXPECT_TRUE(every_third(6));
  const Trigger after_each_256th{256, 1};  // the steps 1, 257, 513, ...
  EXPECT_TRUE(after_each_256th(1));
  EXPECT_FALSE(after_each_256th(256));
  EXPECT_TRUE(after_each_256th(257));
  const Trigger never{0};
  for (long steps = 0; steps < 10; ++steps) EXPECT_FALSE(never(steps));
}

// Writes what it is called for into a shared log.
class LoggingObserver : public RunObserver {
 public:
  LoggingObserver(std::string name, Trigger trigger, std::vector<std::string>& log, bool keeps_team = true)
      : RunObserver(trigger), name_(std::move(name)), log_(log), keeps_team_(keeps_team) {}
  void eachStep() override { log_.push_back(name_ + ".eachStep"); }
  void act() override { log_.push_back(name_ + ".act"); }
  bool keepsTeam() const override { return keeps_team_; }

 private:
  std::string name_;
  std::vector<std::string>& log_;
  bool keeps_team_;
};

TEST(ObserveStep, RunsEachObserverInOrderAndActsOnlyWhenDue) {
  std::vector<std::string> log;
  LoggingObserver sampler("sampler", Trigger{2}, log), frames("frames", Trigger{4}, log);
  const std::vector<RunObserver*> observers{&sampler, &frames};
  EXPECT_TRUE(observeStep(observers, 2));
  EXPECT_EQ(log, (std::vector<std::string>{"sampler.eachStep", "sampler.act", "frames.eachStep"}));
  log.clear();
  observeStep(observers, 4);
  EXPECT_EQ(log, (std::vector<std::string>{"sampler.eachStep", "sampler.act", "frames.eachStep", "frames.act"}));
}

TEST(ObserveStep, EndsTheTeamWhenOneObserverAsksAndStillRunsTheOthers) {
  std::vector<std::string> log;
  LoggingObserver tuner("tuner", Trigger{1}, log, false), progress("progress", Trigger{1}, log);
  EXPECT_FALSE(observeStep({&tuner, &progress}, 1));
  EXPECT_EQ(log.back(), "progress.act");
}

}  // namespace
}  // namespace chipdem
