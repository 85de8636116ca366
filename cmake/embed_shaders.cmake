# Writes every file under SHADER_ROOT into OUTPUT as a table of raw string literals,
# so the binary carries its shaders and runs from any directory.
file(GLOB_RECURSE files RELATIVE ${SHADER_ROOT} ${SHADER_ROOT}/*.vert ${SHADER_ROOT}/*.geom
     ${SHADER_ROOT}/*.frag ${SHADER_ROOT}/*.glsl)
list(SORT files)
set(body "// Generated from shaders/ by cmake/embed_shaders.cmake. Do not edit.\n#include \"render/shader_library.h\"\nnamespace gsb {\nconst EmbeddedShader kEmbeddedShaders[] = {\n")
foreach(f IN LISTS files)
  file(READ ${SHADER_ROOT}/${f} text)
  string(APPEND body "  {\"${f}\", R\"GSBSHADER(${text})GSBSHADER\"},\n")
endforeach()
list(LENGTH files n)
string(APPEND body "};\nconst int kEmbeddedShaderCount = ${n};\n}  // namespace gsb\n")
file(WRITE ${OUTPUT}.tmp "${body}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
