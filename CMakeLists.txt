cmake_minimum_required(VERSION 3.25)
project(gsbump VERSION 0.1.0 LANGUAGES C CXX)

# Tests, benchmarks and the demo's window are on when gsbump is the top-level project
# (CI builds all three) and off when it is added with add_subdirectory; a requested part
# whose dependency is missing is a configure error, never silently dropped. With all
# three off, GoogleTest, Google Benchmark, GLFW and xvfb are not looked for
# (docs/dependencies.md).
option(GSBUMP_BUILD_TESTS "Build the GoogleTest suites and the CTest tests" ${PROJECT_IS_TOP_LEVEL})
option(GSBUMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(GSBUMP_BUILD_DEMO "Build the GLFW window of `gsbump demo` (off: the command says so, exit 2)" ${PROJECT_IS_TOP_LEVEL})
# Off by default. SANITIZE: every target compiled and linked with ASan + UBSan (any
# UB report aborts). FUZZ: libFuzzer targets under fuzz/ (needs clang; implies the
# same sanitizers on the code they reach).
option(GSBUMP_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(GSBUMP_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings per target, never global flags; no -ffast-math anywhere (it breaks the
# float32 error budget and bit-reproducibility that the equivalence tests rely on).
add_library(gsbump_warnings INTERFACE)
target_compile_options(gsbump_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion)

if(GSBUMP_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GSBUMP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
if(GSBUMP_SANITIZE OR GSBUMP_FUZZ)
  # Directory-wide on purpose: every gsbump target (and the generated GL loader) must
  # carry the same instrumentation, or ASan misses what crosses into a plain one.
  set(GSBUMP_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(GSBUMP_FUZZ)
    list(APPEND GSBUMP_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${GSBUMP_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(GSBUMP_BUILD_DEMO)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)  # gsbump demo's window (docs/dependencies.md)
endif()
include(GNUInstallDirs)

# ---------------------------------------------------------------- what the C++ and the GLSL share
# shaders/shared.defs is the one source of the frame flags, epsilons and scale limits,
# texture units, attribute locations and the capture record; this writes its C++ header
# (core/shared_defs.h) and its GLSL includes (embedded with shaders/, below).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(GSBUMP_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
set(GSBUMP_SHARED_DEFS_OUTPUTS ${GSBUMP_GENERATED_DIR}/gsbump/core/shared_defs.h
    ${GSBUMP_GENERATED_DIR}/shaders/lib/shared_defs.glsl ${GSBUMP_GENERATED_DIR}/shaders/lib/capture_record.glsl)
add_custom_command(
  OUTPUT ${GSBUMP_SHARED_DEFS_OUTPUTS}
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/cmake/gen_shared_defs.py ${PROJECT_SOURCE_DIR}/shaders/shared.defs
          ${GSBUMP_GENERATED_DIR}/gsbump/core/shared_defs.h ${GSBUMP_GENERATED_DIR}/shaders
  DEPENDS ${PROJECT_SOURCE_DIR}/shaders/shared.defs ${PROJECT_SOURCE_DIR}/cmake/gen_shared_defs.py
  COMMENT "Generating gsbump/core/shared_defs.h and lib/shared_defs.glsl from shaders/shared.defs"
  VERBATIM)
add_custom_target(gsbump_shared_defs DEPENDS ${GSBUMP_SHARED_DEFS_OUTPUTS})

# ---------------------------------------------------------------- shaders: embedded in the library (the kit, core/shader_kit.h)
# Recursive, like cmake/embed_shaders.cmake itself: a new file in shaders/ or any folder
# under it (shaders/lib/) reconfigures and re-embeds.
file(GLOB_RECURSE GSBUMP_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.geom ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.comp
     ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated/embedded_shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DSHADER_ROOT=${PROJECT_SOURCE_DIR}/shaders
          -DGENERATED_ROOT=${GSBUMP_GENERATED_DIR}/shaders
          -DOUTPUT=${PROJECT_BINARY_DIR}/generated/embedded_shaders.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${GSBUMP_SHADER_FILES} ${GSBUMP_SHARED_DEFS_OUTPUTS} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/")

# ---------------------------------------------------------------- core (GL-free): the library
# What an engine links: frames, the tangent generators, MikkTSpace, 'up', mesh, placement,
# height maps, images and the shared definitions. Its headers are include/gsbump/core/,
# reached as <gsbump/core/...> in this tree and installed; its sources are src/core/.
add_library(gsbump_core STATIC
  src/core/status.cpp
  src/core/mesh.cpp
  src/core/mesh_view.cpp
  src/core/gsbump_c.cpp
  src/core/path.cpp
  src/core/up_frame.cpp
  src/core/mikktspace.cpp
  src/core/method_tangents.cpp
  src/core/tangent_frame.cpp
  src/core/fast_tangents.cpp
  src/core/torus.cpp
  src/core/image.cpp
  src/core/height_map.cpp
  src/core/placement.cpp
  src/core/deformation.cpp
  src/core/animation.cpp
  src/core/shader_kit.cpp
  src/core/normal_bake.cpp
  ${PROJECT_BINARY_DIR}/generated/embedded_shaders.cpp
)
target_include_directories(gsbump_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${GSBUMP_GENERATED_DIR}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>  # the other rooms' headers ("scene/...", "verify/...") and internal ones
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_source_files_properties(src/core/fast_tangents.cpp src/core/mikktspace.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")  # sqrt inline (IEEE); never -ffast-math
target_link_libraries(gsbump_core PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:gsbump_warnings>)
# The headers use C++20 (std::span, std::bit_cast, designated initialisers): a consumer
# gets the standard from the target, whatever its own CMAKE_CXX_STANDARD says.
target_compile_features(gsbump_core PUBLIC cxx_std_20)
# The C++ twins of the GLSL (core/tangent_frame.h, shading.h, ...) are templates, evaluated
# in float where they emulate the shader: no FMA contraction in core or in anything of this
# project that instantiates them, so they round like the GPU (docs/equivalence.md, "C++
# twins against the GPU"); placement and displacement are bit-equal to the GPU's precise
# code and the fast generators round alike on every ISA for the same reason.
target_compile_options(gsbump_core PUBLIC $<BUILD_INTERFACE:-ffp-contract=off>)
add_dependencies(gsbump_core gsbump_shared_defs)
set_target_properties(gsbump_core PROPERTIES EXPORT_NAME core)
add_library(gsbump::core ALIAS gsbump_core)

# ---------------------------------------------------------------- io: users' meshes and textures (GL-free)
# Debian's tinyobjloader and tinygltf are compiled shared libraries with CMake configs
# (docs/dependencies.md); tinygltf's implementation, nlohmann-json and stb_image are
# inside libtinygltf.so, so nothing here defines TINYGLTF_IMPLEMENTATION.
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the JSON the CLI prints (src/app/report_json.h)
add_library(gsbump_io STATIC
  src/io/errors.cpp
  src/io/text_encoding.cpp
  src/io/asset.cpp
  src/io/file_bytes.cpp
  src/io/image_decode.cpp
  src/io/obj_loader.cpp
  src/io/gltf_loader.cpp
  src/io/gltf_motion.cpp
  src/io/pose.cpp
  src/io/gltf_writer.cpp
  src/io/tangent_export.cpp
  src/io/flatten.cpp
)
# Headers: include/gsbump/io/ (<gsbump/io/...>); src/io/file_bytes.h is internal.
target_link_libraries(gsbump_io PUBLIC gsbump_core PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF PkgConfig::STB
                      $<BUILD_INTERFACE:gsbump_warnings>)
set_target_properties(gsbump_io PROPERTIES EXPORT_NAME io)
add_library(gsbump::io ALIAS gsbump_io)

# ---------------------------------------------------------------- scene and verify (GL-free, not installed)
# The scenes the renderer draws (src/scene: the catalogue, displacement, a mesh file as a
# scene) and the oracles that check every method (src/verify: error budgets, reference
# shading, the frame check, the stability battery, the analytic reference, image
# comparison, median intervals, plots). The tests and the CLI link both; nothing of
# either is installed.
add_library(gsbump_scene STATIC
  src/scene/scene.cpp
  src/scene/displacement.cpp
  src/scene/mesh_scene.cpp
)
target_link_libraries(gsbump_scene PUBLIC gsbump_core gsbump_io PRIVATE gsbump_warnings)
add_library(gsbump_verify STATIC
  src/verify/error_budget.cpp
  src/verify/image_compare.cpp
  src/verify/shading.cpp
  src/verify/texture_sampling.cpp
  src/verify/frame_check.cpp
  src/verify/reference_shading.cpp
  src/verify/stability_battery.cpp
  src/verify/analytic_reference.cpp
  src/verify/svg_plot.cpp
  src/verify/median_interval.cpp
)
target_link_libraries(gsbump_verify PUBLIC gsbump_scene PRIVATE gsbump_warnings)

# ---------------------------------------------------------------- GL loader (glad2, generated offline)
set(GLAD_DIR ${PROJECT_BINARY_DIR}/glad)
find_program(GLAD_EXECUTABLE glad PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND /usr/bin/python3 ${GLAD_EXECUTABLE} --api gl:core=4.5 --extensions GL_KHR_debug
          --out-path ${GLAD_DIR} --reproducible --quiet c
  COMMENT "Generating the GL 4.5 core loader with glad2"
  VERBATIM)
add_library(gsbump_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(gsbump_glad PUBLIC ${GLAD_DIR}/include)

# ---------------------------------------------------------------- platform + renderer
add_library(gsbump_gl STATIC
  src/platform/context.cpp
  src/platform/egl_context.cpp
  src/platform/osmesa_context.cpp
  src/render/gl_program.cpp
  src/render/program_cache.cpp
  src/render/compute_setup.cpp
  src/render/filled_buffer.cpp
  src/render/gl_debug.cpp
  src/render/mesh_upload.cpp
  src/render/scene_textures.cpp
  src/render/draw_uniforms.cpp
  src/render/compute_pass.cpp
  src/render/deform_buffers.cpp
  src/render/frame_capture.cpp
  src/render/renderer.cpp
  src/render/debug_views.cpp
)
target_include_directories(gsbump_gl PUBLIC src)
target_link_libraries(gsbump_gl PUBLIC gsbump_verify gsbump_glad PRIVATE PkgConfig::EGL PkgConfig::OSMESA gsbump_warnings)
add_dependencies(gsbump_gl gsbump_shared_defs)

# ---------------------------------------------------------------- the demo's window (the only GLFW user)
if(GSBUMP_BUILD_DEMO)
  add_library(gsbump_window STATIC src/platform/glfw_window.cpp)
  target_include_directories(gsbump_window PUBLIC src)
  target_link_libraries(gsbump_window PUBLIC gsbump_core PRIVATE PkgConfig::GLFW gsbump_warnings)
endif()

# ---------------------------------------------------------------- the check engines (no window)
# The comparison, the stability battery, the authored-tangent check and the benches: what
# `gsbump compare`, `stability` and `bench` run, and what the GPU tests link instead of
# the app (tests/gpu checks that they carry no GLFW).
add_library(gsbump_check STATIC
  src/check/comparison.cpp
  src/check/frame_conditions.cpp
  src/check/pair_verdict.cpp
  src/check/comparison_reference.cpp
  src/check/stability.cpp
  src/check/authored_check.cpp
  src/check/bench.cpp
  src/check/bench_displacement.cpp
  src/check/bench_motion.cpp
  src/check/bench_ratios.cpp
)
target_link_libraries(gsbump_check PUBLIC gsbump_gl gsbump_io PRIVATE gsbump_warnings)

# ---------------------------------------------------------------- the normal-map baker
# `gsbump bake`: rays against the high mesh by Embree (Debian's libembree-dev, the field's
# ray-tracing kernels), frames from the method registry's C++ twins, maps written by stb.
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(gsbump_bake STATIC
  src/bake/bake_frames.cpp
  src/bake/ray_caster.cpp
  src/bake/baker.cpp
  src/bake/map_png.cpp
)
target_link_libraries(gsbump_bake PUBLIC gsbump_scene PRIVATE embree Threads::Threads PkgConfig::STB gsbump_warnings)

# ---------------------------------------------------------------- the executable
add_library(gsbump_app STATIC
  src/app/args.cpp
  src/app/png_io.cpp
  src/app/tangents_cmd.cpp
  src/app/scene_options.cpp
  src/app/commands.cpp
  src/app/command_table.cpp
  src/app/compare_cmd.cpp
  src/app/compare_report.cpp
  src/app/compare_reported.cpp
  src/app/report_json.cpp
  src/app/session.cpp
  src/app/text.cpp
  src/app/view_options.cpp
  src/app/demo.cpp
  src/app/study.cpp
  src/app/bake_cmd.cpp
  src/app/bake_check.cpp
)
if(GSBUMP_BUILD_DEMO)
  target_link_libraries(gsbump_app PRIVATE gsbump_window)
else()
  # src/app/demo.cpp leaves out the window loop: `gsbump demo` says so and exits 2.
  target_compile_definitions(gsbump_app PRIVATE GSBUMP_NO_DEMO)
endif()
target_link_libraries(gsbump_app PUBLIC gsbump_check gsbump_gl gsbump_io gsbump_bake PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json gsbump_warnings)
add_executable(gsbump src/app/main.cpp)
target_link_libraries(gsbump PRIVATE gsbump_app gsbump_warnings)

# ---------------------------------------------------------------- install and the exported package
# find_package(gsbump CONFIG) gives gsbump::core (GL-free, needs glm) and gsbump::io
# (needs tinyobjloader, TinyGLTF and pkg-config's stb); the GL libraries are not exported
# (docs/architecture.md, "Using gsbump as a library").
include(CMakePackageConfigHelpers)
set(GSBUMP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gsbump)
install(TARGETS gsbump_core gsbump_io EXPORT gsbumpTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The library's headers only: include/gsbump (core/, io/, gsbump.h) and the generated
# shared definitions; no header of src/scene, src/verify or the GL side.
install(DIRECTORY include/gsbump DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${GSBUMP_GENERATED_DIR}/gsbump/core/shared_defs.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gsbump/core)
# The shader kit (docs/shader-kit.md): shaders/ as it is, plus the GLSL generated from
# shaders/shared.defs, the same files core/shader_kit.h embeds.
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gsbump/shaders FILES_MATCHING PATTERN "*.vert" PATTERN "*.geom"
        PATTERN "*.frag" PATTERN "*.comp" PATTERN "*.glsl" PATTERN "shared.defs")
install(DIRECTORY ${GSBUMP_GENERATED_DIR}/shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gsbump/shaders FILES_MATCHING PATTERN "*.glsl")
install(TARGETS gsbump RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT gsbumpTargets NAMESPACE gsbump:: FILE gsbumpTargets.cmake DESTINATION ${GSBUMP_CMAKE_DIR})
# The C++ runtime a C consumer's C driver leaves out (libstdc++ and libm with GCC): the
# config adds it to gsbump::core where the consumer enables C but not CXX (C API).
set(GSBUMP_CXX_RUNTIME_LIBS ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
list(REMOVE_ITEM GSBUMP_CXX_RUNTIME_LIBS ${CMAKE_C_IMPLICIT_LINK_LIBRARIES})
configure_package_config_file(cmake/gsbumpConfig.cmake.in ${PROJECT_BINARY_DIR}/gsbumpConfig.cmake
                              INSTALL_DESTINATION ${GSBUMP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gsbumpConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gsbumpConfig.cmake ${PROJECT_BINARY_DIR}/gsbumpConfigVersion.cmake
        DESTINATION ${GSBUMP_CMAKE_DIR})

if(GSBUMP_BUILD_TESTS OR GSBUMP_BUILD_BENCHMARKS)
  enable_testing()
endif()
if(GSBUMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GSBUMP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(GSBUMP_FUZZ)
  add_subdirectory(fuzz)
endif()
