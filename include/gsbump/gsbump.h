// gsbump as a library: the public headers of gsbump::core (GL-free), in one include.
//
//   find_package(gsbump CONFIG REQUIRED)
//   target_link_libraries(app PRIVATE gsbump::core)
//   #include <gsbump/gsbump.h>
//
// C programs include <gsbump/gsbump_c.h> instead (the C API, C11; docs/library.md).
//
// Every public header lives in include/gsbump/ (core/ for gsbump::core, io/ for
// gsbump::io) and is reached as <gsbump/...>, in the source tree as installed; the
// oracles that verify the library (error budgets, reference shading, the frame check, the
// stability battery: src/verify) are not part of it and are not installed.
#pragma once

// The includes are listed in reading order, not sorted.
// clang-format off
#include <gsbump/core/status.h>         // Status, Result<T>, error codes and exit codes
#include <gsbump/core/mesh.h>           // Mesh, vertices and triangles
#include <gsbump/core/mesh_view.h>      // MeshView: the caller's own arrays, by pointer and stride
#include <gsbump/core/tangent_frame.h>  // cornerTangents, smoothVertexTangents, the frame templates
#include <gsbump/core/up_frame.h>       // cornerUpTangents, the tangent = up frame templates
#include <gsbump/core/path.h>           // the method registry (kMethods)
#include <gsbump/core/method_tangents.h>  // an attribute method's CPU tangents (attributeTangents)
#include <gsbump/core/fast_tangents.h>  // the fast float tangent generators
#include <gsbump/core/placement.h>      // placeMesh, placed positions and normals
#include <gsbump/core/animation.h>      // glTF animation samplers (STEP, LINEAR with slerp, CUBICSPLINE)
#include <gsbump/core/deformation.h>    // morph targets and skins: deformMesh, the twin of lib/deform.glsl
#include <gsbump/core/mikktspace.h>     // MikkTSpace tangents, as the reference computes them
#include <gsbump/core/normal_bake.h>    // the arithmetic of baking a normal map for a runtime frame
// clang-format on
