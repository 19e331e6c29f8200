#include "studies/force_trace_measures.h"

#include <cmath>

namespace chipdem::studies {

namespace {

double meanOf(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? std::nan("") : sum / static_cast<double>(values.size());
}

}  // namespace

double contactShare(const std::vector<double>& cut_length_mm, const std::vector<double>& F_c, const SteadyWindow& window,
                    double threshold_share) {
  const std::vector<double> samples = inWindow(cut_length_mm, F_c, window);
  if (samples.empty()) return std::nan("");
  const double threshold = threshold_share * meanOf(samples);
  std::size_t loaded = 0;
  for (double f : samples) loaded += f > threshold;
  return static_cast<double>(loaded) / static_cast<double>(samples.size());
}

double LoadDrops::meanSpacingMm() const {
  if (peak_at_mm.size() < 2) return std::nan("");
  return (peak_at_mm.back() - peak_at_mm.front()) / static_cast<double>(peak_at_mm.size() - 1);
}

LoadDrops loadDrops(const std::vector<double>& cut_length_mm, const std::vector<double>& F_c, const SteadyWindow& window,
                    double drop_share) {
  LoadDrops drops;
  const std::vector<double> cut = inWindow(cut_length_mm, cut_length_mm, window), force = inWindow(cut_length_mm, F_c, window);
  const double mean = meanOf(force);
  if (!(mean > 0)) return drops;
  const double drop = drop_share * mean;
  bool rising = true;  // looking for a peak and the drop after it; else for the trough after a drop
  double extreme = force.empty() ? 0 : force.front(), extreme_at = cut.empty() ? 0 : cut.front();
  for (std::size_t k = 0; k < force.size(); ++k) {
    const double f = force[k];
    if (rising && f > extreme) {
      extreme = f, extreme_at = cut[k];
    } else if (rising && extreme - f > drop) {
      drops.peak_at_mm.push_back(extreme_at);
      rising = false, extreme = f;
    } else if (!rising && f < extreme) {
      extreme = f;
    } else if (!rising && f - extreme > drop) {
      rising = true, extreme = f, extreme_at = cut[k];
    }
  }
  drops.count = static_cast<int>(drops.peak_at_mm.size());
  return drops;
}

}  // namespace chipdem::studies
