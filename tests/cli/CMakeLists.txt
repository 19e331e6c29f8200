# Command-line tests: drive the real executable as a user would.
set(CLI_TEST_ENV "CHIPDEM=$<TARGET_FILE:chipdem>")
set(CLI_TESTS bad_input interrupt print_scene resume resume_errors disk_full keep_resumable size_and_stop target_stop)
if(CHIPDEM_BUILD_RENDER)
  list(APPEND CLI_TESTS study study_orphans validate one_answer incomplete_run)  # `chipdem study` and `validate` come with the render module
endif()
foreach(name ${CLI_TESTS})
  add_test(NAME cli.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:chipdem>
                   ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()

# The fault campaign (scripts/kill_resume_trials.sh): run, render and study killed at 20 random
# moments each, resumed or rerun, compared bit for bit with chipdem_run_digest (about a minute).
add_executable(chipdem_run_digest run_digest.cpp)
target_link_libraries(chipdem_run_digest PRIVATE engine)
if(CHIPDEM_BUILD_RENDER)
  add_test(NAME cli.kill_campaign
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/kill_resume_trials.sh $<TARGET_FILE:chipdem>
                   $<TARGET_FILE:chipdem_run_digest> ${CMAKE_CURRENT_BINARY_DIR}/kill_campaign 20 1)
  set_tests_properties(cli.kill_campaign PROPERTIES TIMEOUT 600 LABELS "cli;faults")
endif()

# The Slurm recipe of docs/studies.md on a real Slurm started on this machine (root; installs
# slurm-wlm and munge when missing, skips where it cannot). Label `slurm`.
if(CHIPDEM_BUILD_RENDER)
  add_test(NAME cli.slurm_study
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_study.sh $<TARGET_FILE:chipdem>
                   ${CMAKE_CURRENT_BINARY_DIR}/slurm_study)
  set_tests_properties(cli.slurm_study PROPERTIES TIMEOUT 600 LABELS "cli;slurm" SKIP_RETURN_CODE 77)
endif()
