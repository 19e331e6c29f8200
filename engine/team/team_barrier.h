#pragma once
// A barrier for the threads of one parallel region that waits without system calls. libgomp's
// barrier wakes its waiters with a futex call even when they spin (OMP_WAIT_POLICY=active),
// and a system call costs about 1 us on this project's virtual machines (bench_team: 1.40 us
// per barrier on two threads, 0.24 us for this one), against ~80 us of work per thread in a
// two-thread step of the default cut. Here the last thread to arrive bumps a
// generation counter that the others spin on; a waiter that has spun kSpinsBeforeYield times
// yields its core on each further check, so a team larger than the machine's cores still
// makes progress: two 2-thread runs at once on 2 cores reached 9.4 + 13.6 M particle-steps/s
// with 500 spins, 9.1 + 10.0 with 4,000 and 3.1 + 2.7 with libgomp's barrier (bonded lattice,
// 1,644 discs); alone, 500 and 4,000 measured the same.
#include <atomic>

namespace chipdem {

class TeamBarrier {
 public:
  static constexpr int kSpinsBeforeYield = 500;  // about 10 us of pause instructions here

  // By every thread of a team of `threads`: returns once all have called it. Every write
  // before the call is visible to every thread after it. Each wait ends with the count back
  // at zero, so one barrier serves any sequence of teams.
  void wait(int threads);

 private:
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

}  // namespace chipdem
