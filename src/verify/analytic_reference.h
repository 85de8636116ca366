// gsbump core: the torus shaded from its analytic surface, the ground truth of the
// benchmark's shaded error.
//
// For each pixel of a visibility buffer, the texcoord interpolated on the tessellated
// mesh gives (s, t) = (u / uScale, v / vScale); shading then uses the exact surface point
// P(s, t), the analytic frame (torusFrame) and the exact light and view vectors, with the
// normal map sampled by GL's rules and the shading twin, all in double. Silhouette
// coverage is the mesh's own, so the difference to a rendered image is the error of its
// frame (and of its interpolated vectors), not of its outline.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "verify/reference_shading.h"

namespace gsb {

// Requires scene.torus and a single draw of meshes[0]; background pixels keep kClearColor.
std::vector<glm::dvec4> shadeTorusAnalytic(const Scene& scene, const VisibilityBuffer& vis);

struct ShadedError {
  double rmse = 0, max = 0;  // over covered pixels and the r, g, b channels
  std::size_t pixels = 0;
};
ShadedError shadedError(const ImageF& image, const std::vector<glm::dvec4>& reference, const VisibilityBuffer& vis);

}  // namespace gsb
