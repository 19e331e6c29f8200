#include <csignal>
#include "studies/study_runner.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <map>
#include <set>
#include <ostream>
#include <sstream>

#include "engine/io/hdf5_handles.h"
#include "engine/io/run_folder_lock.h"
#include "render/movie_writer.h"
#include "render/render_run.h"
#include "studies/accuracy_plot.h"
#include "studies/case_launcher.h"
#include "studies/case_store.h"
#include "studies/contact_sheet.h"
#include "studies/measured_comparison.h"
#include "studies/null_stream.h"
#include "studies/study_command_line.h"
#include "studies/study_plots.h"
#include "studies/study_progress.h"
#include "studies/study_summary.h"

namespace chipdem::studies {

namespace {

namespace fs = std::filesystem;

struct Streams {
  std::ostream& out;
  std::ostream& err;
};

std::string knownIds(const std::vector<StudyCase>& cases) {
  std::string text;
  for (const StudyCase& c : cases) text += " " + c.id;
  return text;
}

// The inspections of `cases`; any mismatch is an error naming every such case.
std::map<std::string, CaseInspection> inspectAll(const std::string& out_dir, const std::vector<const StudyCase*>& cases) {
  std::map<std::string, CaseInspection> found;
  std::string mismatches;
  for (const StudyCase* c : cases) {
    found[c->id] = inspectCase(out_dir, *c);
    if (found[c->id].state == CaseState::kMismatch) mismatches += "\n  " + found[c->id].message;
  }
  if (!mismatches.empty())
    throw StudyError(out_dir + ": results on disk do not match the study file:" + mismatches);
  return found;
}

bool needsRun(const CaseInspection& inspection, bool retry_failed) {
  return inspection.state == CaseState::kMissing || inspection.state == CaseState::kInterrupted ||
         (retry_failed && inspection.state == CaseState::kFailed);
}

int threadsPerCase(int jobs) { return std::max(1, availableCores() / std::max(1, jobs)); }

CaseJob jobFor(const StudyRunOptions& o, const StudyCase& c, int jobs, bool resume) {
  CaseJob job;
  job.id = c.id;
  // An interrupted case with a usable checkpoint continues from it (bit-identical results).
  if (resume)
    job.argv = {o.executable, "run", "--resume", caseDir(o.out_dir, c.id), "--quiet"};
  else
    job.argv = {o.executable, "run", caseScenePath(o.out_dir, c.id), "--out", caseDir(o.out_dir, c.id), "--quiet"};
  if (o.render) job.argv.push_back("--render");
  job.log_path = caseLogPath(o.out_dir, c.id);
  job.pid_path = casePidPath(o.out_dir, c.id);
  // The engine picks one thread for small runs by itself; large ones share the cores.
  job.env = {"OMP_NUM_THREADS=" + std::to_string(threadsPerCase(jobs))};
  return job;
}

std::string lastLineOf(const std::string& path) {
  std::ifstream file(path);
  std::string line, last;
  while (std::getline(file, line))
    if (!line.empty()) last = line;
  return last;
}

// After a case process ended: a process that left no usable run.h5 gets its reason recorded.
void recordOutcome(const StudyRunOptions& o, const StudyCase& c, const CaseProcessResult& result) {
  const CaseInspection after = inspectCase(o.out_dir, c);
  if (after.state == CaseState::kCompleted || after.state == CaseState::kFailed) return;
  if (result.signal == 0 && (result.exit_code == 130 || result.exit_code == 0)) return;
  // Killed from outside (kill -9, a scheduler's time limit, Ctrl-C): an interruption, rerun on
  // resume; a crash (SIGSEGV, SIGABRT, ...) is a failure of the case.
  const int s = result.signal;
  if (s == SIGKILL || s == SIGTERM || s == SIGINT || s == SIGHUP) return;
  const std::string log = lastLineOf(caseLogPath(o.out_dir, c.id));
  writeCaseOutcome(o.out_dir, c.id, "case process " + result.describe() + (log.empty() ? "" : ": " + log));
}

// A case folder whose lock a live process holds (a case process of an earlier study that is
// still writing, or a run started by hand) is never touched: waits until it is released.
// False when a stop came first.
bool waitWhileLocked(const StudyRunOptions& o, const StudyCase& c, Streams io) {
  const std::string dir = caseDir(o.out_dir, c.id);
  bool told = false;
  while (const std::optional<long> holder = runFolderLockHolder(dir)) {
    if (o.stop && o.stop->load()) return false;
    if (!told)
      io.err << "chipdem " << o.command_name << ": case " << c.id << " is being written by another process"
             << (*holder > 0 ? " (pid " + std::to_string(*holder) + ")" : "") << ", which holds "
             << runFolderLockPath(dir) << "; waiting for it\n";
    told = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

struct RunTally {
  int ran = 0, skipped = 0;
  bool interrupted = false;
};

RunTally runCases(const StudyRunOptions& o, const std::vector<const StudyCase*>& selected,
                  const std::map<std::string, CaseInspection>& found, Streams io) {
  RunTally tally;
  std::vector<CaseJob> jobs;
  std::map<std::string, const StudyCase*> by_id;
  std::set<std::string> resuming;
  const int parallel = o.jobs > 0 ? o.jobs : availableCores();
  for (const StudyCase* c : selected) {
    if (!needsRun(found.at(c->id), o.retry_failed)) {
      ++tally.skipped;
      continue;
    }
    jobs.push_back(jobFor(o, *c, parallel, false));  // resumed or not: decided as it starts
    by_id[c->id] = c;
  }
  StudyProgress progress(o.progress ? &io.err : nullptr, static_cast<int>(selected.size()), tally.skipped, parallel,
                         o.command_name);
  LaunchCallbacks callbacks;
  callbacks.before_start = [&](CaseJob& job) {
    const StudyCase& c = *by_id.at(job.id);
    if (!waitWhileLocked(o, c, io)) return false;
    // What is on disk may have changed while another process held the case: look again.
    const CaseInspection now = inspectCase(o.out_dir, c);
    if (!needsRun(now, o.retry_failed)) {
      io.err << "chipdem " << o.command_name << ": case " << c.id << " is " << caseStateName(now.state)
             << " (written by the other process): its result is kept\n";
      return false;
    }
    const bool resume = now.state == CaseState::kInterrupted && caseCanResume(o.out_dir, c.id);
    if (resume) resuming.insert(c.id); else resuming.erase(c.id);
    job.argv = jobFor(o, c, parallel, resume).argv;
    prepareCaseDir(o.out_dir, c, resume);
    return true;
  };
  callbacks.started = [&](const CaseJob&) { progress.started(); };
  callbacks.finished = [&](const CaseProcessResult& r) {
    recordCaseCpuTime(o.out_dir, r.id, r.cpu_s, resuming.count(r.id) > 0);
    recordOutcome(o, *by_id.at(r.id), r);
    progress.finished(inspectCase(o.out_dir, *by_id.at(r.id)).state != CaseState::kCompleted, r.wall_s);
  };
  callbacks.tick = [&] { progress.draw(); };
  const auto results = runCaseProcesses(jobs, parallel, o.stop, callbacks);
  if (!jobs.empty()) progress.finish();
  tally.ran = static_cast<int>(results.size());
  tally.interrupted = o.stop && o.stop->load();
  return tally;
}

// Frames and movie of completed cases that have none yet (cases run earlier without --render).
void renderMissingFrames(const StudyRunOptions& o, const std::vector<StudyCase>& cases, Streams io) {
  for (const StudyCase& c : cases) {
    const fs::path dir = caseDir(o.out_dir, c.id);
    if (fs::exists(dir / "frames") || inspectCase(o.out_dir, c).state != CaseState::kCompleted) continue;
    render::RenderRunOptions options;
    options.out_dir = (dir / "frames").string();
    options.movie_path = (dir / (render::ffmpegAvailable() ? "movie.mp4" : "movie.ogv")).string();
    std::ostringstream sink;
    render::renderCommand(caseRunPath(o.out_dir, c.id), options, sink, io.err);
    render::plotCommand(caseRunPath(o.out_dir, c.id), (dir / "plots").string(), sink, io.err);
  }
}

std::string tileLabel(const StudyCase& c, const SummaryRow& row) {
  return c.id + (row.status == "completed" ? "" : " (" + row.status + ")");
}

void writeSheet(const StudyRunOptions& o, const std::vector<StudyCase>& cases, const StudySummary& summary) {
  std::vector<SheetTile> tiles;
  for (std::size_t i = 0; i < cases.size(); ++i) tiles.push_back(SheetTile{tileLabel(cases[i], summary.rows[i]), caseRunPath(o.out_dir, cases[i].id)});
  writeContactSheet(tiles, ContactSheetOptions{}, (fs::path(o.out_dir) / "contact_sheet.png").string());
}

void reportFailures(const StudySummary& summary, Streams io) {
  for (const SummaryRow& row : summary.rows) {
    if (row.status == "completed") continue;
    io.err << "  " << row.case_id << ": " << row.status << (row.message.empty() ? "" : " (" + row.message + ")") << "\n";
  }
}

ExitCode writeResults(const StudyRunOptions& o, const PreparedStudy& study, Streams io) {
  for (const std::string& stale : staleCaseDirs(o.out_dir, study.cases))
    io.err << "chipdem " << o.command_name << ": note: " << caseDir(o.out_dir, stale) << " is not a case of this study (left alone)\n";
  const StudySummary summary = summarizeStudy(study, o.out_dir);
  writeSummaryCsv(summary, (fs::path(o.out_dir) / "summary.csv").string());
  writeSummaryH5(summary, (fs::path(o.out_dir) / "summary.h5").string());
  const std::string plots = (fs::path(o.out_dir) / "plots").string();
  if (study.definition.combine == Combine::kOneAtATime) writeOneAtATimePlots(summary, study.definition, plots);
  else writeStudyPlots(summary, plots);
  const bool accuracy = !writeAccuracyReport(summary, study.definition, o.out_dir).empty();
  if (o.render) {
    renderMissingFrames(o, study.cases, io);
    writeSheet(o, study.cases, summary);
  }
  const std::size_t completed = summary.countWithStatus("completed");
  io.out << "study " << study.definition.name << ": " << completed << " of " << summary.rows.size()
         << " cases completed; wrote " << (fs::path(o.out_dir) / "summary.csv").string() << ", summary.h5, plots/"
         << (accuracy ? ", accuracy.csv, accuracy.md" : "") << (o.render ? ", contact_sheet.png" : "") << "\n";
  if (completed == summary.rows.size()) return kExitOk;
  io.err << "chipdem " << o.command_name << ": " << summary.rows.size() - completed
         << " case(s) did not complete (plots/ show the " << completed
         << " that did; their summary.csv cells are empty):\n";
  reportFailures(summary, io);
  return kExitCasesFailed;
}

std::vector<const StudyCase*> selectCases(const StudyRunOptions& o, const PreparedStudy& study) {
  std::vector<const StudyCase*> selected;
  if (!o.only_case.empty()) {
    const StudyCase* c = findCase(study.cases, o.only_case);
    if (!c) throw StudyError("--case " + o.only_case + ": no such case in " + study.definition.origin + "; its cases are:" + knownIds(study.cases));
    selected.push_back(c);
  } else {
    for (const StudyCase& c : study.cases) selected.push_back(&c);
  }
  return selected;
}

void prepareOutDir(const StudyRunOptions& o) {
  std::error_code ec;
  fs::create_directories(fs::path(o.out_dir) / "cases", ec);
  if (ec) throw h5::IoError("cannot create output folder '" + o.out_dir + "': " + ec.message());
}

ExitCode reportOneCase(const StudyRunOptions& o, const StudyCase& c, const RunTally& tally, Streams io) {
  const CaseInspection after = inspectCase(o.out_dir, c);
  io.out << c.id << ": " << caseStateName(after.state) << (tally.skipped ? " (already on disk)" : "")
         << (after.message.empty() ? "" : " (" + after.message + ")") << "\n";
  if (tally.interrupted) return kExitInterrupted;
  return after.state == CaseState::kCompleted ? kExitOk : kExitCasesFailed;
}

void checkOptions(const StudyRunOptions& o) {
  if (o.out_dir.empty()) throw StudyError("--out DIR is required (the study's output folder)");
  if (o.collect && !o.only_case.empty()) throw StudyError("--collect and --case exclude each other");
}

ExitCode runChecked(const StudyRunOptions& o, const PreparedStudy& study, Streams io) {
  const std::vector<const StudyCase*> selected = selectCases(o, study);
  const auto found = inspectAll(o.out_dir, selected);
  prepareOutDir(o);
  if (o.collect) return writeResults(o, study, io);
  if (o.executable.empty()) throw StudyError("internal: no chipdem executable to run the cases with");
  const RunTally tally = runCases(o, selected, found, io);
  if (!o.only_case.empty()) return reportOneCase(o, *selected.front(), tally, io);
  if (tally.interrupted) {
    io.err << "chipdem " << o.command_name << ": interrupted; run the same command again to resume\n";
    return kExitInterrupted;
  }
  return writeResults(o, study, io);
}

// Runs `body` with the streams, turning what it throws into the exit it means.
template <typename Body>
ExitCode guarded(const StudyRunOptions& o, Body body) {
  Streams io{orNullStream(o.out), orNullStream(o.err)};
  const std::string prefix = "chipdem " + o.command_name + ": ";
  try {
    return body(io);
  } catch (const StudyError& error) {
    io.err << prefix << error.what() << "\n";
    return kExitBadInput;
  } catch (const h5::IoError& error) {
    io.err << prefix << error.what() << "\n";
    return kExitIoError;
  } catch (const std::exception& error) {  // a plot or the sheet could not be written
    io.err << prefix << error.what() << "\n";
    return kExitIoError;
  }
}

}  // namespace

ExitCode listStudyCases(const std::string& study_file, std::ostream& out, std::ostream& err) {
  try {
    for (const StudyCase& c : expandCases(loadStudyFile(study_file))) out << c.id << "\n";
    return kExitOk;
  } catch (const StudyError& error) {
    err << "chipdem study: " << error.what() << "\n";
    return kExitBadInput;
  }
}

PreparedStudy prepareStudy(StudyDefinition definition, const std::string& measured_file) {
  PreparedStudy study;
  study.definition = std::move(definition);
  study.cases = expandCases(study.definition);
  if (!measured_file.empty()) study.measured = loadMeasuredCsv(measured_file, study.definition, study.cases);
  return study;
}

StudySummary summarizeStudy(const PreparedStudy& study, const std::string& out_dir) {
  StudySummary summary = collectSummary(out_dir, study.definition.name, parameterKeys(study.definition), study.cases);
  if (study.measured) attachMeasured(summary, *study.measured, study.cases);
  return summary;
}

ExitCode runStudy(const StudyRunOptions& options) {
  return guarded(options, [&](Streams io) {
    checkOptions(options);
    StudyDefinition definition = loadStudyFile(options.study_file);
    applyCommandLineOverrides(definition, options.overrides);
    return runChecked(options, prepareStudy(std::move(definition), options.measured_file), io);
  });
}

ExitCode runPreparedStudy(const PreparedStudy& study, const StudyRunOptions& options) {
  return guarded(options, [&](Streams io) {
    checkOptions(options);
    return runChecked(options, study, io);
  });
}

}  // namespace chipdem::studies
