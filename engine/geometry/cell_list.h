#pragma once
// Linked-cell search (as in the seed paper): bins particles into square cells no smaller than
// the cut-off and reports every pair i < j closer than the cut-off, sorted by (i, j).
#include <cstdint>
#include <vector>

namespace chipdem {

struct CandidatePair {
  std::int32_t i, j;
};

// `cutoff_extra`: pairs with |x_i - x_j| < r_i + r_j + cutoff_extra are reported.
std::vector<CandidatePair> findPairsLinkedCell(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& radius,
                                               double cutoff_extra);
// Reference O(N^2) search with the same contract (tests).
std::vector<CandidatePair> findPairsBruteForce(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& radius,
                                               double cutoff_extra);

}  // namespace chipdem
