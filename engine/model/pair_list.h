#pragma once
// Candidate contact pairs (Verlet list with a skin) and their tangential history: the pairs
// closer than the cut-off at the last list build that have no intact bond (the only ones that
// can touch; a bond's pair joins the list when the bond breaks). Pairs are sorted by (i, j),
// i < j, so history can be carried across rebuilds by a merge and the order never depends on
// the cell layout or the thread count.
#include <cstdint>
#include <vector>

namespace chipdem {

struct PairList {
  std::vector<std::int32_t> i, j;
  std::vector<std::int32_t> bond;      // the broken bond that joined the pair, -1 if none
  std::vector<double> spring;          // tangential spring xi, m
  std::vector<double> dashpot;         // of the normal law for the pair's masses, N s/m (derived)
  // The force on j of this step (i gets the opposite), N: only while some bond type fails on
  // the disc stress (discStress reads it), else empty. The contact phase adds every other
  // term straight into the discs' sums.
  std::vector<double> force_x, force_y;
  // Each disc's pairs: for particle p, entries [offset[p], offset[p+1]) of `incidence`, each
  // 2*k + (0 if p is i, 1 if p is j), k the pair, ascending.
  std::vector<std::int32_t> offset, incidence;
  bool has_cracks = false;  // some pair has a bond (broken): not every pair has the particles' law

  std::size_t size() const { return i.size(); }
  void resizeOutputs(bool forces);  // forces: keep each pair's force (the disc stress)
  void releaseOutputs();  // before a rebuild: peak memory
};

}  // namespace chipdem
