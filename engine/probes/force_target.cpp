#include "engine/probes/force_target.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace chipdem {

namespace {

double shareOfMean(double sem, double mean) {
  if (std::isnan(sem)) return sem;
  if (sem == 0) return 0;
  return sem / std::abs(mean);  // inf for a zero mean with noise
}

long samplesFrom(const std::vector<double>& cut_length_mm, double from_mm, double to_mm) {
  long n = 0;
  for (double c : cut_length_mm) n += c >= from_mm && c <= to_mm;
  return n;
}

std::string percent(double share) {
  std::ostringstream s;
  s.precision(share < 0.1 ? 2 : 3);
  s << 100 * share;
  return s.str();
}

}  // namespace

double steadyWindowFromMm(double steady_start_fraction, double to_mm) { return steady_start_fraction * to_mm; }

ForceResolution forceResolution(const ForceTarget& target, const std::vector<double>& cut_length_mm,
                                const std::vector<double>& F_c, const std::vector<double>& F_t, double from_mm,
                                double to_mm) {
  ForceResolution r;
  r.from_mm = from_mm;
  r.to_mm = to_mm;
  r.F_c = steadyStats(cut_length_mm, F_c, r.from_mm, r.to_mm);
  r.F_t = steadyStats(cut_length_mm, F_t, r.from_mm, r.to_mm);
  r.sem_F_c = batchMeansStandardError(cut_length_mm, F_c, r.from_mm, r.to_mm);
  r.sem_F_t = batchMeansStandardError(cut_length_mm, F_t, r.from_mm, r.to_mm);
  const double c = shareOfMean(r.sem_F_c, r.F_c.mean), t = shareOfMean(r.sem_F_t, r.F_t.mean);
  r.sem_share = std::isnan(c) || std::isnan(t) ? std::nan("") : std::max(c, t);
  r.minimum_met = r.to_mm - r.from_mm >= target.minWindowMm() && r.F_c.samples >= target.minSamples();
  r.resolved = target.standard_error_share > 0 && r.minimum_met && r.sem_share <= target.standard_error_share;
  return r;
}

ForceResolution forceResolutionAtLastSample(const ForceTarget& target, const std::vector<double>& cut_length_mm,
                                            const std::vector<double>& F_c, const std::vector<double>& F_t) {
  if (cut_length_mm.empty()) return {};
  const double to_mm = cut_length_mm.back();
  if (!(target.standard_error_share > 0)) return {};
  const double from_mm = steadyWindowFromMm(target.steady_start_fraction, to_mm);
  if (to_mm - from_mm < target.minWindowMm() || samplesFrom(cut_length_mm, from_mm, to_mm) < target.minSamples()) {
    ForceResolution r;
    r.from_mm = from_mm;
    r.to_mm = to_mm;
    return r;
  }
  return forceResolution(target, cut_length_mm, F_c, F_t, from_mm, to_mm);
}

std::string describeResolvedStop(const ForceTarget& target, const ForceResolution& r) {
  std::ostringstream s;
  s.precision(3);
  s << "steady force resolved to " << percent(r.sem_share) << " % at " << r.to_mm << " mm of cut (target "
    << percent(target.standard_error_share) << " % of the mean, F_c and F_t)";
  return s.str();
}

}  // namespace chipdem
