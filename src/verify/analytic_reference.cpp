#include "verify/analytic_reference.h"

#include <cmath>

#include <gsbump/core/torus.h>
#include "verify/shading.h"
#include "verify/texture_sampling.h"

namespace gsb {

std::vector<glm::dvec4> shadeTorusAnalytic(const Scene& scene, const VisibilityBuffer& vis) {
  std::vector<glm::dvec4> out(vis.texels.size(), glm::dvec4(kClearColor));
  if (!scene.torus || scene.draws.size() != 1) return out;
  const TorusParams& tp = *scene.torus;
  const Mesh& mesh = scene.meshes[0];
  const Material& mat = scene.materials[std::size_t(scene.draws[0].material)];
  const ObjectSpacePoints pts = objectSpacePoints(scene, scene.draws[0]);
  const int lights = int(scene.lights.size());
  std::array<glm::dvec3, kMaxLights> lightColor{};
  for (int k = 0; k < lights; ++k) lightColor[std::size_t(k)] = glm::dvec3(scene.lights[std::size_t(k)].color);
  const bool specular = (scene.features & kFeatureSpecular) != 0;
  for (std::size_t p = 0; p < vis.texels.size(); ++p) {
    const glm::vec4 v = vis.texels[p];
    if (!(v.w >= 1.0f)) continue;
    const std::size_t tri = std::size_t(v.z);
    if (tri >= mesh.triangleCount()) continue;
    const glm::dvec3 b(1.0 - double(v.x) - double(v.y), double(v.x), double(v.y));
    glm::dvec2 uv(0);
    for (int c = 0; c < 3; ++c) uv += b[c] * glm::dvec2(mesh.texcoords[mesh.indices[3 * tri + std::size_t(c)]]);
    const double s = uv.x / tp.uScale, t = uv.y / tp.vScale;
    const AnalyticFrame f = torusFrame(tp, s, t);
    const FrameRows<double> rows{f.t, f.b, f.n};
    const glm::dvec3 P = torusPosition(tp, s, t);
    std::array<glm::dvec3, kMaxLights> lightTs{};
    for (int k = 0; k < lights; ++k) lightTs[std::size_t(k)] = toTangentSpace(rows, glm::dvec3(pts.lights[std::size_t(k)]) - P);
    const glm::dvec3 viewTs = toTangentSpace(rows, glm::dvec3(pts.eye) - P);
    glm::dvec3 n(0, 0, 1);
    if (scene.features & kFeatureNormalMap) n = glm::dvec3(sampleLinearRepeat(*mat.normalMap, uv).value) * 2.0 - 1.0;
    glm::dvec3 base(mat.baseTint);
    if (scene.features & kFeatureBaseTexture) base *= glm::dvec3(sampleLinearRepeat(*mat.baseColor, uv).value);
    const glm::dvec3 c = shadeTangentSpace<double>(n, base, viewTs, lightTs, lightColor, lights, double(scene.ambient),
                                                   glm::dvec3(mat.specular), double(mat.shininess), specular);
    out[p] = glm::dvec4(c, 1.0);
  }
  return out;
}

ShadedError shadedError(const ImageF& image, const std::vector<glm::dvec4>& reference, const VisibilityBuffer& vis) {
  ShadedError e;
  double sum = 0;
  for (std::size_t p = 0; p < reference.size(); ++p) {
    if (!(vis.texels[p].w >= 1.0f)) continue;
    ++e.pixels;
    for (int c = 0; c < 3; ++c) {
      const double d = double(image.data[4 * p + std::size_t(c)]) - reference[p][c];
      sum += d * d;
      e.max = std::max(e.max, std::isfinite(d) ? std::abs(d) : INFINITY);
    }
  }
  e.rmse = e.pixels ? std::sqrt(sum / double(3 * e.pixels)) : 0.0;
  return e;
}

}  // namespace gsb
