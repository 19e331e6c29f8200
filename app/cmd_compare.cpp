// `chipdem compare REF NEW --out DIR`: image-diff and force regression of two runs or studies.
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "cli/exit_codes.h"
#include "render/render_run.h"
#include "studies/compare_runs.h"

namespace chipdem::app {

CommandAction registerCompareCommand(CLI::App& app) {
  struct Args {
    std::string ref, neu, size = "640x360";
    studies::CompareOptions options;
    bool quiet = false, no_movie = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "compare two runs or two studies frame by frame (images) and by forces; exit 0 same, 1 differs, 2 bad input");
  sub->add_option("ref", a->ref, "reference: run.h5, run folder or study folder")->required();
  sub->add_option("new", a->neu, "new: the same kind as REF")->required();
  sub->add_option("--out", a->options.out_dir, "output folder (report.md, report.json, diff/, flip-book)")->required();
  sub->add_option("--threshold", a->options.threshold,
                  "largest vtkImageDifference thresholded error per frame (default 0.5, as the render tests)");
  sub->add_option("--force-rtol", a->options.force_rtol,
                  "relative tolerance on the F_c/F_t steady-state means and series (default 0.02)");
  sub->add_option("--size", a->size, "frame size WxH for both runs (default 640x360)");
  sub->add_option("--mode", a->options.color_mode, "colour mode for both runs (default camera)");
  sub->add_flag("--no-movie", a->no_movie, "no flip-book of the worst run");
  sub->add_flag("--quiet,-q", a->quiet, "no progress lines");
  return [a]() -> ExitCode {
    try {
      render::parseImageSize(a->size, a->options.width_px, a->options.height_px);
    } catch (const std::exception& e) {
      std::cerr << "compare: " << e.what() << '\n';
      return kExitBadInput;
    }
    a->options.movie = !a->no_movie;
    a->options.log = a->quiet ? nullptr : &std::cerr;
    return studies::compareCommand(a->ref, a->neu, a->options, std::cout, std::cerr);
  };
}

}  // namespace chipdem::app
