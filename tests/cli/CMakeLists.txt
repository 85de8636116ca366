foreach(group bad_arguments bad_files no_context outputs stability bench_quick)
  add_test(NAME cli.${group} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:gsbump> ${group})
endforeach()
# --mesh and `gsbump tangents` (mesh_cli_test.sh writes its own OBJ and glTF files).
foreach(group mesh_render mesh_tangents mesh_bad_files)
  add_test(NAME cli.${group} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mesh_cli_test.sh $<TARGET_FILE:gsbump> ${group})
endforeach()
