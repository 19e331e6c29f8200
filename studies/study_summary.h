#pragma once
// One summary row per case, read from each case's run.h5 (or its recorded failure), and the
// summary as DIR/summary.csv and DIR/summary.h5.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/io/run_reader.h"
#include "studies/case_store.h"
#include "studies/study_cases.h"

namespace chipdem::studies {

struct SummaryRow {
  std::string case_id;
  std::vector<std::string> parameter_text;  // as in the study ("45", "\"beam\"")
  std::vector<double> parameter_value;      // numbers; NaN for names
  std::string status;                       // completed, failed, interrupted, missing
  std::string message;
  // The case's run.h5 had a /summary: the result columns hold values. Without one (a missing
  // case, a run killed before its end) summary.csv leaves them empty.
  bool has_results = false;
  double mean_F_c_N_per_mm = 0, std_F_c_N_per_mm = 0, mean_F_t_N_per_mm = 0, std_F_t_N_per_mm = 0;
  // Standard errors of the steady-state means (batch means, engine/probes/steady_state.h).
  double sem_F_c_N_per_mm = 0, sem_F_t_N_per_mm = 0;
  // Where the cut ended: cut.cut_length_mm, or where its steady force was resolved (then
  // stop_reason says so; probes.target_standard_error).
  double cut_length_done_mm = 0;
  std::string stop_reason;
  std::int64_t bonds_broken = 0, bonds_broken_fibre = 0, bonds_broken_matrix = 0, bonds_broken_interface = 0,
               bonds_broken_tensile = 0, bonds_broken_shear = 0;
  std::int64_t chip_particles = 0;
  double chip_area_mm2 = 0;             // chip discs x disc area, mm^2 (per mm of width: the model's section)
  double subsurface_damage_um = 0;      // deepest damaged disc centre below the machined surface,
                                        // behind the tool, clamped bands excluded, last frame
  std::int64_t particles = 0, steps = 0;
  std::int64_t active_particle_steps = 0;  // discs integrated, summed over steps (sleeping saves
                                           // the rest); 0 in runs written before it existed
  double wall_time_s = 0, particle_steps_per_s = 0, energy_balance_error = 0;
  double cpu_time_s = 0;  // of the case processes (cpu_time_s.txt); NaN when not recorded
  // The measured point the case is compared with (--measured, studies/measured_data.h); NaN for
  // a force it does not give, has_measured false when no point matches.
  bool has_measured = false;
  double measured_F_c_N_per_mm = std::nan(""), measured_F_t_N_per_mm = std::nan("");
  std::string measured_source;

  // Simulated minus measured steady-state mean; NaN when the case did not complete or no
  // measured value matches.
  double F_c_minus_measured_N_per_mm() const;
  double F_t_minus_measured_N_per_mm() const;
};

struct StudySummary {
  std::string study_name;
  std::vector<std::string> parameter_keys;  // swept keys, in axis order
  std::vector<SummaryRow> rows;             // one per case, in case order
  bool compared_with_measured = false;      // --measured given: the difference columns are written

  std::size_t countWithStatus(const std::string& status) const;
};

// Chip and damage measures of a run's last frame (0 when there are no frames).
struct ChipMeasures {
  double chip_area_mm2 = 0;
  double subsurface_damage_um = 0;
};
ChipMeasures chipMeasures(const io::RunReader& run, std::int64_t chip_particles);

// The row of one case: its parameters, then what run.h5 (or the recorded failure) says.
SummaryRow summaryRow(const std::string& out_dir, const StudyCase& c, const CaseInspection& inspection);

// Every case's row (inspecting each case folder).
StudySummary collectSummary(const std::string& out_dir, const std::string& study_name,
                            const std::vector<std::string>& parameter_keys, const std::vector<StudyCase>& cases);

// The CSV columns, in order: case_id, the parameter keys, status, then the measures, message last.
std::vector<std::string> summaryColumns(const StudySummary& summary);
void writeSummaryCsv(const StudySummary& summary, const std::string& path);
// /cases/<column> datasets (strings for ids, texts and status; f64 or i64 for the measures),
// root attributes format = "chipdem-study", format_version = 1, study, cases.
void writeSummaryH5(const StudySummary& summary, const std::string& path);

}  // namespace chipdem::studies
