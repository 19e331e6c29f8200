#pragma once
// The one reader of `run.h5` (format reference: docs/run-h5-format.md). Used by render, plot,
// studies and tests. HDF5 C API only: no VTK, no engine internals.
//
// Everything is returned as plain structs whose member names carry their units. Errors (missing
// file, not HDF5, not a chipdem run, missing or malformed dataset) are thrown as RunFileError,
// which names the file and the dataset or attribute concerned.
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace chipdem::io {

class RunFileError : public std::runtime_error {
 public:
  RunFileError(std::string path, std::string object, const std::string& what);
  const std::string& path() const { return path_; }
  // HDF5 object (dataset, group or attribute) the error is about; empty for file-level errors.
  const std::string& object() const { return object_; }

 private:
  std::string path_;
  std::string object_;
};

using Vec2d = std::array<double, 2>;
using Vec2f = std::array<float, 2>;

// /geometry attributes.
struct RunGeometry {
  double workpiece_width_m = 0;
  double workpiece_height_m = 0;
  double thickness_m = 0;
  double machined_surface_y_m = 0;
  double depth_of_cut_m = 0;
  double cut_length_m = 0;
  double disc_diameter_m = 0;
  double fibre_orientation_deg = 0;
  double rake_angle_deg = 0;
  double clearance_angle_deg = 0;
  double edge_radius_m = 0;
  double cutting_speed_m_per_s = 0;
  double time_step_s = 0;
};

enum class ParticleKind : std::uint8_t { kFibre = 0, kMatrix = 1 };

// Everything that does not change from frame to frame.
struct RunStatic {
  std::string path;
  int format_version = 0;
  std::string program_version;
  std::string scene_source;
  std::string scene_preset;
  std::string scene_resolved_toml;
  RunGeometry geometry;
  // /particles
  std::vector<double> radius_m;
  std::vector<std::uint8_t> kind;     // ParticleKind values
  std::vector<std::uint8_t> clamped;  // 1 when held fixed
  std::vector<Vec2d> initial_position_m;
  // /tool/outline_m: closed CCW silhouette relative to the tool reference point.
  std::vector<Vec2d> tool_outline_m;

  std::size_t particleCount() const { return radius_m.size(); }
};

// One stored frame, /frames/NNNNNN.
struct FrameState {
  int index = 0;
  double time_s = 0;
  std::int64_t step = 0;
  double cut_length_m = 0;
  double F_c_N_per_mm = 0;
  double F_t_N_per_mm = 0;
  Vec2d tool_position_m{0, 0};
  std::vector<Vec2d> position_m;
  std::vector<double> rotation_rad;
  std::vector<Vec2f> velocity_m_per_s;
  std::vector<float> damage;       // share of initial bonds broken, 0..1
  std::vector<float> stress_MPa;   // largest normal stress among intact bonds
};

// /forces (one sample per interval, interval means).
struct ForceSeries {
  std::vector<double> time_s;
  std::vector<double> cut_length_mm;
  std::vector<double> F_c_N_per_mm;
  std::vector<double> F_t_N_per_mm;
  std::size_t size() const { return time_s.size(); }
};

// /tool/time_s, /tool/position_m.
struct ToolPath {
  std::vector<double> time_s;
  std::vector<Vec2d> position_m;
};

// /tool/contour: bins along the tool contour (s > 0 rake face, s < 0 flank).
struct ToolContour {
  std::vector<double> s_m;
  std::vector<double> normal_pressure_MPa;
  std::vector<double> shear_stress_MPa;
  std::vector<double> abrasion_index_J_per_m2;
  std::size_t size() const { return s_m.size(); }
};

enum class BondType : std::uint8_t { kFibre = 0, kMatrix = 1, kInterface = 2 };

// /bonds (written at the end of the run; absent in a killed run).
struct BondTable {
  std::vector<std::int32_t> i, j;
  std::vector<std::uint8_t> type;          // BondType values
  std::vector<double> broken_time_s;       // NaN while intact
  std::vector<std::uint8_t> failure_mode;  // 0 intact, 1 tensile, 2 shear
  std::size_t size() const { return i.size(); }
};

// /failures: the census, one row per failure (written at the end of the run).
struct FailureCensus {
  std::vector<double> time_s;
  std::vector<std::int32_t> bond;
  std::vector<std::uint8_t> bond_type, mode;  // BondType; 1 tensile, 2 shear, 3 compressive, 4 outflow
  std::vector<double> axial_stress_MPa, bending_stress_MPa, damage;
  std::vector<double> tool_dx_um, tool_dy_um, tool_distance_um;
  std::size_t size() const { return bond.size(); }
};

// /energy.
struct EnergySeries {
  std::vector<double> time_s, kinetic_J_per_mm, bond_J_per_mm, contact_J_per_mm,
      damping_dissipated_J_per_mm, friction_dissipated_J_per_mm, fracture_dissipated_J_per_mm,
      tool_work_J_per_mm, balance_error;
  std::vector<double> outflow_J_per_mm;  // carried out through the outflow boundary; absent before: 0
  // Stored in the absorbing sides' springs, and taken out by their dashpots; absent before: 0.
  std::vector<double> boundary_spring_J_per_mm, boundary_absorbed_J_per_mm;
};

// /summary attributes.
struct RunSummary {
  std::string status;  // completed, interrupted, failed
  std::string message;
  double mean_F_c_N_per_mm = 0, std_F_c_N_per_mm = 0;
  double mean_F_t_N_per_mm = 0, std_F_t_N_per_mm = 0;
  // The steady window of those means, mm of cut; absent in files written before it (the window
  // is then the scene's: probes.steady_state_start_fraction of cut.cut_length_mm to it).
  std::optional<double> steady_window_from_mm, steady_window_to_mm;
  // Batch-means standard errors of the steady means and the larger sem / |mean|; NaN when
  // undefined or absent.
  double sem_F_c_N_per_mm = std::nan(""), sem_F_t_N_per_mm = std::nan(""), force_sem_share = std::nan("");
  std::string stop_reason;  // why a completed cut ended before its length (probes.target_standard_error)
  std::int64_t bonds_broken = 0, bonds_broken_fibre = 0, bonds_broken_matrix = 0,
               bonds_broken_interface = 0, bonds_broken_tensile = 0, bonds_broken_shear = 0;
  std::int64_t particles = 0, bonds = 0, steps = 0, chip_particles = 0;
  // Through the outflow boundary; absent in files before it: 0.
  std::int64_t discs_outflow = 0;
  double outflow_mass_kg_per_mm = 0, outflow_energy_J_per_mm = 0;
  double boundary_absorbed_J_per_mm = 0;  // by the absorbing sides' dashpots; absent before: 0
  std::array<double, 2> outflow_momentum_N_s_per_mm{0, 0};
  double fastest_outflow_m_per_s = 0, outflow_speed_bound_m_per_s = 0;
  std::int64_t active_particle_steps = 0;  // 0 in files written before it existed
  std::int64_t max_threads = 0;            // 0 in files written before it
  double all_threads_step_share = 0;
  double time_step_s = 0, simulated_time_s = 0, wall_time_s = 0, particle_steps_per_s = 0;
  double energy_balance_error = 0, mass_scaling_factor = 0;
};

class RunReader {
 public:
  // Opens and validates (root attribute format == "chipdem-run"), reads the static data.
  explicit RunReader(const std::string& path);
  // The same for a file held in memory (its bytes, as on disk); `name` stands for its path in
  // messages.
  RunReader(const std::string& name, const std::vector<unsigned char>& image);
  ~RunReader();
  RunReader(const RunReader&) = delete;
  RunReader& operator=(const RunReader&) = delete;

  const std::string& path() const { return path_; }
  const RunStatic& staticData() const { return static_; }
  // Frames present in the file (the /frames `count` attribute, limited to the groups present).
  int frameCount() const { return frame_count_; }
  // RunFileError naming the frame and the disc when a position is NaN or infinite.
  FrameState readFrame(int k) const;
  ForceSeries readForces() const;  // empty when /forces is absent from a file without frames; RunFileError (missing) with them
  ToolPath readToolPath() const;
  ToolContour readToolContour() const;  // empty when /tool/contour is absent
  std::optional<BondTable> readBonds() const;
  std::optional<FailureCensus> readFailures() const;  // absent in older or killed runs
  std::optional<EnergySeries> readEnergy() const;
  std::optional<RunSummary> readSummary() const;

  // Name of frame group k: "/frames/000042".
  static std::string frameGroupName(int k);

 private:
  struct Impl;
  void readStatic();  // the constructors' checks and static data, from the opened file
  std::string path_;
  std::unique_ptr<Impl> impl_;
  RunStatic static_;
  int frame_count_ = 0;
};

}  // namespace chipdem::io
