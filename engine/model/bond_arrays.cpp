#include "engine/model/bond_arrays.h"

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
  failure_mode.push_back(0);
  broken_time.push_back(std::numeric_limits<double>::quiet_NaN());
  for (auto* v : {&peak_failure_index, &softening_dissipated})
    v->push_back(0.0);
  return i.size() - 1;
}

}  // namespace chipdem
