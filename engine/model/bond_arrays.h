#pragma once
// Bonds (cohesive beams between particle centres), one array per property (staggered:
// staggered_allocator.h).
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/model/staggered_allocator.h"

namespace chipdem {

enum class BondType : std::uint8_t { Fibre = 0, Matrix = 1, Interface = 2 };
inline constexpr int kBondTypeCount = 3;
const char* bondTypeName(BondType t);  // "fibre", "matrix", "interface"

// Outflow: not a failure; the bond was cut because one of its discs left the domain.
enum class FailureMode : std::uint8_t { Intact = 0, Tensile = 1, Shear = 2, Compressive = 3, Outflow = 4 };

// What decides that a bond of a type fails (crushing is the bond's own stress in every rule):
// BondStress: the bond's own normal and shear stress against its tensile and shear strengths
// (bond_softening.h); HashinMatrix: the mean continuum stress of the bond's two discs in the
// fibre frame against Y_T and S12 (hashin_failure.h), brittle.
enum class FailureRule : std::uint8_t { BondStress = 0, HashinMatrix = 1 };

// Section and strength of one bond type, SI.
struct BeamSection {
  double youngs_modulus = 0;     // Pa
  double width = 0;              // m (in-plane beam width b)
  double thickness = 0;          // m (out of plane)
  double tensile_strength = 0;   // Pa
  double shear_strength = 0;     // Pa
  double compressive_strength = 0;  // Pa
  // Fracture energies per area of the section, J/m^2 (0: brittle in that mode): opening (mode
  // I), sliding (mode II), and crushing of the section in compression; the mixed-mode energy
  // is Benzeggagh-Kenane's with mixed_mode_exponent (bond_softening.h).
  double fracture_energy_mode_I = 0;
  double fracture_energy_mode_II = 0;
  double mixed_mode_exponent = 2;
  double crushing_fracture_energy = 0;
  FailureRule failure_rule = FailureRule::BondStress;
  double transverse_strength = 0;      // Pa, Y_T of the HashinMatrix rule
  double in_plane_shear_strength = 0;  // Pa, S12 of the HashinMatrix rule
  double area() const { return width * thickness; }
  double secondMoment() const { return thickness * width * width * width / 12.0; }
};

struct BondArrays {
  StaggeredVector<std::int32_t> i, j;
  StaggeredVector<std::uint8_t> type;           // BondType
  // The rest geometry: few distinct ones in a lattice (a length and three directions per bond
  // type), so each bond holds an index into a table of them (4 B instead of 24).
  struct RestGeometry {
    double length;        // m
    double dir_x, dir_y;  // unit vector i -> j at t = 0
  };
  StaggeredVector<std::int32_t> rest_geometry;  // by bond
  std::vector<RestGeometry> rest_geometries;    // the distinct ones
  // Not 0 once failed (irreversible): kBrokenCrushed when the section had crush damage (its faces
  // touch with World::crushed_contact from face_set on), else kBroken (a crack, or a brittle
  // crush, whose faces hand on its force as a crack's do).
  static constexpr std::uint8_t kBroken = 1, kBrokenCrushed = 2;
  StaggeredVector<std::uint8_t> broken;
  // The failures in the order they happened (by step, then by bond): few bonds break, so the
  // mode and time are kept per failure, not per bond.
  std::vector<std::int32_t> failed_bond;
  std::vector<std::uint8_t> failed_mode;  // FailureMode
  std::vector<double> failed_time;        // s
  // The census of each failure: the undamaged section's axial stress and bending stress at
  // rupture, Pa, the bond's damage before the step it ruptured in, and where its midpoint lay
  // from the tool's edge (its local origin, on the machined surface), m (NaN without a tool).
  struct FailureCensus {
    double axial_stress = 0, bending_stress = 0, damage = 0, tool_dx = 0, tool_dy = 0;
  };
  std::vector<double> failed_axial_stress, failed_bending_stress, failed_damage, failed_tool_dx, failed_tool_dy;
  // Softening (bond_softening.h): the largest failure or crushing index reached so far (the
  // block's screen: at most 1, the bond is undamaged), the damage of opening and sliding (scales
  // the bending and the tensile axial stiffness) and that of crushing (the compressive axial
  // stiffness), each in [0, 1), irreversible. The energy they dissipate is summed per step.
  StaggeredVector<double> peak_failure_index;
  StaggeredVector<double> damage;
  StaggeredVector<double> crush_damage;
  // The faces of a section broken with crush damage touch from this overlap on, m (the contact
  // loop subtracts it from the discs' overlap): the overlap at rupture less the force the
  // section still carried over the faces' stiffness, so they take it over without a jump (all
  // of the overlap when it crushed by softening, at compressive stress 0). 0 for a bond without
  // crush damage, and for a brittle crush, which hands on its force as a crack does.
  StaggeredVector<double> face_set;
  // Nothing per bond is written for the rest of the step: the bond phase adds its forces,
  // torques, damping and disc-stress terms straight into the discs' sums, and the frames
  // evaluate the bond stress again (engine/world/bond_state.h).

  std::array<BeamSection, kBondTypeCount> sections;
  std::array<double, kBondTypeCount> damping_time_by_type{};

  // Bonds whose lengths agree within this fraction and whose directions agree within this much
  // share an entry (the first one's): rounding noise in the lattice's positions, far below
  // any strain the law resolves (a prestrain of 1e-12 at most).
  static constexpr double kSharedRestTolerance = 1e-12;
  // The table's first entries are searched when a bond is added; beyond them (a packing with
  // no repeated geometry) each bond adds its own entry.
  static constexpr std::size_t kSearchedRestGeometries = 64;

  std::size_t size() const { return i.size(); }
  const RestGeometry& rest(std::size_t k) const { return rest_geometries[rest_geometry[k]]; }
  // Bond k's failure: Intact and NaN while it holds (a search of the failures: not for loops).
  FailureMode failureMode(std::size_t k) const;
  double brokenTime(std::size_t k) const;
  void addFailure(std::int32_t k, FailureMode mode, double time, const FailureCensus& census);
  std::size_t add(std::int32_t a, std::int32_t b, BondType t, double length, double dir_x,
                  double dir_y);

 private:
  std::int32_t restGeometryIndex(double length, double dir_x, double dir_y);
};

}  // namespace chipdem
