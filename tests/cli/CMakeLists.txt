foreach(group bad_arguments bad_files no_context outputs output_safety stability bench_quick)
  add_test(NAME cli.${group} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:gsbump> ${group})
endforeach()
# --mesh and `gsbump tangents` (mesh_cli_test.sh writes its own OBJ and glTF files).
foreach(group mesh_render mesh_tangents mesh_bad_files mesh_wild)
  add_test(NAME cli.${group} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mesh_cli_test.sh $<TARGET_FILE:gsbump> ${group})
endforeach()
# Peak RSS of loading and rendering a 1M-triangle mesh (limit derived in the script).
# Not under ASan: its shadow memory and quarantine change RSS by design.
if(NOT GSBUMP_SANITIZE)
  foreach(path gs cpu)
    add_test(NAME cli.mesh_memory_${path} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mesh_memory_test.py $<TARGET_FILE:gsbump> osmesa ${path})
    add_test(NAME cli.mesh_memory_nodes_${path} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mesh_memory_test.py $<TARGET_FILE:gsbump> osmesa ${path} nodes)
  endforeach()
  # Peak RSS of `tangents` writing a GLB of a 180,000-triangle grid (limit derived in the script).
  foreach(method cpu cpu-smooth gs mikktspace compute)
    add_test(NAME cli.export_memory_${method} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/export_memory_test.py $<TARGET_FILE:gsbump> osmesa ${method})
  endforeach()
endif()
# The report's verdict and widths, help for every command, JSON with an awkward file name.
foreach(group report help json)
  add_test(NAME cli.${group} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py $<TARGET_FILE:gsbump> ${group})
endforeach()
# compare's figures against mikktspace (the baked frames): present, bounded where the
# construction forces agreement, large where it forces disagreement, and a fault seen.
foreach(group scenes meshes fault)
  add_test(NAME cli.baker_${group} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/baker_test.py $<TARGET_FILE:gsbump> ${group})
endforeach()
