#include "engine/specimen/lattice_builder.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace chipdem {

bool isFibreRow(long row, double vf) {
  return std::floor((row + 1) * vf + 1e-9) > std::floor(row * vf + 1e-9);
}

BondType bondTypeFor(ParticleKind a, ParticleKind b, bool along_row) {
  const bool fa = a == ParticleKind::Fibre, fb = b == ParticleKind::Fibre;
  if (fa && fb) return along_row ? BondType::Fibre : BondType::Interface;
  if (fa != fb) return BondType::Interface;
  return BondType::Matrix;
}

namespace {

struct LatticeIndex {
  long col, row;
  bool operator==(const LatticeIndex& o) const { return col == o.col && row == o.row; }
};
struct LatticeIndexHash {
  std::size_t operator()(const LatticeIndex& k) const {
    return std::hash<long>()(k.col * 1000003L + k.row);
  }
};

}  // namespace

namespace {

// Which sides a lattice site outside the workpiece lies beyond (bottom, ahead, behind).
struct Beyond {
  bool bottom, ahead, behind;
};

}  // namespace

LatticeSides buildLattice(const LatticeSpec& s, World& world) {
  const double d = s.disc_diameter, r = 0.5 * d, h = d * std::sqrt(3.0) / 2.0;
  const Vec2 along(std::cos(s.fibre_orientation_rad), std::sin(s.fibre_orientation_rad));
  const Vec2 across = perp(along);
  world.fibre_direction = along;
  // Lattice coordinates (u along the fibre, v across) of the region's corners bound the rows
  // and columns to visit. The lattice origin sits at (0, 0), where the cut begins.
  double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300;
  const double x0 = -s.floor_behind;
  for (const Vec2& c : {Vec2(x0, s.base), Vec2(s.width, s.base), Vec2(x0, s.height), Vec2(s.width, s.height)}) {
    u_lo = std::min(u_lo, c.dot(along));
    u_hi = std::max(u_hi, c.dot(along));
    v_lo = std::min(v_lo, c.dot(across));
    v_hi = std::max(v_hi, c.dot(across));
  }
  const long row_lo = static_cast<long>(std::floor(v_lo / h)) - 1;
  const long row_hi = static_cast<long>(std::ceil(v_hi / h)) + 1;
  const long col_lo = static_cast<long>(std::floor(u_lo / d)) - 2;
  const long col_hi = static_cast<long>(std::ceil(u_hi / d)) + 2;
  const double eps = 1e-9 * d;
  // Keep discs whose centre lies at least a radius inside the rectangle's bottom/right/left
  // and below the free surface, so the faces are flat to within the lattice roughness.
  const auto beyond = [&](const Vec2& c) {
    return Beyond{c.y() < s.base + r - eps, c.x() > s.width - r + eps, c.x() < x0 + r - eps};
  };
  const auto inside = [&](const Vec2& c) {
    const double rise = s.entry_ramp > 0 ? std::clamp(c.x() / s.entry_ramp, 0.0, 1.0) : 1.0;
    const double top = c.x() < r - eps ? s.floor_height : s.floor_height + rise * (s.height - s.floor_height);
    const Beyond b = beyond(c);
    return !b.bottom && !b.ahead && !b.behind && c.y() <= top - r + eps;
  };
  ParticleArrays& p = world.particles;
  std::unordered_map<LatticeIndex, std::int32_t, LatticeIndexHash> index;
  auto centre = [&](long col, long row) {
    const double u = (col + 0.5 * (row & 1)) * d;
    return Vec2(u * along + (row * h) * across);
  };
  const auto clamped = [&](const Vec2& c) {
    return (s.bottom == SideKind::Clamped && c.y() < s.base + s.clamp_band) ||
           (s.ahead == SideKind::Clamped && c.x() > s.width - s.clamp_band) ||
           (s.behind == SideKind::Clamped && c.x() < x0 + s.clamp_band);
  };
  for (long row = row_lo; row <= row_hi; ++row) {
    const bool fibre = isFibreRow(row, s.fibre_volume_fraction);
    for (long col = col_lo; col <= col_hi; ++col) {
      const Vec2 c = centre(col, row);
      if (!inside(c)) continue;
      const auto id = p.add(c.x(), c.y(), r, fibre ? s.fibre_density : s.matrix_density,
                            s.thickness, fibre ? ParticleKind::Fibre : ParticleKind::Matrix);
      index[{col, row}] = static_cast<std::int32_t>(id);
      if (clamped(c)) p.setClamped(id, true);
    }
  }
  // Bonds to the +col neighbour and the two neighbours in the next row, each pair once; the
  // sides' discs from the neighbours missing across them.
  auto link = [&](std::int32_t a, std::int32_t b, bool along_row) {
    const Vec2 dir = Vec2(p.x[b] - p.x[a], p.y[b] - p.y[a]);
    const double len = dir.norm();
    const BondType t = bondTypeFor(static_cast<ParticleKind>(p.kind[a]),
                                   static_cast<ParticleKind>(p.kind[b]), along_row);
    world.bonds.add(a, b, t, len, dir.x() / len, dir.y() / len);
  };
  LatticeSides sides;
  sides.bottom.outward = Vec2(0, -1);
  sides.ahead.outward = Vec2(1, 0);
  sides.behind.outward = Vec2(-1, 0);
  for (long row = row_lo; row <= row_hi; ++row)
    for (long col = col_lo; col <= col_hi; ++col) {
      const auto self = index.find({col, row});
      if (self == index.end()) continue;
      const long shift = (row & 1) ? 0 : -1;  // next- and previous-row neighbours: cols col+shift, col+shift+1
      const LatticeIndex neighbours[6] = {{col + 1, row},         {col + shift, row + 1},
                                          {col + shift + 1, row + 1}, {col - 1, row},
                                          {col + shift, row - 1}, {col + shift + 1, row - 1}};
      for (int k = 0; k < 6; ++k) {
        const LatticeIndex& at = neighbours[k];
        const auto other = index.find(at);
        if (other != index.end()) {
          if (k < 3) link(self->second, other->second, k == 0);
          continue;
        }
        // A bond the side cuts: the one this disc would have with the missing neighbour.
        const Vec2 c = centre(at.col, at.row), from(p.x[self->second], p.y[self->second]);
        const Beyond b = beyond(c);
        const ParticleKind missing = isFibreRow(at.row, s.fibre_volume_fraction) ? ParticleKind::Fibre : ParticleKind::Matrix;
        const BondType type = bondTypeFor(static_cast<ParticleKind>(p.kind[self->second]), missing, at.row == row);
        for (BoundarySide* side : {b.bottom ? &sides.bottom : nullptr, b.ahead ? &sides.ahead : nullptr,
                                   b.behind ? &sides.behind : nullptr})
          if (side) {
            side->discs.push_back(self->second);
            side->directions.push_back((c - from).normalized());
            side->types.push_back(type);
          }
      }
    }
  return sides;
}

}  // namespace chipdem
