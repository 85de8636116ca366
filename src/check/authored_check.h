// gsbump check: how far the gs and cpu frames are from the tangents a mesh file supplies
// (glTF TANGENT). Report only, never a pass/fail: authored tangents come from another
// algorithm, usually MikkTSpace, which averages each vertex's tangent over the
// triangles around it (split at UV seams and mirrors), while gs and cpu build one frame
// per triangle. So on a flat region with a uniform UV mapping the angles are ~0; on a
// curved or unevenly mapped surface they measure that per-vertex smoothing, not a bug.
// Handedness (w) should agree at every corner whose triangle has a usable UV mapping;
// a disagreement there means the file's tangents and gsbump's frame mirror the normal
// map differently (e.g. texcoords flipped on export).
#pragma once

#include <string>
#include <vector>

#include <gsbump/io/asset.h>
#include "render/renderer.h"
#include "scene/scene.h"

namespace gsb {

struct AuthoredComparison {
  std::string method;                          // "cpu" or "gs"
  std::size_t corners = 0;                     // corners of parts that carry authored tangents
  double maxDeg = 0, meanDeg = 0, p95Deg = 0;  // angle to the authored tangent, Gram-Schmidt against the vertex normal
  std::size_t handednessMismatches = 0;        // w differs, on corners without a UV fallback flag
  std::size_t flaggedCorners = 0;              // corners with a UV or area fallback (left out of the mismatches)
};

// Draw i of `scene` must be part i of `asset` (io::sceneFromAsset's layout).
Result<std::vector<AuthoredComparison>> compareWithAuthored(Renderer& renderer, const Scene& scene, const io::LoadedAsset& asset,
                                                            Formulation formulation);

std::string authoredLine(const AuthoredComparison& c);

}  // namespace gsb
