#pragma once
// Each subcommand lives in its own file and registers itself on the top-level CLI11 app.
// The callback returns the process exit code (cli/exit_codes.h).
#include <CLI/CLI.hpp>
#include <functional>

#include "cli/exit_codes.h"

namespace chipdem::app {

using CommandAction = std::function<ExitCode()>;

// Registers `chipdem run`; the returned action runs when that subcommand was chosen.
CommandAction registerRunCommand(CLI::App& app);
CommandAction registerCalibrateCommand(CLI::App& app);
#ifdef CHIPDEM_HAVE_RENDER
CommandAction registerRenderCommand(CLI::App& app);
CommandAction registerPlotCommand(CLI::App& app);
CommandAction registerStudyCommand(CLI::App& app);
CommandAction registerCompareCommand(CLI::App& app);
CommandAction registerValidateCommand(CLI::App& app);
#endif

}  // namespace chipdem::app
