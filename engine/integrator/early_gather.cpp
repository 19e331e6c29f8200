// Which of a thread's discs it may gather before the force barrier. A thread's bonds and
// pairs have their disc i in its share or later (both lists are sorted by i, and j > i), so
// only the earlier threads add terms to its discs, and only up to the largest j of their
// bonds and pairs: the discs after that hold their complete sums once the thread's own force
// phase is done. Gathering them while the others still compute their forces fills the wait
// at the barrier (the thread holding the chip waited there 6 us a step of 77). Each disc's sum
// is added in the same order as before, so the results are unchanged.
#include <algorithm>

#include "engine/integrator/simulation.h"

namespace chipdem {

void Simulation::rebuildReaches() {
  const auto prefixMax = [](const auto& j, std::vector<std::int32_t>& reach) {
    reach.resize(j.size());
    std::int32_t most = -1;
    for (std::size_t k = 0; k < j.size(); ++k) reach[k] = most = std::max(most, j[k]);
  };
  prefixMax(w_.bonds.j, bond_reach_);
  prefixMax(w_.pairs.j, pair_reach_);
}

// The first position in [lo, hi) that no other thread adds terms to; hi when the thread broke
// a bond in this step (the pair that takes over from it gets its contact after the barrier)
// or there are external loads (their work is booked from the velocities after the drift
// barrier, on thread 0, while this thread may already kick).
long Simulation::earlyGatherStart(int t, int threads, long lo, long hi) const {
  if (lo >= hi || !thread_[t].broken.empty() || !w_.particles.external_loads.empty()) return hi;
  std::int32_t reach = -1;  // the last disc an earlier thread's bond or pair reaches
  if (t > 0) {
    const long m = static_cast<long>(active_.all ? w_.bonds.size() : active_.bonds.size());
    long bond_lo, bond_hi;
    balancer_.chunkOf(m, t, threads, bond_lo, bond_hi);
    // The earlier threads' bonds lie before this one's first bond in the list.
    const long first_bond = bond_lo < m ? (active_.all ? bond_lo : active_.bonds[bond_lo])
                                        : static_cast<long>(w_.bonds.size());
    if (first_bond > 0) reach = std::max(reach, bond_reach_[first_bond - 1]);
    const long n_pairs = static_cast<long>(active_.all ? w_.pairs.size() : active_.pairs.size());
    const long pair_lo = contactChunkStart(t, threads);
    const long first_pair = pair_lo < n_pairs ? (active_.all ? pair_lo : active_.pairs[pair_lo])
                                              : static_cast<long>(w_.pairs.size());
    if (first_pair > 0) reach = std::max(reach, pair_reach_[first_pair - 1]);
  }
  long a = lo, b = hi;  // the first position whose disc lies after `reach` (discs ascending)
  while (a < b) {
    const long mid = (a + b) / 2;
    if (activeParticle(mid) <= reach) a = mid + 1;
    else b = mid;
  }
  return a;
}

}  // namespace chipdem
