#include "engine/geometry/cell_list.h"

#include <algorithm>
#include <cmath>

namespace chipdem {

bool withinCutoff(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>& r, std::int32_t a, std::int32_t b, double extra) {
  const double dx = x[b] - x[a], dy = y[b] - y[a];
  const double reach = r[a] + r[b] + extra;
  return dx * dx + dy * dy < reach * reach;
}

std::vector<CandidatePair> findPairsLinkedCell(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& radius,
                                               double cutoff_extra, const PairFilter& keep) {
  const std::size_t n = x.size();
  std::vector<CandidatePair> pairs;
  if (n < 2) return pairs;
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const auto [y_lo, y_hi] = std::minmax_element(y.begin(), y.end());
  double cell = 2 * r_max + cutoff_extra;
  // Far-flung particles must not blow up the grid: grow cells until it holds <= 4N + 64.
  auto cellsAlong = [&](double extent) { return static_cast<long>(extent / cell) + 1; };
  while (static_cast<double>(cellsAlong(*x_hi - *x_lo)) * cellsAlong(*y_hi - *y_lo) >
         4.0 * n + 64)
    cell *= 1.5;
  const long nx = cellsAlong(*x_hi - *x_lo), ny = cellsAlong(*y_hi - *y_lo);
  // Counting sort of particles into cells (CSR), deterministic.
  std::vector<std::int32_t> cell_of(n), start(nx * ny + 1, 0), members(n);
  for (std::size_t p = 0; p < n; ++p) {
    const long cx = static_cast<long>((x[p] - *x_lo) / cell);
    const long cy = static_cast<long>((y[p] - *y_lo) / cell);
    cell_of[p] = static_cast<std::int32_t>(cy * nx + cx);
    ++start[cell_of[p] + 1];
  }
  for (long c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t p = 0; p < n; ++p) members[fill[cell_of[p]]++] = static_cast<std::int32_t>(p);

  std::vector<std::int32_t> found;
  for (std::size_t p = 0; p < n; ++p) {
    const long cx = cell_of[p] % nx, cy = cell_of[p] / nx;
    found.clear();
    for (long oy = std::max(0L, cy - 1); oy <= std::min(ny - 1, cy + 1); ++oy)
      for (long ox = std::max(0L, cx - 1); ox <= std::min(nx - 1, cx + 1); ++ox) {
        const long c = oy * nx + ox;
        for (std::int32_t k = start[c]; k < start[c + 1]; ++k) {
          const std::int32_t q = members[k];
          if (q > static_cast<std::int32_t>(p) &&
              withinCutoff(x, y, radius, static_cast<std::int32_t>(p), q, cutoff_extra))
            found.push_back(q);
        }
      }
    std::sort(found.begin(), found.end());
    for (std::int32_t q : found)
      if (!keep || keep(static_cast<std::int32_t>(p), q)) pairs.push_back({static_cast<std::int32_t>(p), q});
  }
  return pairs;
}

std::vector<CandidatePair> findPairsBruteForce(const std::vector<double>& x,
                                               const std::vector<double>& y,
                                               const std::vector<double>& radius,
                                               double cutoff_extra) {
  std::vector<CandidatePair> pairs;
  const auto n = static_cast<std::int32_t>(x.size());
  for (std::int32_t a = 0; a < n; ++a)
    for (std::int32_t b = a + 1; b < n; ++b)
      if (withinCutoff(x, y, radius, a, b, cutoff_extra)) pairs.push_back({a, b});
  return pairs;
}

}  // namespace chipdem
