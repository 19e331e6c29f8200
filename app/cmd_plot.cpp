// `chipdem plot RUN.h5 --out DIR`: force and tool-contour plots (PNG + CSV).
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "cli/exit_codes.h"
#include "render/render_run.h"

namespace chipdem::app {

CommandAction registerPlotCommand(CLI::App& app) {
  struct Args {
    std::string run, out;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "plot", "plot forces against cut length and tool-contour pressure/abrasion (PNG + CSV)");
  sub->add_option("run", a->run, "run file (run.h5)")->required();
  sub->add_option("--out", a->out, "output folder")->required();
  return [a]() -> ExitCode { return render::plotCommand(a->run, a->out, std::cout, std::cerr); };
}

}  // namespace chipdem::app
