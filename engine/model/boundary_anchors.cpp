#include "engine/model/boundary_anchors.h"

#include <algorithm>

namespace chipdem {

void BoundaryAnchors::add(std::int32_t i, double x, double y, const Sym2& z, const Sym2& k) {
  const auto at = std::lower_bound(disc.begin(), disc.end(), i);
  const auto pos = static_cast<std::size_t>(at - disc.begin());
  if (at == disc.end() || *at != i) {
    disc.insert(at, i);
    rest_x.insert(rest_x.begin() + pos, x);
    rest_y.insert(rest_y.begin() + pos, y);
    dashpot.insert(dashpot.begin() + pos, Sym2{});
    spring.insert(spring.begin() + pos, Sym2{});
    absorbed.insert(absorbed.begin() + pos, 0.0);
  }
  Sym2& d = dashpot[pos];
  d = {d.xx + z.xx, d.xy + z.xy, d.yy + z.yy};
  Sym2& s = spring[pos];
  s = {s.xx + k.xx, s.xy + k.xy, s.yy + k.yy};
}

}  // namespace chipdem
