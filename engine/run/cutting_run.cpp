#include "engine/run/cutting_run.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "engine/integrator/diagnostics.h"
#include "engine/io/checkpoint.h"
#include "engine/run/checkpointer.h"
#include "engine/run/force_sampler.h"
#include "engine/run/frame_writer.h"
#include "engine/run/progress_reporter.h"
#include "engine/run/run_clock.h"
#include "engine/run/steady_force_stop.h"
#include "engine/run/summarise_run.h"
#include "engine/run/thread_tuning.h"
#include "engine/team/parallel.h"

namespace chipdem {
namespace {

namespace fs = std::filesystem;

long stepsPer(double interval_s, double dt) {
  return std::max(1L, static_cast<long>(std::llround(interval_s / dt)));
}

// 0: none by simulated time.
long checkpointSteps(const RunContext& run) {
  const double interval_us = run.scene.output.checkpoint_interval_us;
  return interval_us > 0 ? stepsPer(interval_us * 1e-6, run.setup.params.time_step) : 0;
}

// Results do not depend on the thread count, only the speed does: small scenes run on one
// thread, and by default the run times one thread against all of them as it goes.
void chooseThreads(const SceneSpec& scene, const CuttingSetup& setup) {
  if (scene.numerics.threads > 0)
    omp_set_num_threads(scene.numerics.threads);
  else if (static_cast<long>(setup.world.particles.size()) < kParallelMinParticles)
    omp_set_num_threads(1);
}

std::string describeSetup(const SceneSpec& scene, const CuttingSetup& setup, const RunSize& size) {
  std::ostringstream s;
  s << describeRunSize(size) << "; critical step " << setup.critical.time_step << " s x safety "
    << scene.numerics.time_step_safety_factor << " -> time step " << setup.params.time_step << " s";
  if (scene.numerics.mass_scaling_factor != 1) s << "; mass scaling x" << scene.numerics.mass_scaling_factor;
  return s.str();
}

CheckpointHeader checkpointHeader(const SceneSpec& scene, const RunOptions& opt) {
  CheckpointHeader header;
  header.program_version = CHIPDEM_VERSION;
  header.scene_hash = hex64(fnv1a(opt.resolved_scene_toml));
  header.resolved_toml = opt.resolved_scene_toml;
  header.scene_source = opt.scene_source;
  header.preset = scene.preset;
  return header;
}

// A resumed run's state from its checkpoint, and run.h5 reopened from what the checkpoint covers.
std::unique_ptr<RunWriter> resumeRun(const RunOptions& opt, const std::string& checkpoint_path,
                                     const std::string& h5_path, CuttingSetup& setup, Simulation& sim,
                                     RunLoopState& loop) {
  try {
    SimulationState sim_state;
    readCheckpointState(checkpoint_path, setup.world, sim_state, loop);
    sim.restoreState(sim_state);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError("checkpoint " + checkpoint_path + ": " + e.what());
  }
  RunWriter::Resume r;
  r.frames = loop.frames;
  r.samples = loop.samples;
  r.frame_times = loop.frame_times;
  r.thickness_m = setup.geometry.thickness;
  r.resolved_toml = opt.resolved_scene_toml;
  try {
    return std::make_unique<RunWriter>(h5_path, r);
  } catch (const SceneMismatch& e) {
    throw CheckpointError("checkpoint " + checkpoint_path + " belongs to another scene than " + h5_path +
                          " (copied from another run folder?)");
  } catch (const h5::IoError& e) {  // the run file is an input here: damaged or missing
    const std::string what = e.what();
    throw CheckpointError("cannot resume " + h5_path + ": " +
                          (what.find(h5_path) == std::string::npos ? what + " (the file is damaged)" : what));
  }
}

// The observers after each step, in this order: the stop judges the sample just taken, the
// frame shows it and the checkpoint counts both.
struct RunObservers {
  RunObservers(const RunContext& run, const RunClock& clock, const CheckpointHeader& header,
               const std::string& checkpoint_path, int max_threads, bool show_progress);
  ThreadTuning tuning;
  ForceSampler forces;
  SteadyForceStop target;
  FrameWriter frames;
  Checkpointer checkpointer;
  ProgressReporter progress;
  std::vector<RunObserver*> inOrder() { return {&tuning, &forces, &target, &frames, &checkpointer, &progress}; }
};

long sampleSteps(const RunContext& run) {
  return stepsPer(run.scene.output.force_sample_interval_us * 1e-6, run.setup.params.time_step);
}

RunObservers::RunObservers(const RunContext& run, const RunClock& clock, const CheckpointHeader& header,
                           const std::string& checkpoint_path, int max_threads, bool show_progress)
    : tuning(run.scene.numerics.threads == 0 && max_threads > 1, max_threads, clock),
      forces(run, sampleSteps(run)),
      target(run, forces, sampleSteps(run)),
      frames(run, forces, stepsPer(run.scene.output.frame_interval_us * 1e-6, run.setup.params.time_step)),
      checkpointer(run, forces, target, clock, header, checkpoint_path, checkpointSteps(run),
                   run.scene.output.checkpoint_interval_wall_s),
      progress(run, forces, target, show_progress) {}

// Steps to the end of the cut or to the sample that resolved its steady force (Completed), to a
// stop (checkpointed: Interrupted) or to a diagnostic (Failed); a completed run takes out the
// discs past the outflow boundary and ends with a frame and a sample.
void stepToEnd(Simulation& sim, const CuttingSetup& setup, const RunOptions& opt, RunObservers& o,
               RunSummary& sum) {
  const std::vector<RunObserver*> observers = o.inOrder();
  try {
    const auto stopWanted = [&] {
      return (opt.stop_requested && opt.stop_requested->load(std::memory_order_relaxed)) ||
             (opt.stop_after_steps > 0 && sim.steps() >= opt.stop_after_steps);
    };
    const auto afterStep = [&] { return observeStep(observers, sim.steps()) && !stopWanted(); };
    while (sim.steps() < setup.total_steps && !o.target.resolved()) {
      if (stopWanted()) {
        o.checkpointer.write();
        sum.status = RunStatus::Interrupted;
        sum.message = "interrupted at step " + std::to_string(sim.steps()) +
                      "; continue with chipdem run --resume " + opt.out_dir;
        break;
      }
      o.tuning.setTeamSize();
      sim.advance(setup.total_steps - sim.steps(), afterStep);
    }
    if (sum.status != RunStatus::Completed) return;
    sum.stop_reason = o.target.reason();
    sim.applyOutflowBoundary();  // those crossed since the last list build
    if (!o.frames.due(sim.steps())) o.frames.act();
    if (o.forces.hasPartialSample()) o.forces.sample(true);
  } catch (const SimulationError& e) {
    sum.status = RunStatus::Failed;
    sum.message = e.what();
  }
}

void writeResults(const RunContext& run, const RunSummary& sum, const std::string& xdmf_path) {
  run.writer.writeBonds(run.world().bonds);
  run.writer.writeContour(run.world().tool.contour, run.sim.time(), run.geometry().thickness);
  run.writer.writeSummary(sum);
  writeXdmf(xdmf_path, "run.h5", sum.particles, run.writer.frameTimes());
}

}  // namespace

RunOutcome runCut(const SceneSpec& scene, const RunOptions& opt) {
  RunOutcome out;
  out.h5_path = (fs::path(opt.out_dir) / "run.h5").string();
  out.xdmf_path = (fs::path(opt.out_dir) / "run.xdmf").string();
  const std::string checkpoint_path = (fs::path(opt.out_dir) / "checkpoint.h5").string();

  checkRunSize(estimateRunSize(scene, omp_get_max_threads()), scene, opt.size_limits, machineMemoryBytes());
  CuttingSetup setup = buildCuttingSetup(scene);
  chooseThreads(scene, setup);
  const int max_threads = omp_get_max_threads();
  const RunSize size = measureRunSize(setup, max_threads);
  checkRunSize(size, scene, opt.size_limits, machineMemoryBytes());
  if (opt.info) opt.info(describeSetup(scene, setup, size));

  CheckpointHeader header = checkpointHeader(scene, opt);
  if (opt.resume) {
    const CheckpointHeader stored = readCheckpointHeader(checkpoint_path);
    if (stored.scene_hash != header.scene_hash)
      throw CheckpointError("checkpoint " + checkpoint_path + " was written for another scene than the one being resumed");
    header.scene_source = stored.scene_source;
  }

  RunClock clock;
  Simulation sim(setup.world, setup.params);
  sim.enablePhaseTimes(opt.phase_times);
  RunLoopState loop;
  std::unique_ptr<RunWriter> writer;
  if (opt.resume) {
    writer = resumeRun(opt, checkpoint_path, out.h5_path, setup, sim, loop);
    std::ostringstream s;
    s << "resuming from " << checkpoint_path << " at step " << sim.steps() << ", t = " << sim.time() * 1e6 << " us";
    if (opt.info) opt.info(s.str());
    clock.addEarlierProcesses(loop.wall_s);
  } else {
    std::error_code ec;  // a checkpoint of an earlier run in this folder no longer applies
    fs::remove(checkpoint_path, ec);
    writer = std::make_unique<RunWriter>(out.h5_path);
    writer->writeStatic({opt.resolved_scene_toml, opt.scene_source, scene.preset}, setup, scene);
  }

  const RunContext run{scene, setup, sim, *writer};
  RunObservers observers(run, clock, header, checkpoint_path, max_threads, opt.show_progress);
  if (opt.resume) observers.forces.restore(loop);

  RunSummary& sum = out.summary;
  if (!opt.resume) observers.frames.act();
  if (opt.steps_begin) opt.steps_begin();
  stepToEnd(sim, setup, opt, observers, sum);
  observers.progress.finish();
  if (observers.forces.hasPartialSample()) observers.forces.sample(false);

  RunTotals totals;
  totals.wall_s = clock.total();
  totals.max_threads = max_threads;
  totals.all_threads_step_share = observers.tuning.allThreadsStepShare();
  if (observers.target.resolved()) totals.resolved_at_mm = observers.target.last().to_mm;
  summariseRun(run, observers.forces, totals, sum);
  observers.tuning.restoreThreads();
  out.phase_times = sim.phaseTimes();
  writeResults(run, sum, out.xdmf_path);
  writer.reset();  // run.h5 closed before the checkpoint goes
  if (sum.status == RunStatus::Completed) {
    std::error_code ec;  // nothing is left to resume
    fs::remove(checkpoint_path, ec);
  }
  return out;
}

}  // namespace chipdem
