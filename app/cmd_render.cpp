// `chipdem render RUN.h5 --out DIR ...`: parse the options, call render::renderCommand.
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "cli/exit_codes.h"
#include "app/signal_flag.h"
#include "render/render_run.h"

namespace chipdem::app {

CommandAction registerRenderCommand(CLI::App& app) {
  struct Args {
    std::string run, out, frames = "all", color = "camera", size = "1280x720", movie;
    double fps = 25;
    bool list = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "render", "render stored frames of a run as PNG images (and a movie) off-screen");
  sub->add_option("run", a->run, "run file (run.h5; REQUIRED, except with --list-colors)");
  sub->add_option("--out", a->out, "output folder for frame_NNNNNN.png");
  sub->add_option("--frames", a->frames, "all, K, or first:last[:step] (inclusive)")
      ->capture_default_str();
  sub->add_option("--color", a->color, "colour mode (see --list-colors)")->capture_default_str();
  sub->add_option("--size", a->size, "image size WxH")->capture_default_str();
  sub->add_option("--movie", a->movie, "also write a movie: FILE.ogv (Theora) or FILE.mp4 (ffmpeg)");
  sub->add_option("--fps", a->fps, "movie frame rate")->capture_default_str();
  sub->add_flag("--list-colors", a->list, "list the colour modes and exit");
  return [a]() -> ExitCode {
    if (a->list) {
      render::printColorModes(std::cout);
      return kExitOk;
    }
    if (a->run.empty() || a->out.empty()) {
      std::cerr << "chipdem render: RUN.h5 and --out DIR are required\n";
      return kExitBadInput;
    }
    render::RenderRunOptions opt;
    try {
      render::parseImageSize(a->size, opt.render.width_px, opt.render.height_px);
    } catch (const std::exception& e) {
      std::cerr << "chipdem render: " << e.what() << '\n';
      return kExitBadInput;
    }
    opt.out_dir = a->out;
    opt.frames = a->frames;
    opt.render.color_mode = a->color;
    opt.movie_path = a->movie;
    opt.fps = a->fps;
    opt.stop_requested = &installStopSignals();  // Ctrl-C: the frames begun are finished
    return render::renderCommand(a->run, opt, std::cout, std::cerr);
  };
}

}  // namespace chipdem::app
