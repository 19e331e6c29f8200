# Side by side with LAMMPS (issue 6): the chipdem driver of bench/compare-lammps. Plain
# executable (no Google Benchmark), so it is built whether or not that library is found.
add_executable(chipdem_compare_granular compare_lammps.cpp)
target_link_libraries(chipdem_compare_granular PRIVATE engine OpenMP::OpenMP_CXX)

# Cost per particle-step and memory per particle from 10^4 to 10^6 discs (plain executable).
add_executable(chipdem_bench_scaling bench_scaling.cpp)
target_link_libraries(chipdem_bench_scaling PRIVATE engine OpenMP::OpenMP_CXX)

# Two threads against one on the default cut, in turn, one thread pinned to each core.
add_executable(chipdem_bench_thread_pairs bench_thread_pairs.cpp)
target_link_libraries(chipdem_bench_thread_pairs PRIVATE engine OpenMP::OpenMP_CXX)

# The memory bandwidth by working-set size: the limit the step's traffic is compared with.
add_executable(chipdem_bench_bandwidth bench_bandwidth.cpp)
target_link_libraries(chipdem_bench_bandwidth PRIVATE OpenMP::OpenMP_CXX)

# Benchmarks (Google Benchmark, only when found).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped")
  return()
endif()
if(TARGET render)
  add_executable(chipdem_bench_render bench_render.cpp)
  target_link_libraries(chipdem_bench_render PRIVATE render benchmark::benchmark)
  # Renders, so it must export the GLX shim (render/headless_context.cpp).
  chipdem_enable_render_shim(chipdem_bench_render)
endif()

# Time-step throughput (particle-steps/s) on the default cutting scene, per preset and threads.
add_executable(chipdem_bench_cut bench_cut.cpp)
target_link_libraries(chipdem_bench_cut PRIVATE engine benchmark::benchmark OpenMP::OpenMP_CXX)

# The OpenMP team's fork + join and barrier costs (what bounds two threads on a small step).
add_executable(chipdem_bench_team bench_team.cpp)
target_link_libraries(chipdem_bench_team PRIVATE engine benchmark::benchmark OpenMP::OpenMP_CXX)

# The block kernels alone, in L1: the arithmetic floor of the bond phase.
add_executable(chipdem_bench_block bench_block.cpp)
target_link_libraries(chipdem_bench_block PRIVATE engine benchmark::benchmark)
