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
    std::string run, out, frames = "all", color = "camera", size = "1280x720", movie, range;
    double fps = 25;
    bool list = false;
    render::CameraOptions camera;
    double exposure_us = 1.0;
    render::BesideOptions beside;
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
  sub->add_option("--range", a->range, "fixed colour-bar range MIN:MAX (damage, velocity, stress; default: "
                                       "0..1 for damage, robust percentiles of the discs in view otherwise)");
  std::vector<CLI::Option*> cameraOptions = {
      sub->add_option("--exposure-us", a->exposure_us, "camera mode: exposure in us (blurs each disc along its path; "
                                                       "0 sharp; at most 1e6 / --camera-fps)")
          ->capture_default_str(),
      sub->add_option("--camera-fps", a->camera.frame_rate_per_s, "camera mode: the camera's frame rate (frames/s), "
                                                                  "named in the key")
          ->capture_default_str(),
      sub->add_option("--sensor-noise", a->camera.sensor_noise, "camera mode: sensor noise, standard deviation in grey "
                                                                "levels 0..128 (0 off)")
          ->capture_default_str(),
      sub->add_option("--vignetting", a->camera.vignetting, "camera mode: darkening of the corners 0..1 (0 off)")
          ->capture_default_str(),
      sub->add_option("--noise-seed", a->camera.noise_seed, "camera mode: seed of the sensor noise")->capture_default_str()};
  sub->add_option("--beside", a->beside.source, "place your own high-speed frames (a folder of PNG files, or a movie "
                                                "ffmpeg reads) beside the simulated ones; needs --beside-scale");
  sub->add_option("--beside-scale", a->beside.um_per_px, "micrometres per pixel of the --beside frames");
  sub->add_option("--beside-fps", a->beside.frame_rate_per_s, "frame rate of the --beside frames: pairs frames at "
                                                              "equal cut length (without it: in order, equal counts)");
  sub->add_option("--beside-cut-speed", a->beside.cutting_speed_m_per_s, "cutting speed of the --beside experiment, "
                                                                         "m/s (default: the run's)");
  sub->add_option("--beside-first-cut-um", a->beside.first_cut_um, "cut length (um) at the first --beside frame "
                                                                   "(default: the first rendered frame's)");
  return [a, cameraOptions]() -> ExitCode {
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
      if (!a->range.empty()) opt.render.scalar_range = render::parseScalarRange(a->range);
    } catch (const std::exception& e) {
      std::cerr << "chipdem render: " << e.what() << '\n';
      return kExitBadInput;
    }
    opt.out_dir = a->out;
    opt.frames = a->frames;
    opt.render.color_mode = a->color;
    opt.movie_path = a->movie;
    opt.fps = a->fps;
    opt.render.camera = a->camera;
    opt.render.camera.exposure_s = a->exposure_us * 1e-6;
    for (const CLI::Option* o : cameraOptions) opt.camera_options_given = opt.camera_options_given || o->count() > 0;
    opt.beside = a->beside;
    opt.stop_requested = &installStopSignals();  // Ctrl-C: the frames begun are finished
    return render::renderCommand(a->run, opt, std::cout, std::cerr);
  };
}

}  // namespace chipdem::app
