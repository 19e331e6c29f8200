#include "engine/team/team_barrier.h"

#include <thread>

namespace chipdem {

namespace {
inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
}  // namespace

void TeamBarrier::wait(int threads) {
  if (threads <= 1) return;
  // Read before arriving (the arrival's release orders it): the generation this wait ends.
  const unsigned generation = generation_.load(std::memory_order_relaxed);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads - 1) {
    arrived_.store(0, std::memory_order_relaxed);  // before the release: no waiter reads it sooner
    generation_.store(generation + 1, std::memory_order_release);
    return;
  }
  for (int spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins) {
    if (spins < kSpinsBeforeYield) cpuRelax();
    else std::this_thread::yield();
  }
}

}  // namespace chipdem
