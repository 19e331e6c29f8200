// Two threads against one on the default cutting scene, in turn within one process, with the
// one-thread runs pinned to each core. The cores of a shared virtual machine differ in speed
// (by 20-30 % on ours, and not always the same one), so a one-thread figure depends on where it
// ran, and runs minutes apart meet different neighbours. Each round runs, in a rotating order,
// a batch on core 0 alone, one on core 1 alone and one on two threads; the ratios are taken
// within a round.
//   ./build/bench/chipdem_bench_thread_pairs [rounds = 6] [steps per batch = 8000]
// The scene is warmed up first (one thread, up to 30 % of the cut, as bench_cut).
#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/run/cutting_setup.h"
#include "engine/run/simulation.h"
#include "engine/scene/scene_loader.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void pinTo(const cpu_set_t& cores) { sched_setaffinity(0, sizeof cores, &cores); }

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 6;
  const long batch = argc > 2 ? std::atol(argv[2]) : 8000;
  if (rounds < 1 || batch < 1 || omp_get_num_procs() < 2) {
    std::fprintf(stderr, "usage: %s [rounds >= 1] [steps per batch >= 1], on a machine of 2 or more cores\n", argv[0]);
    return 2;
  }
  chipdem::SceneSources sources;
  sources.preset = "default";
  const chipdem::SceneSpec scene = chipdem::loadScene(sources);
  chipdem::CuttingSetup setup = chipdem::buildCuttingSetup(scene);
  chipdem::Simulation sim(setup.world, setup.params);
  cpu_set_t all;
  sched_getaffinity(0, sizeof all, &all);
  omp_set_num_threads(1);
  while (setup.world.tool.position.x() <= 0.3 * setup.geometry.cut_length) sim.step();
  omp_set_num_threads(2);
  sim.step();  // the pool's second thread starts while every core is allowed
  const double particles = static_cast<double>(setup.world.particles.size());
  const long needed = static_cast<long>(rounds) * 3 * (batch + 1);
  if (sim.steps() + needed > setup.total_steps) {
    std::fprintf(stderr, "%ld steps asked, %ld left in the cut: fewer rounds or shorter batches\n", needed,
                 setup.total_steps - sim.steps());
    return 2;
  }
  std::vector<double> core0, core1, two, vs_faster, vs_mean;
  for (int r = 0; r < rounds; ++r) {
    double rate[3];  // M particle-steps/s: core 0, core 1, two threads
    for (int k = 0; k < 3; ++k) {
      const int run = (r + k) % 3;
      if (run < 2) {
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(run, &one);
        pinTo(one);
      } else {
        pinTo(all);
      }
      omp_set_num_threads(run < 2 ? 1 : 2);
      sim.step();  // the balancer's split for this team is known from the last batch
      const auto t0 = std::chrono::steady_clock::now();
      sim.advance(batch, [] { return true; });
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rate[run] = particles * static_cast<double>(batch) / s * 1e-6;
    }
    pinTo(all);
    core0.push_back(rate[0]);
    core1.push_back(rate[1]);
    two.push_back(rate[2]);
    vs_faster.push_back(rate[2] / std::max(rate[0], rate[1]));
    vs_mean.push_back(rate[2] / (0.5 * (rate[0] + rate[1])));
    std::printf("round %d: core 0 %.2f, core 1 %.2f, 2 threads %.2f M particle-steps/s\n", r + 1, rate[0],
                rate[1], rate[2]);
  }
  std::printf("medians of %d rounds of %ld steps: core 0 %.2f, core 1 %.2f, 2 threads %.2f M particle-steps/s; "
              "2 threads / the faster core %.3f, / the mean of the cores %.3f\n",
              rounds, batch, median(core0), median(core1), median(two), median(vs_faster), median(vs_mean));
  return 0;
}
