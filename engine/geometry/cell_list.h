#pragma once
// Linked-cell search (as in the seed paper): bins particles into square cells no smaller than
// the cut-off and reports every pair i < j closer than the cut-off, sorted by (i, j).
#include <cstdint>
#include <functional>
#include <vector>

namespace chipdem {

struct CandidatePair {
  std::int32_t i, j;
};

// Pairs closer than the cut-off: |x_b - x_a| < r_a + r_b + cutoff_extra (a < b), in these
// exact operations, so a pair tested later with the same positions gets the same answer.
bool withinCutoff(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>& radius, std::int32_t a, std::int32_t b,
                  double cutoff_extra);

// Every pair within the cut-off for which `keep(i, j)` holds (all of them without `keep`).
using PairFilter = std::function<bool(std::int32_t, std::int32_t)>;
std::vector<CandidatePair> findPairsLinkedCell(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& radius,
                                               double cutoff_extra, const PairFilter& keep = {});
// Reference O(N^2) search with the same contract (tests).
std::vector<CandidatePair> findPairsBruteForce(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& radius,
                                               double cutoff_extra);

}  // namespace chipdem
