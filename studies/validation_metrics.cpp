#include "studies/validation_metrics.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "studies/case_store.h"
#include "studies/force_trace_measures.h"

namespace chipdem::studies {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

CaseMetrics fromSummaryRow(const StudyCase& c, const SummaryRow& row) {
  CaseMetrics m;
  m.case_id = c.id;
  m.preset = c.scene.preset;
  m.parameters = c.parameters;
  m.fibre_orientation_deg = c.scene.specimen.fibre_orientation_deg;
  m.status = row.status;
  m.message = row.message;
  m.F_c_N_per_mm = row.mean_F_c_N_per_mm;
  m.F_c_standard_error_N_per_mm = row.sem_F_c_N_per_mm;
  m.F_t_N_per_mm = row.mean_F_t_N_per_mm;
  m.F_t_standard_error_N_per_mm = row.sem_F_t_N_per_mm;
  m.energy_balance_error = row.energy_balance_error;
  m.has_measured = row.has_measured;
  m.measured_F_c_N_per_mm = row.measured_F_c_N_per_mm;
  m.measured_F_t_N_per_mm = row.measured_F_t_N_per_mm;
  m.measured_source = row.measured_source;
  return m;
}

// Before the run file is read: nothing is known of it.
void markUnmeasured(CaseMetrics& m) {
  m.contact_share = m.mean_segment_length_mm = m.subsurface_damage_depth_mm = kNaN;
  m.energy = EnergyShares{kNaN, kNaN, kNaN, kNaN, kNaN};
}

void measureRun(const io::RunReader& run, const SceneSpec& scene, const MeasureDefinitions& d, CaseMetrics& m) {
  const io::ForceSeries forces = run.readForces();
  const std::optional<io::RunSummary> summary = run.readSummary();
  const SteadyWindow window = steadyWindowOf(scene, summary ? &*summary : nullptr);
  m.contact_share = contactShare(forces.cut_length_mm, forces.F_c_N_per_mm, window, d.contact_threshold_share);
  const LoadDrops drops = loadDrops(forces.cut_length_mm, forces.F_c_N_per_mm, window, d.segment_drop_share);
  m.chip_segments = drops.count;
  m.mean_segment_length_mm = drops.meanSpacingMm();
  if (const auto failures = run.readFailures()) m.subsurface_damage_depth_mm = damageDepthBelowCutMm(*failures, d.damage_depth_quantile);
  if (const auto energy = run.readEnergy()) m.energy = energySharesAtEnd(*energy);
}

}  // namespace

double damageDepthBelowCutMm(const io::FailureCensus& failures, double quantile) {
  constexpr std::uint8_t kOutflow = 4;  // a bond cut by the outflow boundary, not a failure
  std::vector<double> depths_um;
  for (std::size_t k = 0; k < failures.size(); ++k)
    if (failures.mode[k] != kOutflow && failures.tool_dy_um[k] < 0) depths_um.push_back(-failures.tool_dy_um[k]);
  if (depths_um.empty()) return 0;
  std::sort(depths_um.begin(), depths_um.end());
  const double rank = std::ceil(quantile * static_cast<double>(depths_um.size()));
  const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(depths_um.size()))) - 1;
  return depths_um[index] * 1e-3;
}

EnergyShares energySharesAtEnd(const io::EnergySeries& e) {
  if (e.time_s.empty() || !(e.tool_work_J_per_mm.back() > 0)) return EnergyShares{kNaN, kNaN, kNaN, kNaN, kNaN};
  const double work = e.tool_work_J_per_mm.back();
  const std::size_t last = e.time_s.size() - 1;
  auto at = [&](const std::vector<double>& v) { return last < v.size() ? v[last] : 0.0; };
  EnergyShares s;
  s.fracture = at(e.fracture_dissipated_J_per_mm) / work;
  s.friction = at(e.friction_dissipated_J_per_mm) / work;
  s.damping = at(e.damping_dissipated_J_per_mm) / work;
  s.outflow = at(e.outflow_J_per_mm) / work;
  s.stored = (at(e.kinetic_J_per_mm) + at(e.bond_J_per_mm) + at(e.contact_J_per_mm)) / work;
  return s;
}

CaseMetrics measureCase(const std::string& out_dir, const StudyCase& c, const SummaryRow& row,
                        const MeasureDefinitions& definitions) {
  CaseMetrics m = fromSummaryRow(c, row);
  markUnmeasured(m);
  const std::string path = caseRunPath(out_dir, c.id);
  if (!std::filesystem::exists(path)) {  // never ran: its summary row holds no forces either
    m.F_c_N_per_mm = m.F_c_standard_error_N_per_mm = m.F_t_N_per_mm = m.F_t_standard_error_N_per_mm = kNaN;
    m.energy_balance_error = kNaN;
    return m;
  }
  try {
    measureRun(io::RunReader(path), c.scene, definitions, m);
  } catch (const io::RunFileError& error) {
    if (m.message.empty()) m.message = error.what();
  }
  return m;
}

}  // namespace chipdem::studies
