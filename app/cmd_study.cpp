// `chipdem study FILE --out DIR [--set KEY=VALUE]... [--jobs N] [--render] [--measured CSV] [--list-cases] [--case ID] [--collect]`
#include <unistd.h>

#include <iostream>
#include <memory>

#include "app/commands.h"
#include "cli/exit_codes.h"
#include "app/option_checks.h"
#include "app/signal_flag.h"
#include "studies/case_launcher.h"
#include "studies/study_runner.h"

namespace chipdem::app {
namespace {

struct StudyArgs {
  studies::StudyRunOptions run;
  bool list_cases = false, quiet = false;
};

ExitCode studyCommand(StudyArgs& a) {
  if (a.list_cases) return studies::listStudyCases(a.run.study_file, std::cout, std::cerr);
  a.run.executable = studies::currentExecutable();
  a.run.progress = !a.quiet && isatty(STDERR_FILENO);
  a.run.stop = &installStopSignals();
  a.run.out = a.quiet ? nullptr : &std::cout;
  a.run.err = &std::cerr;
  return studies::runStudy(a.run);
}

}  // namespace

CommandAction registerStudyCommand(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* sub = app.add_subcommand("study", "Run a parametric study (sweeps over scene keys), resumable");
  sub->add_option("study", a->run.study_file, "Study file (TOML, see docs/studies.md)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out,-o", a->run.out_dir, "Output folder: cases/<id>/, summary.csv, summary.h5, plots/");
  sub->add_option("--set", a->run.overrides,
                  "KEY=VALUE for every case (e.g. probes.target_standard_error=0.1); a swept key cannot be set; "
                  "repeatable");
  sub->add_option("--jobs,-j", a->run.jobs, "Cases run at once (0: the cores)")->check(countFromZero(1024, "the cores"));
  sub->add_flag("--render", a->run.render, "Each case's frames and movie, and a contact sheet of all cases");
  sub->add_flag("--list-cases", a->list_cases, "Print the case ids, one a line, and exit");
  sub->add_option("--case", a->run.only_case, "Run only this case (for job arrays; no summary)");
  sub->add_flag("--collect", a->run.collect, "Build the summary and plots from what is on disk; run nothing");
  sub->add_flag("--retry-failed", a->run.retry_failed, "Also rerun cases that failed before");
  sub->add_option("--measured", a->run.measured_file,
                  "Measured forces (CSV: swept keys, F_c_N_per_mm, F_t_N_per_mm, source): drawn in the plots, "
                  "differences in summary.csv")
      ->check(CLI::ExistingFile);
  sub->add_flag("--quiet,-q", a->quiet, "No progress line and no result lines");
  return [a] { return studyCommand(*a); };
}

}  // namespace chipdem::app
