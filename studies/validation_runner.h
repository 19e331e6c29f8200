#pragma once
// `chipdem validate`: the whole behaviour behind the command, callable in-process (tests) — load
// the validation set, run its cases through the study runner (resumable, N at a time), measure
// each case, evaluate the criteria, write DIR/report.md and DIR/report.json (docs/validation.md).
#include <atomic>
#include <iosfwd>
#include <string>

#include "studies/study_runner.h"
#include "studies/validation_report.h"
#include "studies/validation_set.h"

namespace chipdem::studies {

struct ValidationRunOptions {
  ValidationSetOptions set;
  std::string out_dir;
  int jobs = 0;                  // cases at once; 0: the cores
  std::string measured_file;     // --measured FILE.csv
  bool retry_failed = false;     // rerun cases that failed before
  std::string executable;        // the chipdem program that runs a case
  bool progress = false;         // a live progress line on `err`
  const std::atomic<bool>* stop = nullptr;
  std::ostream* out = nullptr;   // result lines (null: quiet)
  std::ostream* err = nullptr;   // problems (null: quiet)
};

ExitCode runValidation(const ValidationRunOptions& options);

// Prints the set's case ids, one a line.
ExitCode listValidationCases(const ValidationSetOptions& options, std::ostream& out, std::ostream& err);

// The report from the case folders on disk (every case measured, the criteria evaluated).
ValidationReport validationReport(const ValidationSet& set, const PreparedStudy& study, const std::string& out_dir);

}  // namespace chipdem::studies
