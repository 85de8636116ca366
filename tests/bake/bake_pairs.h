// Low/high-poly pairs gsbump makes itself for `gsbump bake` (tests/bake): each a coarse
// low mesh with texture coordinates and smooth normals, and a finely tessellated high mesh
// displaced along the normal by a bump pattern, its normals those of the displaced surface
// (finite differences of the parametric surface, so both sides of a UV seam agree).
//   torus     24x12 over 256x128, seams at u = 0 and v = 0
//   sphere    a UV sphere from latitude -81 to 81 degrees (no polar caps), 24x12 over 256x128
//   mirrored  the torus cut in two halves about z = 0, the second half's UVs mirroring the
//             first's (two islands side by side, opposite handedness), 12x12 per half over
//             128x128, the pattern symmetric about the cut
//   cube      a cube-sphere, 6 UV islands in a 3x2 atlas, seams across curvature, 4x4 per
//             face over 48x48
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/mesh.h>

namespace gsb::bakepairs {

struct Pair {
  std::string name;
  Mesh low, high;
};

std::vector<Pair> makePairs();

// The torus pair's high mesh at 320x160 (102,400 triangles): the speed figures' high mesh.
Mesh denseTorusHigh();

// Wavefront OBJ text: v, vt, vn and f v/vt/vn, one object.
std::string objText(const Mesh& m, const std::string& comment);

}  // namespace gsb::bakepairs
