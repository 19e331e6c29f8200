#include "engine/team/phase_times.h"

#include <cstddef>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace chipdem {

namespace {

double perStepUs(double seconds, long steps) { return steps > 0 ? seconds * 1e6 / double(steps) : 0.0; }

double sharePercent(double seconds, double total) { return total > 0 ? 100 * seconds / total : 0.0; }

}  // namespace

const char* teamPhaseName(TeamPhase phase) {
  static constexpr const char* kNames[] = {
      "drift",         "drift-barrier", "list-update",  "bonds",
      "contacts",      "tool",          "early-gather", "force-barrier",
      "broken-and-tool", "late-gather", "end-barrier",  "between-steps"};
  static_assert(std::size(kNames) == kTeamPhaseCount, "a name for every TeamPhase");
  return kNames[static_cast<std::size_t>(phase)];
}

double PhaseTimesReport::threadSeconds(int t) const {
  double sum = 0;
  for (double s : seconds[static_cast<std::size_t>(t)]) sum += s;
  return sum;
}

double PhaseTimesReport::usPerStep(int t, TeamPhase phase) const {
  return perStepUs(seconds[static_cast<std::size_t>(t)][static_cast<std::size_t>(phase)], steps);
}

std::string formatPhaseTimes(const PhaseTimesReport& report) {
  std::ostringstream s;
  const int threads = static_cast<int>(report.seconds.size());
  s << "time per step by phase (" << report.steps << " steps; us per step, share of the thread's time)\n";
  s << std::left << std::setw(17) << "phase" << std::right;
  for (int t = 0; t < threads; ++t) s << std::setw(11) << ("thread " + std::to_string(t)) << std::setw(8) << "";
  s << "\n" << std::fixed;
  for (int k = 0; k < kTeamPhaseCount; ++k) {
    const auto phase = static_cast<TeamPhase>(k);
    s << std::left << std::setw(17) << teamPhaseName(phase) << std::right;
    for (int t = 0; t < threads; ++t) {
      const double sec = report.seconds[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
      s << std::setw(11) << std::setprecision(2) << perStepUs(sec, report.steps) << std::setw(7)
        << std::setprecision(1) << sharePercent(sec, report.threadSeconds(t)) << "%";
    }
    s << "\n";
  }
  s << std::left << std::setw(17) << "all" << std::right;
  for (int t = 0; t < threads; ++t)
    s << std::setw(11) << std::setprecision(2) << perStepUs(report.threadSeconds(t), report.steps) << std::setw(8) << "";
  s << "\n";
  return s.str();
}

void writePhaseTimesCsv(const PhaseTimesReport& report, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    f << "phase,thread,seconds,us_per_step,share_percent\n" << std::setprecision(9);
    for (std::size_t t = 0; t < report.seconds.size(); ++t)
      for (int k = 0; k < kTeamPhaseCount; ++k) {
        const double sec = report.seconds[t][static_cast<std::size_t>(k)];
        f << teamPhaseName(static_cast<TeamPhase>(k)) << ',' << t << ',' << sec << ','
          << perStepUs(sec, report.steps) << ',' << sharePercent(sec, report.threadSeconds(static_cast<int>(t)))
          << '\n';
      }
    if (!f.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

void PhaseClock::size(int threads) {
  if (enabled_ && slots_.size() < static_cast<std::size_t>(threads)) slots_.resize(static_cast<std::size_t>(threads));
}

void PhaseClock::restart(int t) { slots_[static_cast<std::size_t>(t)].last = Clock::now(); }

void PhaseClock::book(int t, TeamPhase phase) {
  Slot& slot = slots_[static_cast<std::size_t>(t)];
  const Clock::time_point now = Clock::now();
  slot.seconds[static_cast<std::size_t>(phase)] += std::chrono::duration<double>(now - slot.last).count();
  slot.last = now;
}

PhaseTimesReport PhaseClock::report() const {
  PhaseTimesReport r;
  r.steps = steps_;
  for (const Slot& slot : slots_) r.seconds.push_back(slot.seconds);
  return r;
}

void PhaseClock::clear() {
  steps_ = 0;
  for (Slot& slot : slots_) slot.seconds = {};
}

}  // namespace chipdem
