#include "engine/model/pair_list.h"

namespace chipdem {

void PairList::resizeOutputs(bool forces) {
  const std::size_t n = forces ? size() : 0;
  for (auto* v : {&force_x, &force_y}) v->assign(n, 0.0);
}

void PairList::releaseOutputs() {
  for (auto* v : {&force_x, &force_y}) *v = {};
  offset = {};
  incidence = {};
}

}  // namespace chipdem
