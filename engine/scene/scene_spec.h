#pragma once
// The resolved, validated description of one run. Every field carries its unit in its name,
// matching the TOML key `section.key` (e.g. tool.rake_angle_deg <-> tool.rake_angle_deg).
// Values are in the units of the key; the engine converts to SI when it builds the World.
#include <string>
#include <vector>

namespace chipdem {

struct BondTypeSpec {
  double youngs_modulus_GPa = 0;   // E_mu of the cohesive beam
  double beam_width_ratio = 1;     // beam width b = ratio * disc diameter
  double tensile_strength_MPa = 0; // max normal stress (axial + bending) before failure
  double shear_strength_MPa = 0;   // max shear stress before failure
  double compressive_strength_MPa = 0;  // max compressive axial stress of the section
  // "bond-stress": the bond's own stresses against the strengths above; "hashin-matrix": the
  // mean disc stress in the fibre frame against the two below.
  std::string failure_rule = "bond-stress";
  double transverse_strength_MPa = 76;       // Y_T of hashin-matrix
  double in_plane_shear_strength_MPa = 85;   // S12 of hashin-matrix
  // Softening past the strength (bond_softening.h), J/m^2 of the section; 0: brittle.
  double fracture_energy_mode_I_J_per_m2 = 0;
  double fracture_energy_mode_II_J_per_m2 = 0;
  double mixed_mode_exponent = 1.75;  // Benzeggagh-Kenane's eta
  double crushing_fracture_energy_J_per_m2 = 0;
};

// A bond type's spec with its fracture energies (J/m^2) set.
inline BondTypeSpec withToughness(BondTypeSpec b, double mode_I, double mode_II, double crushing) {
  b.fracture_energy_mode_I_J_per_m2 = mode_I;
  b.fracture_energy_mode_II_J_per_m2 = mode_II;
  b.crushing_fracture_energy_J_per_m2 = crushing;
  return b;
}

// The values of specimen.<side>_boundary: "clamped", "absorbing", "free".
std::vector<std::string> boundaryKindNames();

struct SpecimenSpec {
  double disc_diameter_um = 7.0;
  double fibre_orientation_deg = 45.0;  // [0, 180), from +x counter-clockwise
  double fibre_volume_fraction = 0.6;   // (0, 1]
  double fibre_density_kg_per_m3 = 1760;
  double matrix_density_kg_per_m3 = 1250;
  double margin_below_cut_mm = 0.12;    // material kept under the machined surface
  double margin_ahead_mm = 0.10;        // material kept ahead of the tool's final position
  double margin_behind_mm = 0.05;       // machined floor behind the tool's start (supports it)
  double clamp_band_um = 15;            // clamped band of each clamped side
  // What holds each side: "clamped" (a band), "absorbing" (dashpots and springs), "free".
  std::string bottom_boundary = "clamped", ahead_boundary = "clamped", behind_boundary = "free";
  double entry_ramp_mm = 0;             // the free surface's rise from the cut plane at the front face (0: none)
};

struct BondsSpec {
  std::string law = "beam";
  double damping_ratio = 0.1;  // dashpot on the bond's relative velocity, ratio of critical
  // Defaults for UD T300/epoxy, as in share/scenes/default.toml (to be calibrated).
  // Along a fibre row (X_C 1,470 MPa / V_f 0.6): brittle in tension, crushing by kinking.
  BondTypeSpec fibre = withToughness({230, 1, 3100, 1500, 2450}, 0, 0, 800);
  // Matrix-matrix; fibre-matrix and across two fibre rows: G_Ic and G_IIc along the fibres.
  BondTypeSpec matrix = withToughness({4.0, 1, 90, 80, 250, "hashin-matrix"}, 250, 800, 0);
  BondTypeSpec interface = withToughness({6.0, 1, 60, 70, 200, "hashin-matrix"}, 250, 800, 0);
};

struct ContactsSpec {
  std::string normal_law = "linear-dashpot";
  std::string tangential_law = "incremental-coulomb";
  std::string cohesive_law = "none";
  double normal_modulus_GPa = 100;         // K = modulus * out-of-plane thickness
  double tangential_stiffness_ratio = 0.5; // K_t / K
  double damping_ratio = 0.3;              // alpha of the seed paper
  double friction_coefficient = 0.4;       // particle-particle mu
};

struct ToolSpec {
  double rake_angle_deg = 10;      // from the normal to the cut surface; positive leans back
  double clearance_angle_deg = 7;  // flank face angle above the machined surface
  double edge_radius_um = 5;
  double normal_modulus_GPa = 400; // K_tool = modulus * thickness
  double tangential_stiffness_ratio = 0.5;
  double damping_ratio = 0.3;
  double friction_coefficient = 0.3;
  double rake_face_length_mm = 0.3;
  double flank_face_length_mm = 0.1;
};

struct CutSpec {
  double depth_of_cut_mm = 0.05;
  double cut_length_mm = 0.3;
  double cutting_speed_m_per_s = 10;
  double start_gap_um = 5;   // gap between the tool edge and the workpiece at t = 0
};

struct NumericsSpec {
  double time_step_safety_factor = 0.5;   // times the critical step
  double mass_scaling_factor = 1;         // multiplies all densities
  double global_damping_per_us = 0;       // mass-proportional viscous damping
  double neighbour_skin_fraction = 0.3;   // Verlet skin as a fraction of the disc diameter
  double max_overlap_fraction = 0.5;      // stop when an overlap exceeds this share of a radius
  double max_energy_balance_error = 0.1;  // stop when |balance error| / work exceeds this
  int threads = 0;                        // 0: OpenMP default
  bool sleep_far_field = false;           // freeze far-field discs at rest
  double sleep_speed_threshold_m_per_s = 0.01;
  double sleep_wake_distance_um = 60;
};

struct OutputSpec {
  double frame_interval_us = 0.5;
  double force_sample_interval_us = 0.05;
  double checkpoint_interval_us = 5.0;        // simulated time between checkpoints, 0 = off
  double checkpoint_interval_wall_s = 300.0;  // wall time between checkpoints, 0 = off
};

struct ProbesSpec {
  double contour_bin_um = 2.0;
  double steady_state_start_fraction = 0.4;  // share of the cut length before steady state
  // Stop the cut once the batch-means standard error of the steady F_c and F_t is at most this
  // share of |mean| (engine/probes/force_target.h); 0: off, the cut runs its whole length.
  double target_standard_error = 0;
};

struct SceneSpec {
  std::string preset = "default";  // preview | default | fine (applied before the file's keys)
  std::string material = "none";   // material preset of the disc diameter, or "none"
  SpecimenSpec specimen;
  BondsSpec bonds;
  ContactsSpec contacts;
  ToolSpec tool;
  CutSpec cut;
  NumericsSpec numerics;
  OutputSpec output;
  ProbesSpec probes;
};

}  // namespace chipdem
