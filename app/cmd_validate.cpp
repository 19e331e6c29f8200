// `chipdem validate [--preset P] [--reference-preset R] [--set KEY=VALUE]... [--jobs N]
//                   [--measured FILE.csv] --out DIR`
#include <unistd.h>

#include <iostream>
#include <memory>

#include "app/commands.h"
#include "cli/exit_codes.h"
#include "app/option_checks.h"
#include "app/signal_flag.h"
#include "studies/case_launcher.h"
#include "studies/validation_runner.h"

namespace chipdem::app {
namespace {

struct ValidateArgs {
  studies::ValidationRunOptions run;
  std::string preset, reference_preset;
  bool list_cases = false, quiet = false;
};

ExitCode validateCommand(ValidateArgs& a) {
  if (!a.preset.empty()) a.run.set.preset = a.preset;
  if (!a.reference_preset.empty()) a.run.set.reference_preset = a.reference_preset;
  if (a.list_cases) return studies::listValidationCases(a.run.set, std::cout, std::cerr);
  a.run.executable = studies::currentExecutable();
  a.run.progress = !a.quiet && isatty(STDERR_FILENO);
  a.run.stop = &installStopSignals();
  a.run.out = a.quiet ? nullptr : &std::cout;
  a.run.err = &std::cerr;
  return studies::runValidation(a.run);
}

}  // namespace

CommandAction registerValidateCommand(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Run the validation set and check it against the validation criteria (docs/validation.md); exit 0 all "
                  "hold, 1 one fails, 2 bad input");
  sub->add_option("--out,-o", a->run.out_dir, "Output folder: cases/<id>/, summary.csv, plots/, report.md, report.json");
  sub->add_option("--preset", a->preset, "The validation preset (default: the set's, `default`, 7 um discs)");
  sub->add_option("--reference-preset", a->reference_preset,
                  "The preset the convergence criterion compares with (default: the set's, `fine`, 3.5 um discs)");
  sub->add_option("--set", a->run.set.overrides, "KEY=VALUE for every case (e.g. cut.cut_length_mm=0.05); repeatable");
  sub->add_option("--jobs,-j", a->run.jobs, "Cases run at once (0: the cores)")->check(countFromZero(1024, "the cores"));
  sub->add_option("--measured", a->run.measured_file,
                  "Measured forces (CSV: swept keys, F_c_N_per_mm, F_t_N_per_mm, source) beside the simulated ones")
      ->check(CLI::ExistingFile);
  sub->add_option("--validation-set", a->run.set.file, "Another validation set (a study file of the built-in one's shape)")
      ->check(CLI::ExistingFile);
  sub->add_flag("--list-cases", a->list_cases, "Print the case ids, one a line, and exit");
  sub->add_flag("--retry-failed", a->run.retry_failed, "Also rerun cases that failed before");
  sub->add_flag("--quiet,-q", a->quiet, "No progress line and no result lines");
  return [a] { return validateCommand(*a); };
}

}  // namespace chipdem::app
