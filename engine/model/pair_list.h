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
  // Written by the contact phase each step, one entry per pair.
  std::vector<double> force_x, force_y;   // on j (i gets the opposite)
  std::vector<double> torque_i, torque_j;
  std::vector<double> damping_power;      // W
  std::vector<double> friction_work;      // J in this step
  // The gather index: for particle p, entries [offset[p], offset[p+1]) of `incidence`, each
  // 2*k + (0 if p is i, 1 if p is j), k the pair.
  std::vector<std::int32_t> offset, incidence;
  bool has_cracks = false;  // some pair has a bond (broken): not every pair has the particles' law

  std::size_t size() const { return i.size(); }
  void resizeOutputs();
  void releaseOutputs();  // before a rebuild: peak memory
};

}  // namespace chipdem
