# Command-line tests: drive the real executable as a user would.
set(CLI_TEST_ENV "CHIPDEM=$<TARGET_FILE:chipdem>")
set(CLI_TESTS bad_input interrupt print_scene resume resume_errors disk_full keep_resumable size_and_stop)
if(CHIPDEM_BUILD_RENDER)
  list(APPEND CLI_TESTS study study_orphans validate one_answer incomplete_run)  # `chipdem study` and `validate` come with the render module
endif()
foreach(name ${CLI_TESTS})
  add_test(NAME cli.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:chipdem>
                   ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()
