#pragma once
// A barrier for the threads of one parallel region that waits without system calls. libgomp's
// barrier wakes its waiters with a futex call even when they spin (OMP_WAIT_POLICY=active),
// and a system call costs about 1 us on this project's virtual machines: three of them a step
// were ~5 % of a two-thread step of the default cut. Here the last thread to arrive bumps a
// generation counter that the others spin on; a waiter that has spun kSpinsBeforeYield times
// yields its core on each further check, so a team larger than the machine's cores still
// makes progress.
#include <atomic>

namespace chipdem {

class TeamBarrier {
 public:
  static constexpr int kSpinsBeforeYield = 4000;  // about 10-30 us of pause instructions

  // By every thread of a team of `threads`: returns once all have called it. Every write
  // before the call is visible to every thread after it. Each wait ends with the count back
  // at zero, so one barrier serves any sequence of teams.
  void wait(int threads);

 private:
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

}  // namespace chipdem
