// Throughput of the DEM time step on the default cutting scene, per preset and thread count.
//   ./build/bench/chipdem_bench_cut
//   BM_CutStep/<preset>/<threads>/<core>: one iteration is a batch of kStepsPerBatch steps
//                                  (Simulation::advance) with the tool already in the material
//                                  (chip formation and tool contact under way). core >= 0 runs
//                                  the one thread on that core only: the cores of a shared
//                                  virtual machine can differ in speed (by 20-30 % on ours), so
//                                  an unpinned one-thread run measures whichever it landed on.
//                                  Compare two threads with each core, interleaved:
//                                  --benchmark_filter=default/ --benchmark_repetitions=6
//                                  --benchmark_enable_random_interleaving=true
// Counters: particle_steps_per_s (rate), particles, ns_per_particle_step.
// The scene is built and warmed up once per preset (outside any timed region): steps are run,
// on one thread, until the tool's x position exceeds kWarmupCutFraction of the
// cut length. The benchmarks of a preset share that simulation, so later ones continue the cut.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sched.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "engine/cutting/cutting_setup.h"
#include "engine/integrator/simulation.h"
#include "engine/scene/scene_loader.h"

namespace {

constexpr long kStepsPerBatch = 2000;
constexpr double kWarmupCutFraction = 0.3;

struct WarmCut {
  std::unique_ptr<chipdem::CuttingSetup> setup;  // owns the World the Simulation refers to
  std::unique_ptr<chipdem::Simulation> sim;
  long warmup_steps = 0;
};

WarmCut& warmCut(const std::string& preset) {
  static std::map<std::string, WarmCut> cache;
  WarmCut& c = cache[preset];
  if (c.sim) return c;

  const auto t0 = std::chrono::steady_clock::now();
  chipdem::SceneSources sources;
  sources.preset = preset;
  const chipdem::SceneSpec scene = chipdem::loadScene(sources);
  c.setup = std::make_unique<chipdem::CuttingSetup>(chipdem::buildCuttingSetup(scene));
  c.sim = std::make_unique<chipdem::Simulation>(c.setup->world, c.setup->params);
  const auto t1 = std::chrono::steady_clock::now();

  // One thread: on a small machine a busy second core makes the team's barriers very slow.
  omp_set_num_threads(1);
  const double warm_x = kWarmupCutFraction * c.setup->geometry.cut_length;
  while (c.setup->world.tool.position.x() <= warm_x && c.sim->steps() < c.setup->total_steps)
    c.sim->step();
  c.warmup_steps = c.sim->steps();
  const auto t2 = std::chrono::steady_clock::now();

  std::fprintf(stderr,
               "[%s] %zu particles, setup %.1f s, warm-up %ld steps (of %ld) in %.1f s, "
               "tool x = %.3g m (cut length %.3g m)\n",
               preset.c_str(), c.setup->world.particles.size(),
               std::chrono::duration<double>(t1 - t0).count(), c.warmup_steps,
               c.setup->total_steps, std::chrono::duration<double>(t2 - t1).count(),
               c.setup->world.tool.position.x(), c.setup->geometry.cut_length);
  return c;
}

// Holds the calling thread on one core for its lifetime (core < 0: leaves it as it is). Only
// one-thread runs are pinned, so the OpenMP pool's threads, started by a two-thread run, keep
// every core.
class PinnedToCore {
 public:
  explicit PinnedToCore(int core) : pinned_(core >= 0) {
    if (!pinned_) return;
    sched_getaffinity(0, sizeof before_, &before_);
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(core, &one);
    ok_ = sched_setaffinity(0, sizeof one, &one) == 0;
  }
  ~PinnedToCore() {
    if (pinned_) sched_setaffinity(0, sizeof before_, &before_);
  }
  bool ok() const { return !pinned_ || ok_; }

 private:
  bool pinned_, ok_ = false;
  cpu_set_t before_;
};

void BM_CutStep(benchmark::State& state, const std::string& preset) {
  WarmCut& c = warmCut(preset);
  const int threads = static_cast<int>(state.range(0));
  const PinnedToCore pin(static_cast<int>(state.range(1)));
  if (!pin.ok()) {
    state.SkipWithError("this core is not available");
    return;
  }
  omp_set_num_threads(threads);
  c.sim->step();  // let the team of this thread count start outside the timed loop

  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    c.sim->advance(kStepsPerBatch, [] { return true; });  // one team, as chipdem run has it
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const double particles = static_cast<double>(c.setup->world.particles.size());
  const double particle_steps =
      particles * static_cast<double>(kStepsPerBatch) * static_cast<double>(state.iterations());
  state.counters["particles"] = particles;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
  // Wall time of the timed loop over the particle-steps it ran (an inverted kIsRate counter
  // would print with an "s" suffix).
  state.counters["ns_per_particle_step"] = seconds * 1e9 / particle_steps;
  state.counters["threads"] = threads;
  state.counters["core"] = static_cast<double>(state.range(1));
  state.counters["tool_x_um"] = c.setup->world.tool.position.x() * 1e6;
  state.SetLabel(preset + ", " + std::to_string(kStepsPerBatch) + " steps/iter");
}

}  // namespace

BENCHMARK_CAPTURE(BM_CutStep, preview, std::string("preview"))
    ->Args({1, -1})
    ->Args({2, -1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(10);  // 2 x 20000 steps of the ~137000 left after the warm-up
BENCHMARK_CAPTURE(BM_CutStep, default, std::string("default"))
    ->Args({1, -1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, -1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);

BENCHMARK_MAIN();
