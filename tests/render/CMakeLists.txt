# Render tests: image regression against tests/baselines/*.png, reader round trip, bad input.
# Regenerate the baselines after an intended visual change with
#   CHIPDEM_REGENERATE_BASELINES=1 ./build/tests/render/chipdem_render_tests
# (then look at the PNGs and commit them).
file(GLOB RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(chipdem_render_tests ${RENDER_TEST_SOURCES})
chipdem_include_folders(chipdem_render_tests PRIVATE tests)
target_link_libraries(chipdem_render_tests PRIVATE render engine GTest::gtest GTest::gtest_main)
target_compile_definitions(chipdem_render_tests PRIVATE
  CHIPDEM_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
  CHIPDEM_RENDER_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/render_test_output")
# The GLX shim (render/headless_context.cpp) must be exported by every executable that renders.
chipdem_enable_render_shim(chipdem_render_tests)
gtest_discover_tests(chipdem_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS render)
