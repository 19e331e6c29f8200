#pragma once
// Measures of the cutting-force trace over the steady window (docs/validation.md):
// - contact share: the share of the samples in which F_c exceeds a given share of the window's
//   mean F_c (the tool is loaded, not cutting air between chip segments);
// - load drops: each chip segment loads the tool and breaks off, so F_c rises and falls in
//   cycles. A drop is counted when F_c falls from its highest value since the last counted drop
//   (or the window's start) by more than `drop_share` x the window's mean; the trace must then
//   rise by as much above its lowest value before the next drop can count (hysteresis, so noise
//   smaller than that counts nothing). The segments' length along the cut is the mean distance
//   between the peaks of successive drops.
#include <vector>

#include "studies/steady_window.h"

namespace chipdem::studies {

// NaN when the window holds no sample.
double contactShare(const std::vector<double>& cut_length_mm, const std::vector<double>& F_c, const SteadyWindow& window,
                    double threshold_share);

struct LoadDrops {
  int count = 0;
  std::vector<double> peak_at_mm;  // cut length of each drop's peak
  double meanSpacingMm() const;    // NaN below two drops
};

// No drops when the window's mean F_c is not positive.
LoadDrops loadDrops(const std::vector<double>& cut_length_mm, const std::vector<double>& F_c, const SteadyWindow& window,
                    double drop_share);

}  // namespace chipdem::studies
