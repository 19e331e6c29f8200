// Two threads against one on the default cutting scene, in turn within one process, with a
// control for what the machine gives two threads.
//   ./build/bench/chipdem_bench_thread_pairs [rounds = 8] [steps per batch = 5000] [preset = default]
// (preset: the default scene's resolution preset, "preview" | "default" | "fine": 14 / 7 / 3.5 um
// discs: 1,644 of them at "default", 6,773 at "fine".)
// A shared virtual machine's cores are not always two: at times the host runs both of ours on
// one hardware thread (two independent threads then each run at half speed), and one core is
// often slower than the other. So each round runs, in a rotating order, four batches:
//   - one thread pinned to core 0, then one pinned to core 1;
//   - the team of two threads;
//   - two independent copies of the simulation at once, one thread pinned to each core: the
//     most any split of the work over these two cores could give in that round ("copies").
// A round's team / copies is the team's parallel efficiency on whatever the host gave; copies
// over the mean of the cores alone is what the host gave (2 with two whole cores). Each round
// also times a cache line passed between the two cores: the team shares lines at its chunks'
// bounds and barriers, the copies none, and on this VM the time is 60-80 ns at some times and
// 220-250 ns at others (where the host places our two vCPUs). Ratios are taken within a
// round; the summary gives medians, and the team's speed-up over the rounds in which the host
// gave two whole cores (copies >= 1.9x the mean of the cores), near ones and far ones apart.
// The scene is warmed up first (one thread, up to 30 % of the cut, as bench_cut); the second
// copy starts from the first's state there. At the end, one more batch on core 1 alone and
// one with the team, with their phases timed (engine/team/phase_times.h), side by side.
#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "engine/cutting/cutting_setup.h"
#include "engine/integrator/simulation.h"
#include "engine/scene/scene_loader.h"

namespace {

constexpr double kWholeCores = 1.9;  // copies over the mean of the cores alone, for "two whole cores"
constexpr double kNearCoresNs = 150;  // a line passed between the cores faster than this: near cores

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void pinTo(const cpu_set_t& cores) { pthread_setaffinity_np(pthread_self(), sizeof cores, &cores); }

void pinToCore(int core) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(core, &one);
  pinTo(one);
}

