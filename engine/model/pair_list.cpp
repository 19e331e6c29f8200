#include "engine/model/pair_list.h"

namespace chipdem {

void PairList::resizeOutputs() {
  const std::size_t n = size();
  for (auto* v : {&force_x, &force_y, &torque_i, &torque_j, &damping_power, &friction_work})
    v->assign(n, 0.0);
}

void PairList::releaseOutputs() {
  for (auto* v : {&force_x, &force_y, &torque_i, &torque_j, &damping_power, &friction_work})
    *v = {};
  offset = {};
  incidence = {};
}

}  // namespace chipdem
