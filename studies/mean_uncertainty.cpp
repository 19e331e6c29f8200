#include "studies/mean_uncertainty.h"

#include <cmath>

#include "studies/steady_window.h"

namespace chipdem::studies {

double batchMeansStandardError(const std::vector<double>& cut_length, const std::vector<double>& values, double from,
                               double to, int batches) {
  const std::vector<double> window = inWindow(cut_length, values, SteadyWindow{from, to});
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

}  // namespace chipdem::studies
