cmake_minimum_required(VERSION 3.20)
# C is enabled because Debian's VTK config needs MPI::MPI_C (see shared notes on headless VTK).
project(chipdem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# No -ffast-math: results must be bit-identical and NaN checks must work.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# errno is never read: std::sqrt becomes one instruction, and loops with it vectorise
# (engine/laws/beam_block.cpp). The values are the same. No contraction into fused
# multiply-adds: a kernel compiled for AVX2 gives the baseline build's bits.
add_compile_options(-fno-math-errno -ffp-contract=off)

option(CHIPDEM_BUILD_TESTS "Build the test suite" ON)
option(CHIPDEM_BUILD_BENCH "Build the benchmarks" ON)
option(CHIPDEM_BUILD_RENDER "Build the VTK/OSMesa render module" ON)
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/render/CMakeLists.txt)
  set(CHIPDEM_BUILD_RENDER OFF)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_compile_options(-Wall -Wextra)
add_compile_definitions(CHIPDEM_VERSION="${PROJECT_VERSION}")
include(cmake/layers.cmake)
add_subdirectory(cli)
add_subdirectory(engine)
if(CHIPDEM_BUILD_RENDER)
  add_subdirectory(render)
  add_subdirectory(studies)
endif()
add_subdirectory(app)
if(CHIPDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CHIPDEM_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

install(DIRECTORY share/ DESTINATION share/chipdem)
