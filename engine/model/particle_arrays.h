#pragma once
// Particle state, one array per property (structure of arrays; staggered_allocator.h says why
// each starts on its own cache line of a page). SI units throughout.
#include <cstdint>
#include <vector>

#include "engine/model/staggered_allocator.h"

namespace chipdem {

enum class ParticleKind : std::uint8_t { Fibre = 0, Matrix = 1 };

// ParticleArrays::asleep of a disc that crossed the domain's outflow boundary
// (engine/integrator/outflow.h): out of the model for good, resting where it crossed.
inline constexpr std::uint8_t kLeftDomain = 2;

struct ParticleArrays {
  // Kinematics.
  StaggeredVector<double> x, y;                 // m
  StaggeredVector<double> vx, vy;               // m/s
  StaggeredVector<double> rotation;             // rad, since t = 0
  StaggeredVector<double> omega;                // rad/s
  // Forces gathered in the current step.
  StaggeredVector<double> fx, fy;               // N
  StaggeredVector<double> torque;               // N m
  // External loads (tests, virtual material tests), by disc ascending: few discs carry one,
  // and three dense arrays cost 24 B per disc (and a scan of them every step).
  struct ExternalLoad {
    std::int32_t disc;
    double fx, fy, torque;  // N, N, N m
  };
  std::vector<ExternalLoad> external_loads;
  // Static properties.
  StaggeredVector<double> radius;               // m
  StaggeredVector<double> mass;                 // kg (mass scaling included)
  StaggeredVector<double> inv_mass;             // 1/kg, 0 when clamped
  StaggeredVector<double> inv_inertia;          // 1/(kg m^2), 0 when clamped
  StaggeredVector<std::uint8_t> kind;           // ParticleKind
  StaggeredVector<std::uint8_t> clamped;        // 1: held fixed
  StaggeredVector<std::uint8_t> asleep;         // 1: frozen far-field disc (engine/integrator/sleep.h);
                                                // kLeftDomain: gone through the outflow boundary
  // Traction of the disc's virial stress on the fibre-parallel plane, Pa, tension positive:
  // sigma_22 across it and tau_12 along the fibres (engine/world/disc_stress.h, hashin_failure.h).
  // Computed only when a bond type fails on it, else 0; the failure rule needs nothing else.
  StaggeredVector<double> fibre_plane_normal_stress, fibre_plane_shear_stress;
  // Damage bookkeeping.
  StaggeredVector<std::uint8_t> bonds_initial;
  StaggeredVector<std::uint8_t> bonds_broken;
  // Per-particle energy accounts (deterministic: summed in index order when sampled).
  StaggeredVector<double> damping_dissipated;   // J
  StaggeredVector<double> friction_dissipated;  // J

  std::size_t size() const { return x.size(); }

  // Appends a disc at rest; mass from density (kg/m^3), radius and out-of-plane thickness.
  std::size_t add(double px, double py, double r, double density, double thickness,
                  ParticleKind k);
  void setClamped(std::size_t i, bool is_clamped);
  // Sets (replaces) disc i's external load.
  void setExternalLoad(std::int32_t i, double fx, double fy, double torque = 0);
  // Disc i's external load, or nullptr.
  const ExternalLoad* externalLoad(std::int32_t i) const;
};

}  // namespace chipdem
