// gsbump as a library: the public headers of gsbump::core (GL-free), in one include.
//
//   find_package(gsbump CONFIG REQUIRED)
//   target_link_libraries(app PRIVATE gsbump::core)
//   #include <gsbump/gsbump.h>
//
// Installed, the core headers live in include/gsbump/core/ and include each other as
// "core/...", so gsbump::core puts both include/ and include/gsbump on the include path.
// In the source tree this file lives in include/gsbump/ and the headers in src/core/.
#pragma once

// The includes are listed in reading order, not sorted.
// clang-format off
#include "core/status.h"         // Status, Result<T>, error codes and exit codes
#include "core/mesh.h"           // Mesh, vertices and triangles
#include "core/tangent_frame.h"  // cornerTangents, smoothVertexTangents, the frame templates
#include "core/up_frame.h"       // cornerUpTangents, the tangent = up frame templates
#include "core/path.h"           // the method registry (kMethods)
#include "core/method_tangents.h"  // an attribute method's CPU tangents (attributeTangents)
#include "core/fast_tangents.h"  // the fast float tangent generators
#include "core/placement.h"      // placeMesh, placed positions and normals
#include "core/error_budget.h"   // per-scene error budgets and tolerances
// clang-format on
