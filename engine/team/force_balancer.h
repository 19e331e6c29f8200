#pragma once
// Where the team splits the bonds (and with them the pairs) between its threads. The force
// phase's threads meet at a barrier, so the slowest sets the pace: an equal count of bonds is
// not an equal load (thread 0 also has the tool, contacts crowd in the chip, one core of a
// shared machine may run slower). After each step the split moves toward equal times (of the
// forces and early gather: Simulation::forcesInRegion), from
// each thread's measured rate. Any split gives the same sums (each disc's terms are added in
// bond order, then pair order, whoever adds them), so this changes only the speed.
#include <vector>

namespace chipdem {

class ForceBalancer {
 public:
  // [lo, hi) of n items for thread t of a team of `threads`; the equal split until rates
  // are known for that team size.
  void chunkOf(long n, int t, int threads, long& lo, long& hi) const;
  // After a step of `threads` threads, each thread's share of it cost seconds[t].
  void update(int threads, const std::vector<double>& seconds);

 private:
  int threads_ = 0;              // team size the bounds are for
  std::vector<double> bounds_;   // threads_ + 1 fractions from 0 to 1, ascending
  std::vector<double> rate_, target_, share_;  // scratch of update
  std::vector<char> held_;
};

}  // namespace chipdem
