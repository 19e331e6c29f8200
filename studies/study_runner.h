#pragma once
// `chipdem study`: the whole behaviour behind the command, callable in-process (tests) —
// list the cases, run them (all, or one with --case) as separate processes, resume, collect the
// summary, plots and contact sheet.
#include <atomic>
#include <iosfwd>
#include <string>

namespace chipdem::studies {

enum class StudyExit {
  kOk,           // every case completed
  kBadInput,     // bad study file, unknown case, parameters on disk differ
  kCasesFailed,  // a case failed, or is missing / interrupted (collect)
  kIoError,      // outputs could not be written
  kInterrupted,  // stopped by a signal
};

struct StudyRunOptions {
  std::string study_file;
  std::string out_dir;
  int jobs = 0;                 // cases at once; 0: the cores
  bool render = false;          // each case's frames + movie, and the contact sheet
  std::string only_case;        // --case ID: run that case only (no summary)
  bool collect = false;         // --collect: no runs, the summary from what is on disk
  bool retry_failed = false;    // rerun failed cases too (default: keep their recorded failure)
  std::string executable;       // the chipdem program that runs a case (`chipdem run ...`)
  bool progress = false;        // a live progress line on `err`
  const std::atomic<bool>* stop = nullptr;
  std::ostream* out = nullptr;  // result lines (null: quiet)
  std::ostream* err = nullptr;  // problems (null: quiet)
};

StudyExit listStudyCases(const std::string& study_file, std::ostream& out, std::ostream& err);
StudyExit runStudy(const StudyRunOptions& options);

}  // namespace chipdem::studies
