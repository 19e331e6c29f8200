#include "engine/probes/steady_state.h"

#include <cmath>

namespace chipdem {

SeriesStats steadyStats(const std::vector<double>& cut_length, const std::vector<double>& values,
                        double from, double to) {
  SeriesStats s;
  double sum = 0, sum_sq = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (cut_length[k] < from || cut_length[k] > to) continue;
    sum += values[k];
    ++s.samples;
  }
  if (s.samples == 0) return s;
  s.mean = sum / s.samples;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (cut_length[k] >= from && cut_length[k] <= to)
      sum_sq += (values[k] - s.mean) * (values[k] - s.mean);
  s.std_dev = s.samples > 1 ? std::sqrt(sum_sq / (s.samples - 1)) : 0.0;
  return s;
}

}  // namespace chipdem
