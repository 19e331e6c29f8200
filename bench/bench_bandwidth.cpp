// The memory bandwidth this machine sustains, by working-set size, on 1 and more threads: the
// limit the time step's traffic is measured against (docs/performance.md, "bandwidth").
// Each kernel streams over arrays of doubles; each thread owns a contiguous slice, first
// touched by that thread. The figures count what the memory bus carries with write-allocate
// caches: a line stored to is first read, then written back (STREAM's count leaves the read
// out: its triad is 3/4 of the figure here).
// Usage: chipdem_bench_bandwidth [largest_MiB] [threads] [smallest_MiB]   (sizes x 4 from the
// smallest, 64 KiB unless given, up to the largest)
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

struct Kernel {
  const char* name;
  int arrays;             // arrays it touches (each of the working set's size / arrays)
  int bytes_per_element;  // line traffic per element: 8 a read, 16 a store (fill + write-back)
};

// read: s += a; write: a = q; scale: b = q a; update: a += q b (a kick); triad: a = b + q c.
constexpr Kernel kKernels[] = {
    {"read", 1, 8}, {"write", 1, 16}, {"scale", 2, 24}, {"update", 2, 24}, {"triad", 3, 32}};

volatile double g_sink = 0.0;  // keeps the read kernel's sums alive

void runKernel(int kernel, double* a, double* b, double* c, long n, double q) {
  switch (kernel) {
    case 0: {  // eight sums side by side: one would be bound by the add's latency, not memory
      double s[8] = {};
      long i = 0;
      for (; i + 8 <= n; i += 8)
        for (int k = 0; k < 8; ++k) s[k] += a[i + k];
      for (; i < n; ++i) s[0] += a[i];
      g_sink = g_sink + s[0] + s[1] + s[2] + s[3] + s[4] + s[5] + s[6] + s[7];
      break;
    }
    case 1:
#pragma omp simd
      for (long i = 0; i < n; ++i) a[i] = q;
      break;
    case 2:
#pragma omp simd
      for (long i = 0; i < n; ++i) b[i] = q * a[i];
      break;
    case 3:
#pragma omp simd
      for (long i = 0; i < n; ++i) a[i] += q * b[i];
      break;
    default:
#pragma omp simd
      for (long i = 0; i < n; ++i) a[i] = b[i] + q * c[i];
      break;
  }
}

// One thread's slice of the three arrays, allocated and first touched by that thread.
struct Slice {
  std::vector<double> a, b, c;
};

// Seconds for `passes` passes of the kernel over every thread's slice of n doubles per array.
double timePasses(int kernel, std::vector<Slice>& slices, long n, long passes, int threads) {
  double seconds = 0.0;
#pragma omp parallel num_threads(threads)
  {
    Slice& s = slices[omp_get_thread_num()];
#pragma omp barrier
    const double t0 = omp_get_wtime();
    for (long p = 0; p < passes; ++p)
      runKernel(kernel, s.a.data(), s.b.data(), s.c.data(), n, 1.0 + 1e-12 * static_cast<double>(p));
#pragma omp barrier
#pragma omp single
    seconds = omp_get_wtime() - t0;
  }
  return seconds;
}

// GB/s of line traffic: the median and the best of five timings of at least 40 ms each.
void measure(int kernel, std::vector<Slice>& slices, long n, int threads, double& median,
             double& best) {
  long passes = 1;
  while (timePasses(kernel, slices, n, passes, threads) < 0.04) passes *= 2;
  std::vector<double> rates;
  for (int r = 0; r < 5; ++r) {
    const double s = timePasses(kernel, slices, n, passes, threads);
    rates.push_back(static_cast<double>(kKernels[kernel].bytes_per_element) * n * passes * threads /
                    s / 1e9);
  }
  std::sort(rates.begin(), rates.end());
  median = rates[2];
  best = rates.back();
}

void allocate(std::vector<Slice>& slices, long n, int threads) {
#pragma omp parallel num_threads(threads)
  {
    Slice& s = slices[omp_get_thread_num()];
    for (auto* v : {&s.a, &s.b, &s.c}) {
      v->assign(static_cast<std::size_t>(n), 0.0);  // first touch on this thread
      for (long i = 0; i < n; ++i) (*v)[i] = 1.0 + 1e-9 * static_cast<double>(i);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const double largest_mib = argc > 1 ? std::atof(argv[1]) : 1024.0;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
  const double smallest_mib = argc > 3 ? std::atof(argv[3]) : 0.0625;
  if (!(smallest_mib >= 0.0625) || largest_mib < smallest_mib || threads < 1) {
    std::fprintf(stderr, "usage: %s [largest_MiB] [threads >= 1] [smallest_MiB >= 0.0625, <= largest]\n",
                 argv[0]);
    return 2;
  }
  std::printf("line traffic in GB/s (median of 5, best in brackets), %d thread(s); the working "
              "set is all threads' arrays together\n%12s", threads, "working set");
  for (const Kernel& k : kKernels) std::printf("  %18s", k.name);
  std::printf("\n");
  std::vector<Slice> slices(static_cast<std::size_t>(threads));
  for (double mib = smallest_mib; mib <= largest_mib * 1.0001; mib *= 4.0) {
    std::printf("%8.4g MiB", mib);
    for (int k = 0; k < static_cast<int>(std::size(kKernels)); ++k) {
      const double per_thread_bytes = mib * 1048576.0 / threads;
      const long n = std::max(64L, static_cast<long>(per_thread_bytes / 8.0 / kKernels[k].arrays));
      allocate(slices, n, threads);
      double median = 0.0, best = 0.0;
      measure(k, slices, n, threads, median, best);
      std::printf("  %8.1f (%7.1f)", median, best);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}
