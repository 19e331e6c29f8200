include(GoogleTest)
find_package(GTest REQUIRED)

# Engine tests: unit tests and physics (analytic) tests, one executable.
file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp)
add_executable(chipdem_tests ${ENGINE_TEST_SOURCES})
chipdem_include_folders(chipdem_tests PRIVATE tests)
target_link_libraries(chipdem_tests PRIVATE engine GTest::gtest GTest::gtest_main)
target_compile_definitions(chipdem_tests PRIVATE
  CHIPDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CHIPDEM_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(chipdem_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# Tests too slow for every run (label `slow`, left out by scripts/test.sh): `ctest -L slow`.
add_test(NAME calibration.large_fracture_specimen
         COMMAND chipdem_tests --gtest_filter=CalibratedPreset.FractureTestsLongerThanTheCohesiveZone*)
set_tests_properties(calibration.large_fracture_specimen PROPERTIES
                     ENVIRONMENT CHIPDEM_SLOW_TESTS=1 TIMEOUT 5400 LABELS slow)

# Command-line tests drive the real executable.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(CHIPDEM_BUILD_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(CHIPDEM_BUILD_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studies/CMakeLists.txt)
  add_subdirectory(studies)
endif()

# bench/performance-report's table from a kept sample of the benchmarks' outputs.
add_test(NAME bench.performance_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/performance_report.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/bench-performance-report)
set_tests_properties(bench.performance_report PROPERTIES TIMEOUT 60 LABELS bench)
# bench/time-to-answer's tables from a kept sample of its outputs.
add_test(NAME bench.time_to_answer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/time_to_answer.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/bench-time-to-answer)
set_tests_properties(bench.time_to_answer PROPERTIES TIMEOUT 60 LABELS bench)

# Fuzzing the scene, study and --set parsers and the run.h5 reader (libFuzzer from clang,
# seeded): 10^5 inputs per target. Found inputs that broke something are kept in
# tests/fuzz/corpus/ and replayed on every run.
find_program(CHIPDEM_CLANGXX clang++)
if(CHIPDEM_CLANGXX)
  add_test(NAME fuzz.parsers
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run-fuzz.sh 100000 ${PROJECT_BINARY_DIR}/fuzz
                   $<TARGET_FILE:chipdem>)
  set_tests_properties(fuzz.parsers PROPERTIES TIMEOUT 900 LABELS "fuzz;faults")
endif()
