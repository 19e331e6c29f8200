// What the OpenMP team's synchronisation costs on this machine: the step meets its team at a
// fork, two barriers and a join (engine/integrator/simulation.cpp), so these bound how far two
// threads can speed up a step of a small scene. BM_ForkJoin's time is one fork + join;
// BM_Barrier1000's is a thousand barriers in one region (so its us are ns per barrier), and
// BM_TeamBarrier1000's the same with the step's own barrier.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "engine/team/team_barrier.h"

namespace {

void BM_ForkJoin(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  long sum = 0;
  for (auto _ : state) {
#pragma omp parallel num_threads(threads) reduction(+ : sum)
    sum += omp_get_thread_num();
  }
  benchmark::DoNotOptimize(sum);
}

void BM_Barrier1000(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  constexpr int kBarriers = 1000;  // per iteration, in one region: the fork and join amortised
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    for (int k = 0; k < kBarriers; ++k) {
#pragma omp barrier
    }
  }
}

// The step's own barrier (engine/team/team_barrier.h), a thousand in one region.
void BM_TeamBarrier1000(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  constexpr int kBarriers = 1000;
  chipdem::TeamBarrier barrier;
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    for (int k = 0; k < kBarriers; ++k) barrier.wait(threads);
  }
}

}  // namespace

BENCHMARK(BM_ForkJoin)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Barrier1000)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TeamBarrier1000)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
