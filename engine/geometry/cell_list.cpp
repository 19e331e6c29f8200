#include "engine/geometry/cell_list.h"

#include <algorithm>
#include <cmath>

namespace chipdem {

bool withinCutoff(const StaggeredVector<double>& x, const StaggeredVector<double>& y,
                  const StaggeredVector<double>& r, std::int32_t a, std::int32_t b, double extra) {
  const double dx = x[b] - x[a], dy = y[b] - y[a];
  const double reach = r[a] + r[b] + extra;
  return dx * dx + dy * dy < reach * reach;
}

void CellGrid::build(const StaggeredVector<double>& x, const StaggeredVector<double>& y,
                     const StaggeredVector<double>& radius, double cutoff_extra) {
  x_ = &x;
  y_ = &y;
  radius_ = &radius;
  cutoff_extra_ = cutoff_extra;
  const std::size_t n = x.size();
  cell_of_.resize(n);
  members_.resize(n);
  nx_ = ny_ = 0;
  start_.assign(1, 0);
  if (n == 0) return;
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const auto [y_lo, y_hi] = std::minmax_element(y.begin(), y.end());
  double cell = 2 * r_max + cutoff_extra;
  // Far-flung particles must not blow up the grid: grow cells until it holds <= 8N + 64 (a
  // chip flying off spans 8,700 cells of 1,644 discs in the default cut: with 4N its cells grew
  // 1.5 times and the search took 1.3 times as long).
  auto cellsAlong = [&](double extent) { return static_cast<long>(extent / cell) + 1; };
  while (static_cast<double>(cellsAlong(*x_hi - *x_lo)) * cellsAlong(*y_hi - *y_lo) > 8.0 * n + 64)
    cell *= 1.5;
  nx_ = cellsAlong(*x_hi - *x_lo);
  ny_ = cellsAlong(*y_hi - *y_lo);
  start_.assign(nx_ * ny_ + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const long cx = static_cast<long>((x[p] - *x_lo) / cell);
    const long cy = static_cast<long>((y[p] - *y_lo) / cell);
    cell_of_[p] = static_cast<std::int32_t>(cy * nx_ + cx);
    ++start_[cell_of_[p] + 1];
  }
  for (long c = 0; c < nx_ * ny_; ++c) start_[c + 1] += start_[c];
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t p = 0; p < n; ++p) members_[fill_[cell_of_[p]]++] = static_cast<std::int32_t>(p);
}

void CellGrid::neighboursAbove(std::int32_t p, std::vector<std::int32_t>& found) const {
  found.clear();
  const long cx = cell_of_[p] % nx_, cy = cell_of_[p] / nx_;
  for (long oy = std::max(0L, cy - 1); oy <= std::min(ny_ - 1, cy + 1); ++oy)
    for (long ox = std::max(0L, cx - 1); ox <= std::min(nx_ - 1, cx + 1); ++ox) {
      const long c = oy * nx_ + ox;
      for (std::int32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::int32_t q = members_[k];
        if (q > p && withinCutoff(*x_, *y_, *radius_, p, q, cutoff_extra_)) found.push_back(q);
      }
    }
  std::sort(found.begin(), found.end());
}

std::vector<CandidatePair> findPairsLinkedCell(const StaggeredVector<double>& x,
                                               const StaggeredVector<double>& y,
                                               const StaggeredVector<double>& radius,
                                               double cutoff_extra, const PairFilter& keep) {
  std::vector<CandidatePair> pairs;
  CellGrid grid;
  grid.build(x, y, radius, cutoff_extra);
  std::vector<std::int32_t> scratch;
  const auto all = [&keep](std::int32_t a, std::int32_t b) { return !keep || keep(a, b); };
  grid.appendPairs(0, static_cast<long>(x.size()), all, pairs, scratch);
  return pairs;
}

std::vector<CandidatePair> findPairsBruteForce(const StaggeredVector<double>& x,
                                               const StaggeredVector<double>& y,
                                               const StaggeredVector<double>& radius,
                                               double cutoff_extra) {
  std::vector<CandidatePair> pairs;
  const auto n = static_cast<std::int32_t>(x.size());
  for (std::int32_t a = 0; a < n; ++a)
    for (std::int32_t b = a + 1; b < n; ++b)
      if (withinCutoff(x, y, radius, a, b, cutoff_extra)) pairs.push_back({a, b});
  return pairs;
}

}  // namespace chipdem
