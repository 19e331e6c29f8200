#pragma once
// Where each thread's time goes in the step, phase by phase (`chipdem run --phase-times`,
// chipdem_bench_thread_pairs): the profile that shows what a second thread costs (its waits at
// the barriers, and work that grows when two cores share the discs' lines). Off by default; on,
// a mark is one steady_clock read (29 ns here; twelve a step: 0.3-0.5 % of a default-cut step).
#include <array>
#include <chrono>
#include <string>
#include <vector>

namespace chipdem {

// A thread's step in order; each phase is the time from the mark before it to its own.
enum class TeamPhase : int {
  Drift,          // the first half kick and the drift of the thread's discs
  DriftBarrier,   // waiting for the other threads' drifts
  ListUpdate,     // the list-update decision, and the rebuild when one is due
  Bonds,          // the thread's bonds: laws, failure rules, terms into the sums
  Contacts,       // the thread's contacts
  Tool,           // the tool's candidates of the thread's discs
  EarlyGather,    // the second half kick of the discs no other thread adds to
  ForceBarrier,   // waiting for the other threads' forces
  BrokenAndTool,  // the pairs of bonds broken in the step (with a barrier), the tool's sums
  LateGather,     // the second half kick of the discs other threads added to
  EndBarrier,     // waiting for the other threads' late gathers
  BetweenSteps,   // on thread 0: the step's serial end and the next one's start (others wait)
  Count
};
inline constexpr int kTeamPhaseCount = static_cast<int>(TeamPhase::Count);
const char* teamPhaseName(TeamPhase phase);  // lower-case, hyphenated

// Seconds per thread and phase, summed over the steps timed.
struct PhaseTimesReport {
  long steps = 0;
  std::vector<std::array<double, kTeamPhaseCount>> seconds;  // [thread][phase]
  double threadSeconds(int t) const;  // all phases of thread t
  double usPerStep(int t, TeamPhase phase) const;  // microseconds a step, 0 before any step
};

// A table for the terminal: per phase, each thread's microseconds per step and share of its time.
std::string formatPhaseTimes(const PhaseTimesReport& report);
// The same as CSV (phase,thread,seconds,us_per_step,share_percent), written to path + ".tmp"
// and renamed into place; throws std::runtime_error naming the file when it cannot be written.
void writePhaseTimesCsv(const PhaseTimesReport& report, const std::string& path);

// One clock per thread, each a cache line apart (the threads mark concurrently).
class PhaseClock {
 public:
  void enable(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }
  void size(int threads);       // before a team starts: one slot per thread
  void start(int t) {  // thread t's next phase begins now
    if (enabled_) restart(t);
  }
  void mark(int t, TeamPhase phase) {  // thread t's time since its last start or mark to `phase`
    if (enabled_) book(t, phase);
  }
  void countStep() {
    if (enabled_) ++steps_;
  }
  PhaseTimesReport report() const;
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  struct alignas(64) Slot {
    Clock::time_point last{};
    std::array<double, kTeamPhaseCount> seconds{};
  };
  void restart(int t);
  void book(int t, TeamPhase phase);
  bool enabled_ = false;
  long steps_ = 0;
  std::vector<Slot> slots_;
};

}  // namespace chipdem
