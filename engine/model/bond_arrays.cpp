#include "engine/model/bond_arrays.h"

#include <algorithm>
#include <cmath>

namespace chipdem {

const char* bondTypeName(BondType t) {
  switch (t) {
    case BondType::Fibre: return "fibre";
    case BondType::Matrix: return "matrix";
    case BondType::Interface: return "interface";
  }
  return "?";
}

std::size_t BondArrays::add(std::int32_t a, std::int32_t b, BondType t, double length,
                            double dir_x, double dir_y) {
  i.push_back(a);
  j.push_back(b);
  type.push_back(static_cast<std::uint8_t>(t));
  rest_length.push_back(length);
  rest_dir_x.push_back(dir_x);
  rest_dir_y.push_back(dir_y);
  broken.push_back(0);
  peak_failure_index.push_back(0.0);
  return i.size() - 1;
}

namespace {
long failureOf(const std::vector<std::int32_t>& failed, std::size_t k) {
  const auto at = std::find(failed.begin(), failed.end(), static_cast<std::int32_t>(k));
  return at == failed.end() ? -1 : at - failed.begin();
}
}  // namespace

FailureMode BondArrays::failureMode(std::size_t k) const {
  const long e = failureOf(failed_bond, k);
  return e < 0 ? FailureMode::Intact : static_cast<FailureMode>(failed_mode[e]);
}

double BondArrays::brokenTime(std::size_t k) const {
  const long e = failureOf(failed_bond, k);
  return e < 0 ? std::numeric_limits<double>::quiet_NaN() : failed_time[e];
}

void BondArrays::addFailure(std::int32_t k, FailureMode mode, double time) {
  failed_bond.push_back(k);
  failed_mode.push_back(static_cast<std::uint8_t>(mode));
  failed_time.push_back(time);
}

}  // namespace chipdem
