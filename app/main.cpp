// chipdem: command-line entry point. Thin: parse, dispatch to one subcommand, return its code.
#include <iostream>
#include <map>
#include <string>

#include "app/commands.h"
#include "cli/exit_codes.h"

int main(int argc, char** argv) {
  using namespace chipdem;
  using namespace chipdem::app;
  CLI::App app{"chipdem: DEM simulation of orthogonal cutting of UD-CFRP"};
  app.set_version_flag("--version", std::string("chipdem ") + CHIPDEM_VERSION);
  app.require_subcommand(1);

  std::map<std::string, CommandAction> actions;
  actions["run"] = registerRunCommand(app);
  actions["calibrate"] = registerCalibrateCommand(app);
#ifdef CHIPDEM_HAVE_RENDER
  actions["render"] = registerRenderCommand(app);
  actions["plot"] = registerPlotCommand(app);
  actions["study"] = registerStudyCommand(app);
  actions["compare"] = registerCompareCommand(app);
  actions["validate"] = registerValidateCommand(app);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  for (auto* sub : app.get_subcommands()) {
    auto it = actions.find(sub->get_name());
    if (it != actions.end()) return it->second();
  }
  return kExitBadInput;
}
