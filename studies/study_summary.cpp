#include "studies/study_summary.h"

#include <cmath>
#include <filesystem>
#include <functional>

#include "engine/probes/steady_state.h"
#include "engine/scene/number_format.h"
#include "studies/steady_window.h"
#include "studies/summary_columns.h"

namespace chipdem::studies {

namespace {

double numberOf(const SceneValue& value) {
  if (auto* integer = std::get_if<long long>(&value)) return static_cast<double>(*integer);
  if (auto* real = std::get_if<double>(&value)) return *real;
  return std::nan("");
}

void copyRunSummary(const io::RunSummary& s, SummaryRow& row) {
  row.status = s.status;
  row.message = s.message;
  row.mean_F_c_N_per_mm = s.mean_F_c_N_per_mm;
  row.std_F_c_N_per_mm = s.std_F_c_N_per_mm;
  row.mean_F_t_N_per_mm = s.mean_F_t_N_per_mm;
  row.std_F_t_N_per_mm = s.std_F_t_N_per_mm;
  row.bonds_broken = s.bonds_broken;
  row.bonds_broken_fibre = s.bonds_broken_fibre;
  row.bonds_broken_matrix = s.bonds_broken_matrix;
  row.bonds_broken_interface = s.bonds_broken_interface;
  row.bonds_broken_tensile = s.bonds_broken_tensile;
  row.bonds_broken_shear = s.bonds_broken_shear;
  row.chip_particles = s.chip_particles;
  row.particles = s.particles;
  row.steps = s.steps;
  row.active_particle_steps = s.active_particle_steps;
  row.wall_time_s = s.wall_time_s;
  row.particle_steps_per_s = s.particle_steps_per_s;
  row.energy_balance_error = s.energy_balance_error;
  row.stop_reason = s.stop_reason;
}

// The steady window as the engine takes it: cut length from the scene's start fraction to the end.
void readUncertainty(const io::RunReader& run, const SceneSpec& scene, const io::RunSummary& summary, SummaryRow& row) {
  const io::ForceSeries forces = run.readForces();
  const SteadyWindow window = steadyWindowOf(scene, &summary);
  row.cut_length_done_mm = window.to_mm;
  row.sem_F_c_N_per_mm = batchMeansStandardError(forces.cut_length_mm, forces.F_c_N_per_mm, window.from_mm, window.to_mm);
  row.sem_F_t_N_per_mm = batchMeansStandardError(forces.cut_length_mm, forces.F_t_N_per_mm, window.from_mm, window.to_mm);
}

void readRun(const std::string& path, const SceneSpec& scene, SummaryRow& row) {
  io::RunReader run(path);
  const auto summary = run.readSummary();
  if (!summary) return;
  copyRunSummary(*summary, row);
  row.has_results = true;
  readUncertainty(run, scene, *summary, row);
  const ChipMeasures chip = chipMeasures(run, summary->chip_particles);
  row.chip_area_mm2 = chip.chip_area_mm2;
  row.subsurface_damage_um = chip.subsurface_damage_um;
}

}  // namespace

double SummaryRow::F_c_minus_measured_N_per_mm() const {
  return status == "completed" ? mean_F_c_N_per_mm - measured_F_c_N_per_mm : std::nan("");
}

double SummaryRow::F_t_minus_measured_N_per_mm() const {
  return status == "completed" ? mean_F_t_N_per_mm - measured_F_t_N_per_mm : std::nan("");
}

std::size_t StudySummary::countWithStatus(const std::string& status) const {
  std::size_t n = 0;
  for (const SummaryRow& row : rows) n += row.status == status;
  return n;
}

ChipMeasures chipMeasures(const io::RunReader& run, std::int64_t chip_particles) {
  ChipMeasures measures;
  const io::RunGeometry& g = run.staticData().geometry;
  const double disc_area_mm2 = M_PI * 0.25 * g.disc_diameter_m * g.disc_diameter_m * 1e6;
  measures.chip_area_mm2 = static_cast<double>(chip_particles) * disc_area_mm2;
  if (run.frameCount() == 0) return measures;
  // The machined part of the workpiece: x from the workpiece's start to the tool's last
  // position; the clamped bands (boundary conditions, not material) are left out.
  const io::FrameState last = run.readFrame(run.frameCount() - 1);
  const std::vector<std::uint8_t>& clamped = run.staticData().clamped;
  double deepest_m = 0;
  for (std::size_t i = 0; i < last.position_m.size() && i < last.damage.size(); ++i) {
    const double x = last.position_m[i][0];
    if (last.damage[i] <= 0 || (i < clamped.size() && clamped[i]) || x < 0 || x > last.tool_position_m[0]) continue;
    deepest_m = std::max(deepest_m, g.machined_surface_y_m - last.position_m[i][1]);
  }
  measures.subsurface_damage_um = deepest_m * 1e6;
  return measures;
}

SummaryRow summaryRow(const std::string& out_dir, const StudyCase& c, const CaseInspection& inspection) {
  SummaryRow row;
  row.case_id = c.id;
  for (const auto& [key, value] : c.parameters) {
    row.parameter_text.push_back(describeSceneValue(value));
    row.parameter_value.push_back(numberOf(value));
  }
  row.status = caseStateName(inspection.state);
  row.message = inspection.message;
  row.cpu_time_s = readCaseCpuTime(out_dir, c.id);
  if (inspection.state == CaseState::kCompleted || inspection.state == CaseState::kFailed ||
      inspection.state == CaseState::kInterrupted) {
    try {
      if (std::filesystem::exists(caseRunPath(out_dir, c.id))) readRun(caseRunPath(out_dir, c.id), c.scene, row);
    } catch (const std::exception& error) {
      row.message = error.what();
    }
    if (inspection.state == CaseState::kInterrupted) row.status = "interrupted";
    if (row.message.empty()) row.message = inspection.message;
  }
  return row;
}

StudySummary collectSummary(const std::string& out_dir, const std::string& study_name,
                            const std::vector<std::string>& parameter_keys, const std::vector<StudyCase>& cases) {
  StudySummary summary;
  summary.study_name = study_name;
  summary.parameter_keys = parameter_keys;
  for (const StudyCase& c : cases) summary.rows.push_back(summaryRow(out_dir, c, inspectCase(out_dir, c)));
  return summary;
}

}  // namespace chipdem::studies
