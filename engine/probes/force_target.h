#pragma once
// When a cut's steady force is resolved: the rule that stops a cut once the batch-means standard
// error (steady_state.h) of both its steady means, F_c and F_t, is at most a target share of the
// mean, instead of running the whole cut length (probes.target_standard_error).
//
// The steady window of a cut that has reached cut length L is [f L, L] (f:
// probes.steady_state_start_fraction), as for a cut asked to be L long: a stopped cut reports what
// a cut of its length would. Before a stop may happen the window must
//  - span at least kMinWindowDepthsOfCut depths of cut, so each of the kUncertaintyBatches batches
//    covers 0.4 of a depth of cut: several of the chip-segment load cycles, whose spacing is a
//    tenth to two fifths of the depth of cut in the validation set, so the batch means are
//    nearly independent, which is what the estimator assumes; a batch of one segment would be
//    decided by that segment (at f = 0.4 the window then also starts 1.33 depths of cut into the
//    cut, past the entry where the first chip forms);
//  - hold at least kMinSamplesPerBatch samples per batch, so no batch mean rests on a handful of
//    samples (the estimator itself is defined from 2 per batch).
#include <string>
#include <vector>

#include "engine/probes/steady_state.h"

namespace chipdem {

constexpr double kMinWindowDepthsOfCut = 2.0;
constexpr long kMinSamplesPerBatch = 10;

struct ForceTarget {
  double standard_error_share = 0;   // of |mean|, for F_c and F_t both; 0: off (the cut runs to its end)
  double steady_start_fraction = 0.4;
  double depth_of_cut_mm = 0;
  double minWindowMm() const { return kMinWindowDepthsOfCut * depth_of_cut_mm; }
  long minSamples() const { return kMinSamplesPerBatch * kUncertaintyBatches; }
};

// The steady statistics of a cut that has reached `to_mm`, over [f to_mm, to_mm].
struct ForceResolution {
  double from_mm = 0, to_mm = 0;
  SeriesStats F_c, F_t;
  double sem_F_c = 0, sem_F_t = 0;  // batch-means standard errors; NaN when undefined
  // The larger of sem / |mean| for F_c and F_t (0 / 0 counts as 0); NaN when a sem is undefined.
  double sem_share = 0;
  bool minimum_met = false;  // the window is long enough and holds enough samples
  bool resolved = false;     // minimum_met and sem_share <= the target (never when the target is off)
};

// The window from the start fraction of `to_mm` to `to_mm`: the one place it is computed.
double steadyWindowFromMm(double steady_start_fraction, double to_mm);

// The statistics over the window [from_mm, to_mm], judged against the target.
ForceResolution forceResolution(const ForceTarget& target, const std::vector<double>& cut_length_mm,
                                const std::vector<double>& F_c, const std::vector<double>& F_t, double from_mm,
                                double to_mm);

// Judged at the last sample of the series (its cut length ends the window); not resolved for an
// empty series. Cheap while the minimum is not met or the target is off.
ForceResolution forceResolutionAtLastSample(const ForceTarget& target, const std::vector<double>& cut_length_mm,
                                            const std::vector<double>& F_c, const std::vector<double>& F_t);

// "steady force resolved to 9.6 % at 0.41 mm of cut (target 10 %)"
std::string describeResolvedStop(const ForceTarget& target, const ForceResolution& r);

}  // namespace chipdem
