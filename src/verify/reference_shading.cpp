#include "verify/reference_shading.h"

#include <algorithm>
#include <cmath>

#include "verify/error_budget.h"
#include "verify/shading.h"
#include "verify/texture_sampling.h"

namespace gsb {
namespace {

// gs and cpu interpolate their texcoords in different pipeline stages, each within uvErr
// of the exact value, as is the reference's (from the GPU barycentrics): both GPU
// texcoords lie within 2 uvErr of the reference's, so a weight boundary between them
// lies within 2 uvErr of it (TexelSample::pairError).
constexpr double kPairUvFactor = 2.0;

struct PixelHit {
  int draw = -1, tri = -1;
  glm::dvec3 bary{0};
};

PixelHit hitOf(const VisibilityBuffer& vis, std::size_t p) {
  const glm::vec4 t = vis.texels[p];
  PixelHit h;
  if (!(t.w >= 1.0f)) return h;
  h.draw = int(t.w) - 1;
  h.tri = int(t.z);
  h.bary = glm::dvec3(1.0 - double(t.x) - double(t.y), double(t.x), double(t.y));
  return h;
}

double maxAbsUv(const Mesh& m, std::size_t tri) {
  double v = 0;
  for (int c = 0; c < 3; ++c) {
    const glm::vec2 uv = m.texcoords[m.indices[3 * tri + std::size_t(c)]];
    v = std::max({v, double(std::abs(uv.x)), double(std::abs(uv.y))});
  }
  return v;
}

// The distance in pixels from (x, y) to the nearest edge line of the triangle with these
// clip-space corners (0 where a corner is behind the eye: no window position).
double distanceToEdge(const glm::dvec4 clip[3], int width, int height, double x, double y) {
  glm::dvec2 w[3];
  for (int i = 0; i < 3; ++i) {
    if (!(clip[i].w > 0)) return 0.0;
    w[i] = glm::dvec2((clip[i].x / clip[i].w + 1) * 0.5 * width, (clip[i].y / clip[i].w + 1) * 0.5 * height);
  }
  double d = INFINITY;
  for (int i = 0; i < 3; ++i) {
    const glm::dvec2 a = w[i], e = w[(i + 1) % 3] - a;
    const double len = glm::length(e);
    d = std::min(d, len > 0 ? std::abs(e.x * (y - a.y) - e.y * (x - a.x)) / len : glm::length(glm::dvec2(x, y) - a));
  }
  return d;
}

}  // namespace

std::vector<glm::dvec4> toDouble(const ImageF& img) {
  std::vector<glm::dvec4> out(std::size_t(img.width) * img.height);
  for (std::size_t p = 0; p < out.size(); ++p)
    out[p] = glm::dvec4(img.data[4 * p], img.data[4 * p + 1], img.data[4 * p + 2], img.data[4 * p + 3]);
  return out;
}

ReferenceImage shadeReference(const Scene& scene, FrameConvention convention, const VisibilityBuffer& vis, Formulation formulation) {
  ReferenceImage out;
  out.width = vis.width, out.height = vis.height;
  const std::size_t pixels = std::size_t(vis.width) * vis.height;
  out.color.assign(pixels, glm::dvec4(kClearColor));
  out.tolerance.assign(pixels, 0.0);
  out.pairTolerance.assign(pixels, 0.0);
  out.equalFramesTolerance.assign(pixels, 0.0);
  out.draw.assign(pixels, -1);
  out.triangle.assign(pixels, -1);
  out.edge.assign(pixels, 0);

  std::vector<std::vector<ReferenceCorner>> corners;
  std::vector<std::vector<TriangleShadingBudget>> budgets;
  const glm::dmat4 viewProj = glm::dmat4(viewProjection(scene, vis.width, vis.height));
  for (const Draw& d : scene.draws) {
    corners.push_back(referenceCorners(scene, d, convention, formulation));
    std::vector<TriangleShadingBudget> b;
    for (std::size_t t = 0; t < scene.meshes[std::size_t(d.mesh)].triangleCount(); ++t)
      b.push_back(triangleShadingBudget(scene, d, t, convention));
    budgets.push_back(std::move(b));
  }
  const int lights = int(scene.lights.size());
  std::array<glm::dvec3, kMaxLights> lightColor{};
  PixelInputs in;
  in.lights = lights;
  in.ambient = scene.ambient;
  for (int k = 0; k < lights; ++k) {
    const glm::vec3 c = scene.lights[std::size_t(k)].color;
    lightColor[std::size_t(k)] = glm::dvec3(c);
    in.lightColor[std::size_t(k)] = std::max({c.r, c.g, c.b});
  }
  const bool specularOn = (scene.features & kFeatureSpecular) != 0;
  const double u = kUnitRoundoff;

  for (std::size_t p = 0; p < pixels; ++p) {
    const PixelHit h = hitOf(vis, p);
    if (h.draw < 0 || std::size_t(h.draw) >= scene.draws.size()) continue;
    const Draw& draw = scene.draws[std::size_t(h.draw)];
    const Mesh& mesh = scene.meshes[std::size_t(draw.mesh)];
    if (h.tri < 0 || std::size_t(h.tri) >= mesh.triangleCount()) continue;
    const Material& mat = scene.materials[std::size_t(draw.material)];
    const std::size_t t3 = 3 * std::size_t(h.tri);
    const ReferenceCorner* rc = &corners[std::size_t(h.draw)][t3];

    glm::dvec2 uv(0);
    glm::dvec3 viewTs(0);
    std::array<glm::dvec3, kMaxLights> lightTs{};
    double viewLongest = 0;
    std::array<double, kMaxLights> lightLongest{};
    for (int c = 0; c < 3; ++c) {
      const double b = h.bary[c];
      uv += b * glm::dvec2(mesh.texcoords[mesh.indices[t3 + std::size_t(c)]]);
      viewTs += b * rc[c].viewTs;
      viewLongest = std::max(viewLongest, rc[c].viewLength);
      for (int k = 0; k < lights; ++k) {
        lightTs[std::size_t(k)] += b * rc[c].lightTs[std::size_t(k)];
        lightLongest[std::size_t(k)] = std::max(lightLongest[std::size_t(k)], rc[c].lightLength[std::size_t(k)]);
      }
    }
    // Interpolation rounding grows with how thin the triangle is on screen.
    glm::dvec4 clip[3];
    for (int c = 0; c < 3; ++c)
      clip[c] = viewProj * glm::dmat4(draw.model) * glm::dvec4(glm::dvec3(mesh.positions[mesh.indices[t3 + std::size_t(c)]]), 1.0);
    const double interp = kInterpUlps * u * screenSliverFactor(clip, vis.width, vis.height);
    if (vis.edgeBand > 0)
      out.edge[p] = distanceToEdge(clip, vis.width, vis.height, double(p % std::size_t(vis.width)) + 0.5,
                                   double(p / std::size_t(vis.width)) + 0.5) <= vis.edgeBand;
    // Rounding of the interpolated texcoord, as a fraction of a texel of each texture.
    const double uvErr = interp * maxAbsUv(mesh, std::size_t(h.tri));

    glm::dvec3 n(0, 0, 1);
    PixelPerturbation ref, pair;
    const std::uint32_t features = drawFeatures(scene, draw);
    if (features & kFeatureNormalMap) {
      const TexelSample s = sampleLinearRepeat(*mat.normalMap, uv, uvErr * std::max(mat.normalMap->width, mat.normalMap->height));
      n = glm::dvec3(s.value) * 2.0 - 1.0;  // decodeNormal()
      // rgb*2 - 1 doubles the sampling error; normalising doubles it again relative to |n|.
      ref.n = 2.0 * 2.0 * glm::length(glm::dvec3(s.error)) / glm::length(n);
      const TexelSample sp = sampleLinearRepeat(*mat.normalMap, uv,
                                                kPairUvFactor * uvErr * std::max(mat.normalMap->width, mat.normalMap->height));
      pair.n = 2.0 * 2.0 * glm::length(glm::dvec3(sp.pairError)) / glm::length(n);
    }
    glm::dvec3 base = glm::dvec3(mat.baseTint);
    const double tint = std::max({mat.baseTint.r, mat.baseTint.g, mat.baseTint.b});
    if (features & kFeatureBaseTexture) {
      const TexelSample s = sampleLinearRepeat(*mat.baseColor, uv, uvErr * std::max(mat.baseColor->width, mat.baseColor->height));
      base = glm::dvec3(s.value) * glm::dvec3(mat.baseTint);
      ref.base = std::max({s.error.r, s.error.g, s.error.b}) * tint;
      const TexelSample sp = sampleLinearRepeat(*mat.baseColor, uv,
                                                kPairUvFactor * uvErr * std::max(mat.baseColor->width, mat.baseColor->height));
      pair.base = std::max({sp.pairError.r, sp.pairError.g, sp.pairError.b}) * tint;
    }
    const glm::dvec3 c = shadeTangentSpace<double>(n, base, viewTs, lightTs, lightColor, lights, double(scene.ambient),
                                                   glm::dvec3(mat.specular), double(mat.shininess), specularOn);
    out.color[p] = glm::dvec4(c, 1.0);
    out.draw[p] = h.draw, out.triangle[p] = h.tri;

    // Budgets at this pixel's own inputs (docs/equivalence.md, sec. 6).
    const TriangleShadingBudget& tb = budgets[std::size_t(h.draw)][std::size_t(h.tri)];
    in.n = glm::normalize(n);
    in.v = glm::normalize(viewTs);
    for (int k = 0; k < lights; ++k) in.l[std::size_t(k)] = glm::normalize(lightTs[std::size_t(k)]);
    in.base = std::max({base.r, base.g, base.b});
    in.specular = specularOn ? double(std::max({mat.specular.r, mat.specular.g, mat.specular.b})) : 0.0;
    in.shininess = mat.shininess;
    // Each corner's vector is off by at most vectorError * |x_i|, so the interpolated one
    // by at most vectorError * max |x_i|; relative to the interpolated length (known here
    // exactly), and doubled by the normalisation.
    // The pair's cpu side adds its generator's bound (pairFrameAngle, verify/error_budget.h).
    const double frameAngle = formulationFrameAngle(tb.frame, formulation);
    const double vectorError = frameAngle + kDotUlps * u + interp;
    const double pairVectorError = pairFrameAngle(tb.frame, formulation) + kDotUlps * u + interp;
    // Two conventions whose exact frames agree within frameAngle (the condition of a
    // conditional pair, check/frame_conditions.h), each evaluated within frameAngle of its
    // own exact frame, one of them possibly by the cpu path's generator.
    const double equalVectorError = 3.0 * frameAngle + tb.frame.cpuGenerator + kDotUlps * u + interp;
    PixelPerturbation equal = pair;
    ref.v = 2.0 * vectorError * viewLongest / glm::length(viewTs);
    pair.v = 2.0 * pairVectorError * viewLongest / glm::length(viewTs);
    equal.v = 2.0 * equalVectorError * viewLongest / glm::length(viewTs);
    for (int k = 0; k < lights; ++k) {
      const double len = glm::length(lightTs[std::size_t(k)]);
      ref.l[std::size_t(k)] = 2.0 * vectorError * lightLongest[std::size_t(k)] / len;
      pair.l[std::size_t(k)] = 2.0 * pairVectorError * lightLongest[std::size_t(k)] / len;
      equal.l[std::size_t(k)] = 2.0 * equalVectorError * lightLongest[std::size_t(k)] / len;
    }
    in.powEvaluations = 1;
    out.tolerance[p] = pixelShadingBound(in, ref) + kShadeUlps * u;
    in.powEvaluations = 2;
    out.pairTolerance[p] = pixelShadingBound(in, pair) + 2.0 * kShadeUlps * u;
    out.equalFramesTolerance[p] = pixelShadingBound(in, equal) + 2.0 * kShadeUlps * u;
  }
  return out;
}

ImageF heatMap(const ImageF& gpu, const std::vector<glm::dvec4>& ref, const std::vector<double>& budget) {
  ImageF out(gpu.width, gpu.height, 4);
  const glm::dvec3 stops[5] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  for (std::size_t p = 0; p < ref.size(); ++p) {
    glm::dvec3 c(0.12);
    if (budget[p] > 0) {
      double worst = 0;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(gpu.data[4 * p + std::size_t(k)]) - ref[p][k]));
      const double x = worst / budget[p];
      if (!std::isfinite(x) || x > 1.0) {
        c = glm::dvec3(1.0);
      } else {
        // Square-root scale so that small fractions of the budget stay visible.
        const double s = std::sqrt(x) * 4.0;
        const int i = std::min(3, int(s));
        c = glm::mix(stops[i], stops[i + 1], s - i);
      }
    }
    for (int k = 0; k < 3; ++k) out.data[4 * p + std::size_t(k)] = float(c[k]);
    out.data[4 * p + 3] = 1.0f;
  }
  return out;
}

}  // namespace gsb
