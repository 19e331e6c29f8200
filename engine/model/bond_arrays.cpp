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

std::int32_t BondArrays::restGeometryIndex(double length, double dir_x, double dir_y) {
  const std::size_t searched = std::min(rest_geometries.size(), kSearchedRestGeometries);
  for (std::size_t e = 0; e < searched; ++e) {
    const RestGeometry& g = rest_geometries[e];
    if (std::abs(length - g.length) <= kSharedRestTolerance * g.length &&
        std::abs(dir_x - g.dir_x) <= kSharedRestTolerance && std::abs(dir_y - g.dir_y) <= kSharedRestTolerance)
      return static_cast<std::int32_t>(e);
  }
  rest_geometries.push_back({length, dir_x, dir_y});
  return static_cast<std::int32_t>(rest_geometries.size() - 1);
}

std::size_t BondArrays::add(std::int32_t a, std::int32_t b, BondType t, double length,
                            double dir_x, double dir_y) {
  i.push_back(a);
  j.push_back(b);
  type.push_back(static_cast<std::uint8_t>(t));
  rest_geometry.push_back(restGeometryIndex(length, dir_x, dir_y));
  broken.push_back(0);
  peak_failure_index.push_back(0.0);
  damage.push_back(0.0);
  crush_damage.push_back(0.0);
  face_set.push_back(0.0);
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

void BondArrays::addFailure(std::int32_t k, FailureMode mode, double time, const FailureCensus& census) {
  failed_bond.push_back(k);
  failed_mode.push_back(static_cast<std::uint8_t>(mode));
  failed_time.push_back(time);
  failed_axial_stress.push_back(census.axial_stress);
  failed_bending_stress.push_back(census.bending_stress);
  failed_damage.push_back(census.damage);
  failed_tool_dx.push_back(census.tool_dx);
  failed_tool_dy.push_back(census.tool_dy);
}

}  // namespace chipdem
