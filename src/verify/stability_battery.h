// gsbump core: the numerical-stability battery (docs/stability.md).
//
// Each case is a small mesh, generated here, that real assets contain: degenerate and
// nearly degenerate UVs, zero-area and needle triangles, normals that defeat
// Gram-Schmidt, mirrored charts, geometry far from the origin, tiny and huge scales,
// heavily tiled texcoords, unusable normals, and non-finite input. Every case states the
// outcome it must have under the robust formulation: the FrameFlag bits every corner
// takes, or the load error that rejects it. The intended geometry is kept in double so
// the report can separate input rounding (float positions) from setup error.
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/mesh.h>
#include <gsbump/core/status.h>

namespace gsb {

struct StabilityCase {
  std::string name;                           // "uv-near-zero-1e-6"
  std::string what;                           // one line: what makes it hard
  Mesh mesh;                                  // float, as the paths receive it
  std::vector<glm::dvec3> intendedPositions;  // the same mesh before rounding to float
  std::vector<glm::dvec2> intendedTexcoords;
  int expectedFlags = 0;  // FrameFlag bits expected at every corner (robust)
  bool rejected = false;  // expected to be refused on load (validateMesh)
  ErrorCode expectedError = ErrorCode::kOk;
  bool upRule = false;        // exercises the 'tangent = up' rule (methods up, cpu-up), not gs's frame
  bool zeroTexelMap = false;  // shaded with a normal map that filters to the zero vector
};

std::vector<StabilityCase> stabilityBattery();

// The lecture's 'tangent = up' rule is the method `up` (core/up_frame.h: upTangent, and
// upTangentNaive for the slide as written).

}  // namespace gsb
