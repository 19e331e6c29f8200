#include "engine/world/world.h"

#include <algorithm>
#include <cmath>

namespace chipdem {

void ContourAccumulator::reset(double s_lo, double s_hi, double width) {
  s_min = s_lo;
  bin_width = width;
  const auto n = static_cast<std::size_t>(std::ceil((s_hi - s_lo) / width));
  normal_impulse.assign(n, 0.0);
  tangential_impulse.assign(n, 0.0);
  friction_work.assign(n, 0.0);
}

void ContourAccumulator::add(double s, double normal_force, double tangential_force,
                             double work, double dt) {
  if (normal_impulse.empty()) return;
  const long k = std::clamp(static_cast<long>(std::floor((s - s_min) / bin_width)), 0L,
                            static_cast<long>(normal_impulse.size()) - 1);
  normal_impulse[k] += normal_force * dt;
  tangential_impulse[k] += std::abs(tangential_force) * dt;
  friction_work[k] += work;
}

void World::finaliseBonds() {
  const std::size_t n = particles.size();
  bond_offset.assign(n + 1, 0);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    ++bond_offset[bonds.i[b] + 1];
    ++bond_offset[bonds.j[b] + 1];
  }
  for (std::size_t p = 0; p < n; ++p) {
    particles.bonds_initial[p] = static_cast<std::uint8_t>(bond_offset[p + 1]);
    bond_offset[p + 1] += bond_offset[p];
  }
  bond_incidence.assign(bond_offset[n], 0);
  std::vector<std::int32_t> fill(bond_offset.begin(), bond_offset.end() - 1);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    bond_incidence[fill[bonds.i[b]]++] = static_cast<std::int32_t>(2 * b);
    bond_incidence[fill[bonds.j[b]]++] = static_cast<std::int32_t>(2 * b + 1);
  }
}

namespace {
// Overlap, in radii, up to which crack faces compact as softly as the broken bond.
constexpr double kCompactionOverlap = 0.25;
}  // namespace

void World::deriveCrackContacts() {
  for (int t = 0; t < kBondTypeCount; ++t) {
    const BeamSection& s = bonds.sections[t];
    ContactParams c = particle_contact;
    // Rest length of lattice bonds is the sum of the radii; take the first bond of the type.
    double length = 0;
    for (std::size_t k = 0; k < bonds.size() && length == 0; ++k)
      if (bonds.type[k] == t) length = bonds.rest(k).length;
    if (length > 0) {
      const double ratio = particle_contact.normal_stiffness > 0
                               ? particle_contact.tangential_stiffness / particle_contact.normal_stiffness
                               : 0.5;
      // As stiff as the bond in compression up to a quarter radius of overlap: a bond breaking
      // under compression hands on its force and energy unchanged (a stiffer face there created
      // energy and shot matrix discs out at hundreds of m/s), and a cracked or crushed region is
      // not stiffer than the intact material (faces as stiff as an ordinary contact from the
      // crushing strain on made a crushed interface nine times stiffer than its bond: the
      // lattice hardened to 3x S12 in shear). Beyond, never softer than an ordinary contact, so
      // compacted faces do not interpenetrate (with the bond's stiffness throughout they passed
      // the overlap bound in the cut).
      const double k_bond = s.youngs_modulus * s.area() / length;
      c.soft_normal_stiffness = k_bond;
      c.knee_overlap = std::max(s.compressive_strength / s.youngs_modulus * length, kCompactionOverlap * 0.5 * length);
      c.normal_stiffness = std::max(k_bond, particle_contact.normal_stiffness);
      c.tangential_stiffness = ratio * c.normal_stiffness;
    }
    crack_contact[t] = c;
    // A section broken with crush damage: its faces take over the force it still carried from
    // their set on (BondArrays::face_set, per bond, as the overlap at rupture differs with the
    // path), as stiff as a crack face beyond its knee, so the compacted material does not
    // interpenetrate. (A brittle crush hands on its force as a crack does: its faces are crack
    // faces.)
    crushed_contact[t] = c;
    crushed_contact[t].knee_overlap = 0;
  }
}

}  // namespace chipdem
