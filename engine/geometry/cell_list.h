#pragma once
// Linked-cell search (as in the seed paper): bins particles into square cells no smaller than
// the cut-off and reports every pair i < j closer than the cut-off, sorted by (i, j).
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/model/staggered_allocator.h"

namespace chipdem {

struct CandidatePair {
  std::int32_t i, j;
};

// Pairs closer than the cut-off: |x_b - x_a| < r_a + r_b + cutoff_extra (a < b), in these
// exact operations, so a pair tested later with the same positions gets the same answer.
bool withinCutoff(const StaggeredVector<double>& x, const StaggeredVector<double>& y,
                  const StaggeredVector<double>& radius, std::int32_t a, std::int32_t b,
                  double cutoff_extra);

// The cells of one search, built once and then read by any number of threads: each asks for the
// pairs of its own range of particles, and the ranges' pairs in range order are the whole
// search's, whatever the split.
class CellGrid {
 public:
  // Bins the particles; the grid reads these arrays (which must outlive the queries) as they are now.
  void build(const StaggeredVector<double>& x, const StaggeredVector<double>& y,
             const StaggeredVector<double>& radius, double cutoff_extra);
  // Appends to `out` the pairs (p, q), lo <= p < hi, p < q, within the cut-off for which
  // keep(p, q) holds, sorted by (p, q). `scratch` is the caller's (one per thread).
  template <class Keep>
  void appendPairs(long lo, long hi, const Keep& keep, std::vector<CandidatePair>& out,
                   std::vector<std::int32_t>& scratch) const {
    for (long p = lo; p < hi; ++p) {
      neighboursAbove(static_cast<std::int32_t>(p), scratch);
      for (const std::int32_t q : scratch)
        if (keep(static_cast<std::int32_t>(p), q)) out.push_back({static_cast<std::int32_t>(p), q});
    }
  }

 private:
  // The particles q > p within the cut-off of p, ascending, into `found`.
  void neighboursAbove(std::int32_t p, std::vector<std::int32_t>& found) const;

  const StaggeredVector<double>* x_ = nullptr;
  const StaggeredVector<double>* y_ = nullptr;
  const StaggeredVector<double>* radius_ = nullptr;
  double cutoff_extra_ = 0;
  long nx_ = 0, ny_ = 0;
  // Counting sort of the particles into cells (CSR): cell c holds members_[start_[c] .. start_[c+1]).
  std::vector<std::int32_t> cell_of_, start_, members_, fill_;
};

// Every pair within the cut-off for which `keep(i, j)` holds (all of them without `keep`).
using PairFilter = std::function<bool(std::int32_t, std::int32_t)>;
std::vector<CandidatePair> findPairsLinkedCell(const StaggeredVector<double>& x,
                                               const StaggeredVector<double>& y,
                                               const StaggeredVector<double>& radius,
                                               double cutoff_extra, const PairFilter& keep = {});
// Reference O(N^2) search with the same contract (tests).
std::vector<CandidatePair> findPairsBruteForce(const StaggeredVector<double>& x,
                                               const StaggeredVector<double>& y,
                                               const StaggeredVector<double>& radius,
                                               double cutoff_extra);

}  // namespace chipdem
