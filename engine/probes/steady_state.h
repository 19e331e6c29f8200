#pragma once
// Statistics of a force series over the steady part of a cut: its mean and standard deviation,
// and the standard error of its mean by batch means.
#include <vector>

namespace chipdem {

struct SeriesStats {
  double mean = 0, std_dev = 0;
  long samples = 0;
};

// Samples whose cut length lies in [from, to] (inclusive).
SeriesStats steadyStats(const std::vector<double>& cut_length, const std::vector<double>& values,
                        double from, double to);

// The statistical uncertainty of a steady-state force mean. Cutting forces come in bursts (a
// chip segment loads the tool, breaks off, the tool cuts air), so successive samples are far
// from independent and std / sqrt(n) would understate it: batch means over contiguous blocks
// of the window do not assume independence within a block.
constexpr int kUncertaintyBatches = 5;

// Standard error of the mean of `values` over the samples with cut_length in [from, to]: the
// window split into `batches` contiguous blocks of equal count (the remainder dropped from the
// end), std (n - 1) of the block means / sqrt(batches). NaN with fewer samples than 2 per block.
double batchMeansStandardError(const std::vector<double>& cut_length, const std::vector<double>& values, double from,
                               double to, int batches = kUncertaintyBatches);

}  // namespace chipdem
