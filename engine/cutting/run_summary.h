#pragma once
#include <array>
#include <limits>
#include <string>

namespace chipdem {

enum class RunStatus { Completed, Interrupted, Failed };
const char* runStatusName(RunStatus s);

// What a cutting run reports in /summary (see docs/run-h5-format.md).
struct RunSummary {
  RunStatus status = RunStatus::Completed;
  std::string message;
  double mean_F_c_N_per_mm = 0, std_F_c_N_per_mm = 0;
  double mean_F_t_N_per_mm = 0, std_F_t_N_per_mm = 0;
  long steady_samples = 0;
  // The steady window the means are over: from probes.steady_state_start_fraction of the cut
  // length to it (cut.cut_length_mm, or where the steady force was resolved), mm of cut.
  double steady_window_from_mm = 0, steady_window_to_mm = 0;
  // Batch-means standard errors of the steady means (engine/probes/steady_state.h), and the
  // larger of sem / |mean| over F_c and F_t; NaN with fewer than 2 samples per batch.
  double sem_F_c_N_per_mm = std::numeric_limits<double>::quiet_NaN();
  double sem_F_t_N_per_mm = std::numeric_limits<double>::quiet_NaN();
  double force_sem_share = std::numeric_limits<double>::quiet_NaN();
  // Why a completed cut ended before cut.cut_length_mm (probes.target_standard_error); empty
  // when it ran its whole length.
  std::string stop_reason;
  long bonds_broken = 0, bonds_broken_fibre = 0, bonds_broken_matrix = 0,
       bonds_broken_interface = 0, bonds_broken_tensile = 0, bonds_broken_shear = 0,
       bonds_broken_compressive = 0;
  // Of the failures: those that ruptured undamaged (brittle, at the strength), and the share
  // within two depths of cut of the tool's edge.
  long bonds_broken_undamaged = 0;
  double bonds_broken_near_tool_share = 0;
  // The fracture account by part (engine/integrator/simulation.h: FractureAccount).
  double fracture_mode_I_J_per_mm = 0, fracture_mode_II_J_per_mm = 0, fracture_crushing_J_per_mm = 0,
         fracture_released_J_per_mm = 0;
  // Taken out of the model by the absorbing sides' dashpots (engine/specimen/absorbing_boundary.h).
  double boundary_absorbed_J_per_mm = 0;
  long particles = 0, bonds = 0, steps = 0;
  long active_particle_steps = 0;  // discs integrated, summed over the steps (sleep saves the rest)
  double time_step_s = 0, simulated_time_s = 0, wall_time_s = 0, particle_steps_per_s = 0;
  double energy_balance_error = 0, mass_scaling_factor = 1;
  // Team size available, and the share of the steps run on all of it (engine/team/thread_tuner.h).
  long max_threads = 1;
  double all_threads_step_share = 0;
  long chip_particles = 0;
  // Through the outflow boundary (engine/integrator/outflow.h): what left, and at what speed.
  long discs_outflow = 0;
  double outflow_mass_kg_per_mm = 0;
  std::array<double, 2> outflow_momentum_N_s_per_mm{0, 0};
  double outflow_energy_J_per_mm = 0;      // kinetic, bond and contact energy carried out
  double fastest_outflow_m_per_s = 0;      // fastest disc at its crossing (0: none)
  double outflow_speed_bound_m_per_s = 0;  // ejectionSpeedBound: faster is numerical
  long frames = 0;
};

}  // namespace chipdem
