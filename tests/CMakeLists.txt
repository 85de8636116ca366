# One folder per kind of test:
#   unit/  the GL-free core: hand-computed frames, torus, textures, budget (no context)
#   gpu/   renders on a real context, once per backend: equivalence, variants, GL errors
#   cli/   the executable: exit codes, error messages, no partial output files
#   io/    mesh and texture loaders on files gsbump makes, and the bad-input catalogue
#   demo/  gsbump demo under xvfb-run (screenshot, every control) and gsbump study
#   browser/ the page gsbump study writes, in headless chromium: every image loads, and a
#          screenshot of it
#   export/ gsbump tangents on third-party-shaped glTF/GLB/OBJ fixtures: every output
#          checked by the Khronos glTF-Validator (npm, tests/package.json) and its accessors
#   motion/ skinned and morphed fixtures gsbump makes itself (make_motion_fixtures), each
#          written with its motion by the glTF writer, checked by the glTF-Validator and
#          loaded back
#   bake/  gsbump bake on low/high pairs gsbump makes itself: the bake's arithmetic without
#          GL, and the round trip (bake --check) for gs, cpu-smooth and mikktspace, faults caught
#   corpus/ compare over a corpus of files shaped like other tools' output (made by
#          tests/corpus/make_corpus.py): every file passes, quirk by quirk, at three sizes
#   package/ the installed CMake package (cmake --install, then a consumer project built
#          against it with find_package(gsbump CONFIG)) and the headless configure
#          (tests, benchmarks and demo off: no GoogleTest, Google Benchmark, GLFW, xvfb)
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(unit)
add_subdirectory(gpu)
add_subdirectory(cli)
add_subdirectory(io)
add_subdirectory(demo)
add_subdirectory(browser)
add_subdirectory(export)
add_subdirectory(package)
add_subdirectory(mikktspace)
add_subdirectory(corpus)
add_subdirectory(motion)
add_subdirectory(bake)
