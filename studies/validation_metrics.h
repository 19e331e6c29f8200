#pragma once
// What `chipdem validate` measures in each case's run.h5 (docs/validation.md): the steady
// forces with their standard errors (the study summary's), the contact share, the chip
// segments, the sub-surface damage depth and where the tool's work went.
#include <string>
#include <utility>
#include <vector>

#include "engine/io/run_reader.h"
#include "studies/study_cases.h"
#include "studies/study_summary.h"

namespace chipdem::studies {

// How the measures are taken (printed in the report beside them).
struct MeasureDefinitions {
  double contact_threshold_share = 0.10;  // F_c above this share of its steady mean: the tool is loaded
  double segment_drop_share = 0.50;       // a load drop of more than this share of the steady mean F_c ends a segment
  double damage_depth_quantile = 0.99;    // of the depths below the cut plane of the broken bonds there
};

// Shares of the tool's work at the end of the run; NaN when the tool did no work.
struct EnergyShares {
  double fracture = 0, friction = 0, damping = 0, outflow = 0;
  double stored = 0;  // kinetic, bond and contact energy left in the model
};

struct CaseMetrics {
  std::string case_id, preset, status, message;
  std::vector<std::pair<std::string, SceneValue>> parameters;  // the swept keys, as the case has them
  double fibre_orientation_deg = 0;
  double F_c_N_per_mm = 0, F_c_standard_error_N_per_mm = 0;
  double F_t_N_per_mm = 0, F_t_standard_error_N_per_mm = 0;
  double contact_share = 0;
  int chip_segments = 0;
  double mean_segment_length_mm = 0;      // NaN below two segments
  double subsurface_damage_depth_mm = 0;  // 0 when no bond broke below the cut plane
  EnergyShares energy;
  double energy_balance_error = 0;
  // The measured point the case is compared with (--measured); NaN / false when none.
  bool has_measured = false;
  double measured_F_c_N_per_mm = 0, measured_F_t_N_per_mm = 0;
  std::string measured_source;
};

// The quantile (0..1, nearest rank) of the depths below the cut plane, mm, of the bonds that
// broke below it (outflow cuts are not failures); 0 when none did.
double damageDepthBelowCutMm(const io::FailureCensus& failures, double quantile);

// At the last /energy sample.
EnergyShares energySharesAtEnd(const io::EnergySeries& energy);

// The case's measures from its summary row and, when it has one, its run.h5 (NaN where the
// file lacks what a measure needs).
CaseMetrics measureCase(const std::string& out_dir, const StudyCase& c, const SummaryRow& row,
                        const MeasureDefinitions& definitions = {});

}  // namespace chipdem::studies
