#pragma once
// Everything the time step acts on: particles, bonds, contact pairs and the tool. SI units.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/geometry/tool_shape.h"
#include "engine/laws/contact_laws.h"
#include "engine/model/boundary_anchors.h"
#include "engine/model/bond_arrays.h"
#include "engine/model/pair_list.h"
#include "engine/model/particle_arrays.h"

namespace chipdem {

// Accumulates normal and tangential impulse and friction work per contour bin of the tool.
struct ContourAccumulator {
  double s_min = 0, bin_width = 1;
  std::vector<double> normal_impulse;      // N s
  std::vector<double> tangential_impulse;  // N s
  std::vector<double> friction_work;       // J
  void reset(double s_lo, double s_hi, double width);
  void add(double s, double normal_force, double tangential_force, double work, double dt);
  std::size_t bins() const { return normal_impulse.size(); }
  double binCentre(std::size_t k) const { return s_min + (k + 0.5) * bin_width; }
};

struct ToolState {
  std::optional<ToolShape> shape;  // absent: no tool in this world
  Vec2 position{0, 0};             // world position of the tool's local origin
  Vec2 velocity{0, 0};
  ContactParams contact;
  std::vector<double> spring;            // tangential history per particle, m
  std::vector<std::int32_t> candidates;  // particles that may touch the tool (Verlet list)
  Vec2 position_at_candidates{0, 0};
  // Per candidate, this step: the tool's force and torque on it (added by the gather).
  std::vector<double> candidate_fx, candidate_fy, candidate_torque;
  std::vector<std::uint8_t> candidate_touching;
  // From the disc's centre to the contact point, m (the disc stress's lever; disc_stress.h).
  std::vector<double> candidate_lever_x, candidate_lever_y;
  // Results of the last step.
  Vec2 force_on_tool{0, 0};        // N, reaction of the particles on the tool
  ContourAccumulator contour;
};

struct World {
  ParticleArrays particles;
  BondArrays bonds;
  PairList pairs;
  ToolState tool;
  ContactParams particle_contact;
  // The contact law's parts (engine/laws/contact_laws.h), from the scene's contacts.*_law: for
  // the disc-disc contacts and the tool's; crack faces keep the linear law's bilinear spring.
  ContactLawChoice contact_law;
  // Crack faces: a pair whose bond has broken touches with that bond's axial stiffness (or the
  // particle contact's, if stiffer), so a bond that fails in compression hands its compression
  // energy on to the contact instead of releasing a disc pair deep in overlap.
  std::array<ContactParams, kBondTypeCount> crack_contact{};
  // Faces of a section broken with crush damage, from BondArrays::face_set on (deriveCrackContacts).
  std::array<ContactParams, kBondTypeCount> crushed_contact{};
  double thickness = 0;  // out-of-plane thickness, m
  // Dashpots and springs of the absorbing sides (engine/specimen/absorbing_boundary.h).
  BoundaryAnchors boundary;
  // Unit fibre axis of the lattice (buildLattice): the frame of the stress-based failure rules.
  Vec2 fibre_direction{1, 0};
  // Static gather index of bonds: particle p has entries [bond_offset[p], bond_offset[p+1])
  // of bond_incidence, each 2*bond + side.
  std::vector<std::int32_t> bond_offset, bond_incidence;

  // Builds bond_offset/bond_incidence and particles' initial bond counts; call after the
  // last bond is added.
  void finaliseBonds();
  // Sets crack_contact from the bond sections and particle_contact's other parameters.
  void deriveCrackContacts();
  const ContactParams& contactLawFor(std::int32_t bond) const {
    if (bond < 0) return particle_contact;
    const int type = bonds.type[bond];
    return bonds.broken[bond] == BondArrays::kBrokenCrushed ? crushed_contact[type] : crack_contact[type];
  }
};

}  // namespace chipdem