double secondsFor(chipdem::Simulation& sim, long steps) {
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(steps, [] { return true; });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The two copies at once, one pinned thread each; each copy's own rate, summed.
double copiesRate(chipdem::Simulation& a, chipdem::Simulation& b, long steps, double particles) {
  double seconds[2] = {0, 0};
  chipdem::Simulation* sims[2] = {&a, &b};
  std::vector<std::thread> threads;
  for (int c = 0; c < 2; ++c)
    threads.emplace_back([&, c] {
      pinToCore(c);
      omp_set_num_threads(1);  // this thread's own ICV: its copy runs without a team
      sims[c]->step();
      seconds[c] = secondsFor(*sims[c], steps);
    });
  for (std::thread& t : threads) t.join();
  return particles * static_cast<double>(steps) * (1 / seconds[0] + 1 / seconds[1]) * 1e-6;
}

// One-way time of a cache line between core 0 and core 1, ns: two pinned threads take turns
// to increment one atomic counter.
double coreToCoreNs() {
  constexpr long kPasses = 20000;
  alignas(64) std::atomic<long> turn{0};
  const auto play = [&turn](long first) {
    for (long k = first; k < 2 * kPasses; k += 2) {
      while (turn.load(std::memory_order_acquire) != k) {
      }
      turn.store(k + 1, std::memory_order_release);
    }
  };
  std::thread other([&] {
    pinToCore(1);
    play(1);
  });
  pinToCore(0);
  const auto t0 = std::chrono::steady_clock::now();
  play(0);
  other.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s / (2 * kPasses) * 1e9;
}

// The phase profile of one batch (Simulation::enablePhaseTimes) on `threads` threads.
chipdem::PhaseTimesReport profiledBatch(chipdem::Simulation& sim, int threads, long steps) {
  omp_set_num_threads(threads);
  sim.step();
  sim.enablePhaseTimes(true);
  sim.clearPhaseTimes();
  secondsFor(sim, steps);
  chipdem::PhaseTimesReport r = sim.phaseTimes();
  sim.enablePhaseTimes(false);
  return r;
}

// Per phase: one thread's us per step against each of the team's threads, and what the team
// spends on it beyond the one thread (its threads' sum minus the one: waits, and work that
// grows when two cores share the discs' lines).
void printPhaseComparison(const chipdem::PhaseTimesReport& one, const chipdem::PhaseTimesReport& team) {
  const auto us = [](const chipdem::PhaseTimesReport& r, int t, int k) {  // 0 for a thread not in r
    return t < static_cast<int>(r.seconds.size()) ? r.usPerStep(t, static_cast<chipdem::TeamPhase>(k)) : 0.0;
  };
  std::printf("phase profile, us per step (one batch each; core 1 alone, then the team of two):\n");
  std::printf("%-17s %9s %10s %10s %12s\n", "phase", "1 thread", "thread 0", "thread 1", "team - one");
  double sums[3] = {0, 0, 0};
  for (int k = 0; k < chipdem::kTeamPhaseCount; ++k) {
    const double a = us(one, 0, k), b = us(team, 0, k), c = us(team, 1, k);
    std::printf("%-17s %9.2f %10.2f %10.2f %+12.2f\n", chipdem::teamPhaseName(static_cast<chipdem::TeamPhase>(k)), a, b,
                c, b + c - a);
    sums[0] += a;
    sums[1] += b;
    sums[2] += c;
  }
  std::printf("%-17s %9.2f %10.2f %10.2f %+12.2f\n", "all", sums[0], sums[1], sums[2], sums[1] + sums[2] - sums[0]);
}

struct Round {
  double core0, core1, team, copies, line_ns;
  double mean() const { return 0.5 * (core0 + core1); }
  bool wholeCores() const { return copies >= kWholeCores * mean(); }
  bool nearCores() const { return line_ns < kNearCoresNs; }
};

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 8;
  const long batch = argc > 2 ? std::atol(argv[2]) : 5000;
  const std::string preset = argc > 3 ? argv[3] : "default";
  if (rounds < 1 || batch < 1 || omp_get_num_procs() < 2) {
    std::fprintf(stderr, "usage: %s [rounds >= 1] [steps per batch >= 1] [preview | default | fine], on a machine of 2 or more cores\n", argv[0]);
    return 2;
  }
  chipdem::SceneSources sources;
  sources.preset = preset;
  chipdem::SceneSpec scene;
  try {
    scene = chipdem::loadScene(sources);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  chipdem::CuttingSetup setup = chipdem::buildCuttingSetup(scene);
  chipdem::Simulation sim(setup.world, setup.params);
  cpu_set_t all;
  sched_getaffinity(0, sizeof all, &all);
  omp_set_num_threads(1);
  while (setup.world.tool.position.x() <= 0.3 * setup.geometry.cut_length) sim.step();
  chipdem::World copy_world = setup.world;
  chipdem::Simulation copy(copy_world, setup.params);
  omp_set_num_threads(2);
  sim.step();  // the pool's second thread starts while every core is allowed
  const double particles = static_cast<double>(setup.world.particles.size());
  const long needed = static_cast<long>(rounds) * 4 * (batch + 1) + 2 * (batch + 1);  // + the profile
  if (sim.steps() + needed > setup.total_steps) {
    std::fprintf(stderr, "%ld steps asked, %ld left in the cut: fewer rounds or shorter batches\n", needed,
                 setup.total_steps - sim.steps());
    return 2;
  }
  std::printf("%.0f discs; M particle-steps/s per batch of %ld steps\n", particles, batch);
  std::vector<Round> all_rounds;
  for (int r = 0; r < rounds; ++r) {
    Round round{};
    round.line_ns = coreToCoreNs();
    for (int k = 0; k < 4; ++k) {
      const int run = (r + k) % 4;
      if (run == 3) {
        round.copies = copiesRate(sim, copy, batch, particles);
        continue;
      }
      if (run < 2) pinToCore(run);
      else pinTo(all);
      omp_set_num_threads(run < 2 ? 1 : 2);
      sim.step();  // the balancer's split for this team is known from the last batch
      const double rate = particles * static_cast<double>(batch) / secondsFor(sim, batch) * 1e-6;
      (run == 0 ? round.core0 : run == 1 ? round.core1 : round.team) = rate;
    }
    pinTo(all);
    all_rounds.push_back(round);
    std::printf("round %d: core 0 %.2f, core 1 %.2f, 2 threads %.2f, 2 copies %.2f; 2 threads / mean of cores %.3f, "
                "copies / mean %.3f, 2 threads / copies %.3f; line between the cores %.0f ns%s\n",
                r + 1, round.core0, round.core1, round.team, round.copies, round.team / round.mean(),
                round.copies / round.mean(), round.team / round.copies, round.line_ns,
                round.wholeCores() ? "" : "  (not two whole cores)");
  }
  std::vector<double> vs_faster, vs_mean, capacity, efficiency, line_ns;
  std::vector<double> whole_vs_mean[2], whole_vs_faster[2], whole_efficiency[2];  // [near cores]
  for (const Round& q : all_rounds) {
    vs_faster.push_back(q.team / std::max(q.core0, q.core1));
    vs_mean.push_back(q.team / q.mean());
    capacity.push_back(q.copies / q.mean());
    efficiency.push_back(q.team / q.copies);
    line_ns.push_back(q.line_ns);
    if (q.wholeCores()) {
      whole_vs_mean[q.nearCores()].push_back(q.team / q.mean());
      whole_vs_faster[q.nearCores()].push_back(q.team / std::max(q.core0, q.core1));
      whole_efficiency[q.nearCores()].push_back(q.team / q.copies);
    }
  }
  std::printf("medians of %d rounds: 2 threads / the faster core %.3f, / the mean of the cores %.3f; "
              "2 copies / the mean %.3f; 2 threads / 2 copies %.3f; line between the cores %.0f ns\n",
              rounds, median(vs_faster), median(vs_mean), median(capacity), median(efficiency), median(line_ns));
  for (int near = 1; near >= 0; --near) {
    const char* which = near ? "near cores (line < 150 ns)" : "far cores (line >= 150 ns)";
    if (whole_vs_mean[near].empty()) {
      std::printf("%s with two whole cores (2 copies >= %.1fx the mean): no round\n", which, kWholeCores);
      continue;
    }
    std::printf("%s with two whole cores (2 copies >= %.1fx the mean), %zu rounds: 2 threads / the mean of the "
                "cores %.3f, / the faster core %.3f, / 2 copies %.3f (medians)\n",
                which, kWholeCores, whole_vs_mean[near].size(), median(whole_vs_mean[near]),
                median(whole_vs_faster[near]), median(whole_efficiency[near]));
  }
  pinToCore(1);
  const chipdem::PhaseTimesReport one = profiledBatch(sim, 1, batch);
  pinTo(all);
  printPhaseComparison(one, profiledBatch(sim, 2, batch));
  return 0;
}
