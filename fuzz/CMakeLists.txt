# libFuzzer targets (clang, -DGSBUMP_FUZZ=ON): the OBJ loader, the glTF loader, the
# image decoder and the CPU tangent core. The whole build carries
# -fsanitize=address,undefined,fuzzer-no-link (top-level CMakeLists.txt); the targets
# link libFuzzer. run.sh writes the seed corpus (make_seeds) and runs each target for a
# bounded time.
foreach(target obj gltf image tangents)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE gsbump_scene gsbump_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_make_seeds make_seeds.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
target_link_libraries(fuzz_make_seeds PRIVATE gsbump_io PkgConfig::STB gsbump_warnings)
