#pragma once
// Static partition of [0, n) over the OpenMP team: thread t gets one contiguous chunk, chunks
// in thread order. Results gathered per chunk in thread order are therefore in index order,
// whatever the thread count.
#include <omp.h>

#include <algorithm>

namespace chipdem {

// Below this many items a team costs more than it saves (and, on a loaded machine, a
// descheduled thread stalls the barrier); the result does not depend on it.
inline constexpr long kParallelMinItems = 2048;

// Below this many awake discs the step runs without a team: its four barriers cost more than
// the work they share (bench/bench_cut.cpp, 2 cores: 387 discs 9.2 -> 8.3 M particle-steps/s
// with 2 threads, 1,644 discs 9.5 -> 12.1), and far more on a loaded machine (an 11-disc
// cantilever took > 600 s for 60,000 steps in CI).
inline constexpr long kParallelMinParticles = 1000;

template <class Fn>
void forEachChunk(long n, Fn&& fn) {
#pragma omp parallel if (n >= kParallelMinItems)
  {
    const long threads = omp_get_num_threads();
    const long t = omp_get_thread_num();
    const long lo = n * t / threads, hi = n * (t + 1) / threads;
    fn(lo, hi, static_cast<int>(t));
  }
}

}  // namespace chipdem
