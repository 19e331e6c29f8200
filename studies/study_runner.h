#pragma once
// `chipdem study`: the whole behaviour behind the command, callable in-process (tests) —
// list the cases, run them (all, or one with --case) as separate processes, resume, collect the
// summary, plots and contact sheet.
#include <atomic>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "studies/measured_data.h"
#include "studies/study_cases.h"
#include "studies/study_summary.h"

namespace chipdem::studies {

struct StudyRunOptions {
  std::string study_file;
  std::string out_dir;
  int jobs = 0;                 // cases at once; 0: the cores
  bool render = false;          // each case's frames + movie, and the contact sheet
  std::string only_case;        // --case ID: run that case only (no summary)
  bool collect = false;         // --collect: no runs, the summary from what is on disk
  bool retry_failed = false;    // rerun failed cases too (default: keep their recorded failure)
  std::string measured_file;    // --measured FILE.csv: measured forces beside the simulated ones
  std::vector<std::string> overrides;  // --set KEY=VALUE: a scene key changed in every case
  std::string executable;       // the chipdem program that runs a case (`chipdem run ...`)
  bool progress = false;        // a live progress line on `err`
  std::string command_name = "study";  // names the progress line and the messages
  const std::atomic<bool>* stop = nullptr;
  std::ostream* out = nullptr;  // result lines (null: quiet)
  std::ostream* err = nullptr;  // problems (null: quiet)
};

// A study ready to run: its definition, every case loaded, the measured points checked.
struct PreparedStudy {
  StudyDefinition definition;
  std::vector<StudyCase> cases;
  std::optional<MeasuredData> measured;
};

// Expands the cases and reads the measured file (when named). Throws StudyError.
PreparedStudy prepareStudy(StudyDefinition definition, const std::string& measured_file);

// The summary from the case folders on disk, with the measured points beside it.
StudySummary summarizeStudy(const PreparedStudy& study, const std::string& out_dir);

ExitCode listStudyCases(const std::string& study_file, std::ostream& out, std::ostream& err);
// Loads options.study_file (and options.measured_file) and runs it.
ExitCode runStudy(const StudyRunOptions& options);
// Runs a study prepared by the caller (options.study_file is not read).
ExitCode runPreparedStudy(const PreparedStudy& study, const StudyRunOptions& options);

}  // namespace chipdem::studies
