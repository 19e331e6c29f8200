#include "engine/probes/steady_state.h"

#include <cmath>

namespace chipdem {

namespace {

bool inside(double cut_length, double from, double to) { return cut_length >= from && cut_length <= to; }

}  // namespace

SeriesStats steadyStats(const std::vector<double>& cut_length, const std::vector<double>& values,
                        double from, double to) {
  SeriesStats s;
  double sum = 0, sum_sq = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!inside(cut_length[k], from, to)) continue;
    sum += values[k];
    ++s.samples;
  }
  if (s.samples == 0) return s;
  s.mean = sum / s.samples;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (inside(cut_length[k], from, to)) sum_sq += (values[k] - s.mean) * (values[k] - s.mean);
  s.std_dev = s.samples > 1 ? std::sqrt(sum_sq / (s.samples - 1)) : 0.0;
  return s;
}

double batchMeansStandardError(const std::vector<double>& cut_length, const std::vector<double>& values, double from,
                               double to, int batches) {
  std::vector<double> window;
  for (std::size_t k = 0; k < values.size() && k < cut_length.size(); ++k)
    if (inside(cut_length[k], from, to)) window.push_back(values[k]);
  const std::size_t per_batch = batches > 1 ? window.size() / static_cast<std::size_t>(batches) : 0;
  if (per_batch < 2) return std::nan("");
  std::vector<double> means(static_cast<std::size_t>(batches), 0.0);
  for (std::size_t b = 0; b < means.size(); ++b) {
    for (std::size_t k = 0; k < per_batch; ++k) means[b] += window[b * per_batch + k];
    means[b] /= static_cast<double>(per_batch);
  }
  double mean = 0;
  for (double m : means) mean += m;
  mean /= batches;
  double sum_sq = 0;
  for (double m : means) sum_sq += (m - mean) * (m - mean);
  return std::sqrt(sum_sq / (batches - 1)) / std::sqrt(static_cast<double>(batches));
}

}  // namespace chipdem
