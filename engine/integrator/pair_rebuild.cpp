// The contact list's rebuild, split so that a team shares it: thread 0 bins the discs, each
// thread finds the pairs of its own discs (the search is most of the rebuild's time) and looks
// up their bond, spring and dashpot, and thread 0 joins the parts in thread order. Each part
// holds the pairs of a range of discs in (i, j) order, so the joined list is the same for any
// split and thread count. Done by thread 0 alone, the rebuild kept the other threads waiting
// 2.1-2.4 us a step (350-450 us every ~170 steps, 1,644 discs): 3 % of a two-thread step. Shared
// (and with the grid's finer cells, cell_list.cpp) it takes 200-230 us.
#include <algorithm>
#include <exception>

#include "engine/integrator/simulation.h"

namespace chipdem {

void Simulation::rebuildPairs() {
  sizeThreadScratch();
  beginPairRebuild();
  findPairsOfDiscs(thread_[0].pair_part, 0, static_cast<long>(w_.particles.size()));
  finishPairRebuild(1);
}

// In a team, after the drift barrier of a step whose lists are out of date; every thread
// calls it. A failure (the outflow boundary's, or memory) is left in shared.failure.
void Simulation::rebuildListsInTeam(int t, int threads, ListUpdate update, StepShared& shared) {
  const auto onThreadZero = [&](auto&& fn) {
    if (t != 0) return;
    try {
      fn();
    } catch (...) {
      shared.failure = std::current_exception();
    }
  };
  if (update.pairs) {
    onThreadZero([&] {
      takeOutDiscsOutside();
      beginPairRebuild();
    });
    team_barrier_.wait(threads);
    if (shared.failure) return;  // every thread reads it after the barrier: the same branch
    long lo, hi;
    pairSearchRange(t, threads, lo, hi);
    PairRebuildPart& part = thread_[t].pair_part;
    try {
      findPairsOfDiscs(part, lo, hi);
    } catch (...) {
      part.failure = std::current_exception();
    }
    team_barrier_.wait(threads);
    onThreadZero([&] { finishPairRebuild(threads); });
  }
  onThreadZero([&] {
    if (update.tool && !shared.failure) rebuildToolCandidates();  // only thread 0 writes `failure` here
  });
  team_barrier_.wait(threads);  // every thread sees the new lists and the failure
}

// Thread t's discs for the search: its force-phase discs while every disc is awake (so that
// its pairs are found where its discs' lines are), an equal share of all discs otherwise.
void Simulation::pairSearchRange(int t, int threads, long& lo, long& hi) const {
  const long n = static_cast<long>(w_.particles.size());
  if (active_.all) {
    discChunkOf(t, threads, lo, hi);
    return;
  }
  lo = n * t / threads;
  hi = n * (t + 1) / threads;
}

void Simulation::beginPairRebuild() {
  const ParticleArrays& p = w_.particles;
  // Peak memory: only the old list's pairs and springs are needed from here on.
  w_.pairs.releaseOutputs();
  pair_grid_.build(p.x, p.y, p.radius, params_.skin);
}

// The pairs of discs [lo, hi) and what they carry: the bond between them, the spring they had
// in the old list (which is sorted by i, so its pairs of these discs start at lower_bound(lo)).
void Simulation::findPairsOfDiscs(PairRebuildPart& part, long lo, long hi) const {
  const ParticleArrays& p = w_.particles;
  const PairList& old = w_.pairs;
  part.found.clear();
  part.failure = nullptr;
  // Bonded pairs never touch: they join the list when their bond breaks. Discs gone through
  // the outflow boundary touch nothing.
  const auto keep = [this, &p](std::int32_t a, std::int32_t b) {
    if (p.asleep[a] == kLeftDomain || p.asleep[b] == kLeftDomain) return false;
    const std::int32_t bond = bondBetween(a, b);
    return bond < 0 || w_.bonds.broken[bond];
  };
  pair_grid_.appendPairs(lo, hi, keep, part.found, part.neighbours);
  const std::size_t m = part.found.size();
  part.bond.resize(m);
  part.spring.resize(m);
  part.dashpot.resize(m);
  auto o = static_cast<std::size_t>(std::lower_bound(old.i.begin(), old.i.end(), static_cast<std::int32_t>(lo)) -
                                    old.i.begin());
  for (std::size_t k = 0; k < m; ++k) {
    const auto a = part.found[k].i, b = part.found[k].j;
    while (o < old.size() && (old.i[o] < a || (old.i[o] == a && old.j[o] < b))) ++o;
    part.spring[k] = o < old.size() && old.i[o] == a && old.j[o] == b ? old.spring[o] : 0.0;
    part.bond[k] = bondBetween(a, b);
    part.dashpot[k] = pairDashpot(a, b, part.bond[k]);
  }
}

// The parts of threads 0 .. threads-1 joined in thread order into the new list.
void Simulation::finishPairRebuild(int threads) {
  for (int t = 0; t < threads; ++t)
    if (thread_[t].pair_part.failure) std::rethrow_exception(thread_[t].pair_part.failure);
  std::size_t total = 0;
  for (int t = 0; t < threads; ++t) total += thread_[t].pair_part.found.size();
  w_.pairs = PairList{};  // peak memory: the parts hold the old springs now
  PairList next;
  next.i.reserve(total);
  next.j.reserve(total);
  next.bond.reserve(total);
  next.spring.reserve(total);
  next.dashpot.reserve(total);
  for (int t = 0; t < threads; ++t) {
    const PairRebuildPart& part = thread_[t].pair_part;
    for (const CandidatePair& q : part.found) {
      next.i.push_back(q.i);
      next.j.push_back(q.j);
    }
    next.bond.insert(next.bond.end(), part.bond.begin(), part.bond.end());
    next.spring.insert(next.spring.end(), part.spring.begin(), part.spring.end());
    next.dashpot.insert(next.dashpot.end(), part.dashpot.begin(), part.dashpot.end());
  }
  w_.pairs = std::move(next);
  const ParticleArrays& p = w_.particles;
  state_.x_at_build = p.x;
  state_.y_at_build = p.y;
  w_.pairs.resizeOutputs(disc_stress_);  // rewritten by every contact phase
  rebuildGatherIndex();
  sleeping_max_disp_sq_ = 0;
  ++state_.list_builds;
}

}  // namespace chipdem
