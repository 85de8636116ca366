foreach(group bad_arguments bad_files no_context outputs stability bench_quick)
  add_test(NAME cli.${group} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:gsbump> ${group})
endforeach()
