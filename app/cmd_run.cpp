// `chipdem run [SCENE.toml] [--set key=value]... [--preset NAME] --out DIR`
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/commands.h"
#include "cli/exit_codes.h"
#include "app/option_checks.h"
#include "app/output_folder.h"
#include "app/signal_flag.h"
#include "engine/io/checkpoint.h"
#include "engine/io/hdf5_handles.h"
#include "engine/io/run_folder_lock.h"
#include "engine/laws/registry.h"
#include "engine/run/cutting_run.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/scene_printer.h"
#ifdef CHIPDEM_HAVE_RENDER
#include "render/movie_writer.h"
#include "render/render_run.h"
#endif

namespace chipdem::app {
namespace {

constexpr long kMaxThreads = 1024;

struct RunArgs {
  std::string scene_file, out_dir, preset, resume_dir;
  std::vector<std::string> sets;
  bool print_scene = false, list_models = false, render = false, quiet = false;
  bool phase_times = false;
  bool overwrite = false, allow_large = false;
  int threads = 0;
};

SceneSources sourcesFrom(const RunArgs& a) {
  SceneSources s;
  if (!a.scene_file.empty()) s.scene_file = a.scene_file;
  if (!a.preset.empty()) s.preset = a.preset;
  s.overrides = a.sets;
  return s;
}

#ifdef CHIPDEM_HAVE_RENDER
// `--render`: frames in DIR/frames/, a movie (mp4 when ffmpeg is installed, else ogv) and the
// force and tool-contour plots in DIR/plots/.
ExitCode renderAfterRun(const std::string& h5_path, const std::string& out_dir, bool quiet) {
  namespace fs = std::filesystem;
  render::RenderRunOptions opt;
  opt.out_dir = (fs::path(out_dir) / "frames").string();
  opt.movie_path =
      (fs::path(out_dir) / (render::ffmpegAvailable() ? "movie.mp4" : "movie.ogv")).string();
  if (!quiet) opt.log = &std::cout;
  opt.stop_requested = &installStopSignals();  // still the run's: Ctrl-C stops the frames too
  std::ostringstream sink;
  std::ostream& out = quiet ? static_cast<std::ostream&>(sink) : std::cout;
  if (ExitCode rc = render::renderCommand(h5_path, opt, out, std::cerr); rc != kExitOk) return rc;
  return render::plotCommand(h5_path, (fs::path(out_dir) / "plots").string(), out, std::cerr);
}
#endif

ExitCode exitCodeFor(RunStatus s) {
  switch (s) {
    case RunStatus::Completed: return kExitOk;
    case RunStatus::Interrupted: return kExitInterrupted;
    case RunStatus::Failed: return kExitSimulationFailed;
  }
  return kExitSimulationFailed;
}

// With a steady-force target: whether the cut stopped at it, or how far it got.
std::string targetLine(const RunSummary& s, double target) {
  if (!s.stop_reason.empty()) return "stopped: " + s.stop_reason + "\n";
  if (!(target > 0) || s.status != RunStatus::Completed) return "";
  std::ostringstream line;
  line.precision(3);
  line << "steady force not resolved to " << 100 * target << " % by the end of the cut (" << s.steady_window_to_mm
       << " mm): ";
  if (std::isnan(s.force_sem_share))
    line << "too few samples for the standard error";
  else
    line << 100 * s.force_sem_share << " %";
  return line.str() + "\n";
}

void printSummary(const RunOutcome& o, double target) {
  const RunSummary& s = o.summary;
  std::cout << "status: " << runStatusName(s.status) << (s.message.empty() ? "" : " (" + s.message + ")")
            << "\n"
            << targetLine(s, target)
            << "steady-state F_c = " << s.mean_F_c_N_per_mm << " +- " << s.std_F_c_N_per_mm
            << " N/mm, F_t = " << s.mean_F_t_N_per_mm << " +- " << s.std_F_t_N_per_mm << " N/mm ("
            << s.steady_samples << " samples, " << s.steady_window_from_mm << " to " << s.steady_window_to_mm
            << " mm of cut); standard error of the means (batch means) " << s.sem_F_c_N_per_mm << " and "
            << s.sem_F_t_N_per_mm << " N/mm\n"
            << "bonds broken: " << s.bonds_broken << " (fibre " << s.bonds_broken_fibre
            << ", matrix " << s.bonds_broken_matrix << ", interface " << s.bonds_broken_interface
            << "); chip discs: " << s.chip_particles << "\n"
            << s.particles << " particles x " << s.steps << " steps in " << s.wall_time_s
            << " s: " << s.particle_steps_per_s / 1e6 << " M particle-steps/s; energy balance error "
            << s.energy_balance_error << "\n"
            << (s.max_threads > 1 ? "threads: " + std::to_string(s.max_threads) + " for " +
                                        std::to_string(static_cast<int>(std::lround(100 * s.all_threads_step_share))) +
                                        " % of the steps, 1 for the rest\n"
                                  : std::string())
            << (s.active_particle_steps < s.particles * s.steps
                    ? "sleeping discs and those gone through the outflow boundary saved " +
                          std::to_string(100.0 * (1.0 - double(s.active_particle_steps) / (double(s.particles) * s.steps))) +
                          " % of the particle-steps\n"
                    : std::string())
            << "wrote " << o.h5_path << " and " << o.xdmf_path << "\n";
}

// One run per folder: a second one would truncate run.h5 and delete the checkpoint of the
// first. The lock goes with the process (also on kill -9) and its file with the run.
ExitCode lockOutDir(const std::string& dir, std::optional<RunFolderLock>& lock) {
  long holder = 0;
  try {
    if (auto acquired = RunFolderLock::tryAcquire(dir, &holder)) lock.emplace(std::move(*acquired));
  } catch (const std::runtime_error& e) {
    std::cerr << "chipdem run: " << e.what() << "\n";
    return kExitIoError;
  }
  if (!lock) {
    std::cerr << "chipdem run: another chipdem run" << (holder > 0 ? " (pid " + std::to_string(holder) + ")" : "")
              << " is writing to '" << dir << "'; wait for it or use another --out\n";
    return kExitIoError;
  }
  removeOnStopAtOnce(lock->path());
  return kExitOk;
}

// A fresh run would delete the checkpoint of an interrupted one: only when asked to.
ExitCode refuseToReplaceResumable(const std::string& dir) {
  const std::filesystem::path checkpoint = std::filesystem::path(dir) / "checkpoint.h5";
  if (!std::filesystem::exists(checkpoint)) return kExitOk;
  std::cerr << "chipdem run: '" << dir << "' holds an interrupted run with its checkpoint (" << checkpoint.string()
            << "): continue it with chipdem run --resume " << dir
            << ", or start afresh with --overwrite (deletes the checkpoint and the run's results)\n";
  return kExitBadInput;
}

// --resume DIR: the scene stored in DIR's checkpoint, which names the scene's origin.
ExitCode sourcesForResume(const RunArgs& a, SceneSources& sources, std::string& scene_source) {
  if (!a.scene_file.empty() || !a.sets.empty() || !a.preset.empty() || a.print_scene) {
    std::cerr << "chipdem run: --resume takes the scene from the checkpoint; drop SCENE, --set, "
                 "--preset and --print-scene\n";
    return kExitBadInput;
  }
  if (!a.out_dir.empty() && std::filesystem::path(a.out_dir) != std::filesystem::path(a.resume_dir)) {
    std::cerr << "chipdem run: --resume " << a.resume_dir << " writes into that folder; drop --out\n";
    return kExitBadInput;
  }
  const std::string path = (std::filesystem::path(a.resume_dir) / "checkpoint.h5").string();
  try {
    const CheckpointHeader h = readCheckpointHeader(path);
    sources = SceneSources{};
    sources.scene_file = path + " (stored scene)";
    sources.scene_text = h.resolved_toml;
    scene_source = h.scene_source;
  } catch (const CheckpointError& e) {
    std::cerr << "chipdem run: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

// What is left after the run: phase times, the failure's message, the frames.
ExitCode finishRun(const RunArgs& a, const std::string& out_dir, const RunOutcome& outcome, const SceneSpec& scene) {
  if (!a.quiet) printSummary(outcome, scene.probes.target_standard_error);
  if (a.phase_times) {
    const std::string path = (std::filesystem::path(out_dir) / "phase_times.csv").string();
    try {
      writePhaseTimesCsv(outcome.phase_times, path);
    } catch (const std::runtime_error& e) {
      std::cerr << "chipdem run: " << e.what() << "\n";
      return kExitIoError;
    }
    if (!a.quiet) std::cout << formatPhaseTimes(outcome.phase_times) << "(also in " << path << ")\n";
  }
  if (outcome.summary.status == RunStatus::Failed)
    std::cerr << "chipdem run: " << outcome.summary.message << "\n";
#ifdef CHIPDEM_HAVE_RENDER
  if (a.render && outcome.summary.status == RunStatus::Interrupted) {
    // The stop asked for covers the frames too; they can be drawn from run.h5 at any time.
    std::cerr << "chipdem run: interrupted: frames not rendered (chipdem render " << outcome.h5_path
              << " --out " << (std::filesystem::path(out_dir) / "frames").string() << ")\n";
  } else if (a.render && outcome.summary.frames > 0) {
    if (ExitCode rc = renderAfterRun(outcome.h5_path, out_dir, a.quiet); rc != kExitOk) return rc;
  }
#endif
  return exitCodeFor(outcome.summary.status);
}

// The run itself, in its locked folder.
ExitCode executeRun(const RunArgs& a, const SceneSpec& scene, const std::string& out_dir, const std::string& resolved,
               const std::string& scene_source, std::optional<RunFolderLock>& lock) {
  const bool resume = !a.resume_dir.empty();
  stopAtOnceOnSignal(resume ? "chipdem run: interrupted before the steps; the checkpoint is unchanged: "
                              "continue with chipdem run --resume " + out_dir
                            : "chipdem run: interrupted while preparing the run (before its first step): "
                              "nothing to resume, run it again");
  RunOptions opt;
  opt.out_dir = out_dir;
  opt.scene_source = resume ? scene_source : a.scene_file.empty() ? "<embedded default>" : a.scene_file;
  opt.resume = resume;
  opt.resolved_scene_toml = resolved;
  opt.show_progress = !a.quiet && isatty(STDERR_FILENO);
  opt.stop_requested = &installStopSignals();
  opt.steps_begin = [] { stopAtOnceOnSignal(""); };  // from here on a stop saves a checkpoint
  if (!a.allow_large) opt.size_limits = RunSizeLimits{};
  opt.phase_times = a.phase_times;
  if (!a.quiet) opt.info = [](const std::string& s) { std::cout << s << std::endl; };
  RunOutcome outcome;
  try {
    outcome = runCut(scene, opt);
  } catch (const CheckpointError& e) {
    std::cerr << "chipdem run: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const h5::IoError& e) {
    std::cerr << "chipdem run: " << e.what() << "\n";
    // A file HDF5 failed to write (full disk) may fail to close too, and HDF5's exit handler
    // then crashes on it: leave without running it (what was flushed stays readable).
    lock.reset();
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(kExitIoError);
  } catch (const std::invalid_argument& e) {  // RunTooLarge among them
    std::cerr << "chipdem run: " << e.what() << "\n";
    return kExitBadInput;
  }
  return finishRun(a, out_dir, outcome, scene);
}

ExitCode runCommand(const RunArgs& a) {
  if (a.list_models) {
    std::cout << describeLawRegistry();
    return kExitOk;
  }
  installStopSignals();
  stopAtOnceOnSignal("chipdem run: interrupted before the run began");
  const bool resume = !a.resume_dir.empty();
  const std::string out_dir = resume ? a.resume_dir : a.out_dir;
  std::string scene_source;
  SceneSources sources = sourcesFrom(a);
  if (resume) {
    if (ExitCode rc = sourcesForResume(a, sources, scene_source); rc != kExitOk) return rc;
  }
  SceneSpec scene;
  try {
    scene = loadScene(sources);
  } catch (const SceneError& e) {
    std::cerr << "chipdem run: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::string resolved = printScene(scene);
  if (a.print_scene) {
    std::cout << resolved;
    return kExitOk;
  }
  if (out_dir.empty()) {
    std::cerr << "chipdem run: --out DIR is required (the folder for run.h5)\n";
    return kExitBadInput;
  }
  if (ExitCode rc = prepareOutputFolder("run", out_dir); rc != kExitOk) return rc;
  std::optional<RunFolderLock> lock;
  if (ExitCode rc = lockOutDir(out_dir, lock); rc != kExitOk) return rc;
  if (!resume && !a.overwrite) {
    if (ExitCode rc = refuseToReplaceResumable(out_dir); rc != kExitOk) return rc;
  }
  if (a.threads > 0) scene.numerics.threads = a.threads;
  return executeRun(a, scene, out_dir, resolved, scene_source, lock);
}

}  // namespace

CommandAction registerRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run a cutting scene and write DIR/run.h5");
  run->add_option("scene", args->scene_file, "Scene file (TOML); the embedded default when omitted")
      ->check(CLI::ExistingFile);
  run->add_option("--out,-o", args->out_dir, "Output folder (REQUIRED, except with --resume, --print-scene or --list-models)");
  run->add_option("--resume", args->resume_dir,
                  "Continue the run in DIR from DIR/checkpoint.h5 (written periodically and on Ctrl-C)");
  run->add_option("--set", args->sets, "Override a scene key: key=value (repeatable)");
  run->add_option("--preset", args->preset, "Resolution and numerics: preview | default | fine");
  run->add_option("--threads", args->threads, "OpenMP threads (0: all cores, or one below 1,000 discs where two are slower)")
      ->check(countFromZero(kMaxThreads, "all cores"));
  run->add_flag("--overwrite", args->overwrite,
                "Start afresh in a folder that holds an interrupted run (deletes its checkpoint)");
  run->add_flag("--allow-large", args->allow_large,
                "Run a scene above the size limits (1e6 discs, 1e7 steps, half the machine's memory)");
  run->add_flag("--print-scene", args->print_scene, "Print the full resolved scene and exit");
  run->add_flag("--list-models", args->list_models, "List the registered bond and contact laws");
  run->add_flag("--quiet,-q", args->quiet, "No progress and no summary on the terminal");
  run->add_flag("--phase-times", args->phase_times,
                "Time each thread's phases of the step: a table, and DIR/phase_times.csv");
#ifdef CHIPDEM_HAVE_RENDER
  run->add_flag("--render", args->render, "Render the frames, a movie and the plots when done");
#endif
  return [args] { return runCommand(*args); };
}

}  // namespace chipdem::app
