# Exported tangents (`gsbump tangents`): export_test.py writes fixtures shaped like
# third-party files (glTF node scenes, strips and fans, quantised attributes, a texCoord=1
# normal map under KHR_texture_transform, zero normals, UV-degenerate regions, an OBJ with
# partial texcoords, a GLB), exports each through every method to .glb and .gltf, checks
# every file with the Khronos glTF-Validator (validate.mjs; npm gltf-validator pinned in
# tests/package.json, installed by `bash scripts/bootstrap.sh test`) and with its own
# reading of the CSV and the accessors, and runs `gsbump compare --mesh` on both backends.
foreach(group nodes strip_fan quantized texcoord1 zero_normals uv_degenerate uv_constant obj_partial glb
              no_texcoords out_names validator)
  add_test(NAME export.${group} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/export_test.py $<TARGET_FILE:gsbump> ${group})
endforeach()
