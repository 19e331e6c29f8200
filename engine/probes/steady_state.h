#pragma once
// Mean and standard deviation of a force series over the steady part of a cut.
#include <vector>

namespace chipdem {

struct SeriesStats {
  double mean = 0, std_dev = 0;
  long samples = 0;
};

// Samples whose cut length lies in [from, to] (inclusive).
SeriesStats steadyStats(const std::vector<double>& cut_length, const std::vector<double>& values,
                        double from, double to);

}  // namespace chipdem
