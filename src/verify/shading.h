// gsbump core: the C++ twin of shaders/lib/shading.glsl (same names, same order of
// operations; the GPU's pow and inversesqrt are its own, so the two agree within the
// budget of docs/equivalence.md, not to the bit). The CPU reference image evaluates it
// in double.
#pragma once

#include <array>

#include <gsbump/core/tangent_frame.h>
#include "scene/scene.h"

namespace gsb {

// GLSL: shadeTangentSpace(). `lights` entries are used up to `lightCount`.
// `naive` mirrors the GSB_NAIVE variant (plain normalize, for the stability report).
template <class T>
Vec3<T> shadeTangentSpace(Vec3<T> n, Vec3<T> base, Vec3<T> viewTs, const std::array<Vec3<T>, kMaxLights>& lightTs,
                          const std::array<Vec3<T>, kMaxLights>& lightColor, int lightCount, T ambient, Vec3<T> specular, T shininess,
                          bool specularOn, bool naive = false) {
  Vec3<T> nHat, v, l, h;
  if (naive) {
    nHat = normalizeMirror<T>(n);
    v = normalizeMirror<T>(viewTs);
  } else {
    nHat = safeNormalize<T>(n, nHat) ? nHat : Vec3<T>(0, 0, 1);
    v = safeNormalize<T>(viewTs, v) ? v : Vec3<T>(0, 0, 1);
  }
  Vec3<T> color = base * ambient;
  for (int k = 0; k < lightCount; ++k) {
    if (naive) l = normalizeMirror<T>(lightTs[std::size_t(k)]);
    else safeNormalize<T>(lightTs[std::size_t(k)], l);  // zero when the light has no direction: nl = 0
    const T nl = std::max(glm::dot(nHat, l), T(0));
    Vec3<T> term = base;
    if (specularOn) {
      if (naive) h = normalizeMirror<T>(l + v);
      else safeNormalize<T>(l + v, h);  // zero when l = -v: no highlight
      term += specular * std::pow(std::max(glm::dot(nHat, h), T(0)), shininess);
    }
    color += lightColor[std::size_t(k)] * (nl * term);
  }
  return color;
}

// Light and eye positions in a draw's object space, as float: the exact values the
// renderer uploads (it calls this), so the CPU reference starts from the same numbers.
struct ObjectSpacePoints {
  glm::vec3 eye;
  std::array<glm::vec3, kMaxLights> lights{};
};
ObjectSpacePoints objectSpacePoints(const Scene& scene, const Draw& draw);

}  // namespace gsb
