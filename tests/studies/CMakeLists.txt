# Study tests: parsing and its error paths, case ids, the plot image regression (synthetic rows),
# the smoke study end to end, resume after a killed case process, --case + --collect.
# Regenerate the plot baseline after an intended visual change with
#   CHIPDEM_REGENERATE_BASELINES=1 ./build/tests/studies/chipdem_study_tests --gtest_filter='StudyPlot*'
file(GLOB STUDY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(chipdem_study_tests ${STUDY_TEST_SOURCES})
chipdem_include_folders(chipdem_study_tests PRIVATE tests)
target_link_libraries(chipdem_study_tests PRIVATE studies render engine GTest::gtest GTest::gtest_main)
add_dependencies(chipdem_study_tests chipdem)  # the case processes run the real executable
target_compile_definitions(chipdem_study_tests PRIVATE
  CHIPDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHIPDEM_EXECUTABLE="$<TARGET_FILE:chipdem>"
  CHIPDEM_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
  CHIPDEM_STUDY_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/study_test_output")
chipdem_enable_render_shim(chipdem_study_tests)
gtest_discover_tests(chipdem_study_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS studies)
