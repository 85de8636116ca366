// Tangent-space shading shared by every path (so images differ only through the
// frame). Interface-free: everything arrives as arguments.
//
//   color = base*ambient + sum_k lightColor_k * max(n.l_k, 0) * (base + specular * max(n.h_k, 0)^shininess)
//
// with n the decoded normal-map normal, l_k and v the normalised interpolated
// tangent-space light and view vectors, h_k = normalize(l_k + v) (Blinn-Phong). The
// specular lobe is weighted by n.l as in the rendering equation, which keeps the
// shading continuous where n.l crosses 0 (docs/equivalence.md uses that).
//
// Every normalisation is length-checked (docs/stability.md): a normal-map texel that
// filters to the zero vector shades unperturbed, an eye or light lying on the surface
// contributes no direction, and l = -v leaves no highlight, instead of NaN.
#include "lib/shared_defs.glsl"  // texture units, attribute locations (shaders/shared.defs)
#include "lib/safe_math.glsl"

// rgb = n*0.5 + 0.5  <=>  n = rgb*2 - 1. C++: decodeNormal() in include/gsbump/core/height_map.h.
vec3 decodeNormal(vec4 texel) {
  return texel.xyz * 2.0 - 1.0;
}

#ifdef GSB_CUBE_NORMALIZE
// The Cg book's normalization cube map: a texture fetch instead of normalize() (l, v, h).
layout(binding = kUnitNormalizeCube) uniform samplerCube u_normalizeCube;
vec3 cubeNormalize(vec3 v) {
  return texture(u_normalizeCube, v).xyz * 2.0 - 1.0;
}
#endif

vec3 shadeTangentSpace(vec3 n, vec3 base, vec3 viewTs, vec3 lightTs[GSB_LIGHT_COUNT],
                       vec3 lightColor[GSB_LIGHT_COUNT], float ambient, vec3 specular, float shininess) {
  vec3 nHat, v, l, h;
#ifdef GSB_NAIVE
  // Naive variant (the stability report's comparison): plain normalize() everywhere.
  nHat = normalize(n);
  v = normalize(viewTs);
#else
  // No branches (a SIMD rasteriser would run both sides): a failed safeNormalize leaves
  // the zero vector, which contributes nothing below; n and v fall back to +z.
  nHat = safeNormalize(n, nHat) ? nHat : vec3(0.0, 0.0, 1.0);
  v = safeNormalize(viewTs, v) ? v : vec3(0.0, 0.0, 1.0);
#endif
#ifdef GSB_CUBE_NORMALIZE
  v = cubeNormalize(viewTs);
#endif
  vec3 color = base * ambient;
  for (int k = 0; k < GSB_LIGHT_COUNT; ++k) {
#if defined(GSB_CUBE_NORMALIZE)
    l = cubeNormalize(lightTs[k]);
#elif defined(GSB_NAIVE)
    l = normalize(lightTs[k]);
#else
    safeNormalize(lightTs[k], l);  // zero when the light has no direction: nl = 0
#endif
    float nl = max(dot(nHat, l), 0.0);
    vec3 term = base;
#if defined(GSB_SPECULAR) && defined(GSB_CUBE_NORMALIZE)
    h = cubeNormalize(l + v);
    term += specular * pow(max(dot(nHat, h), 0.0), shininess);
#elif defined(GSB_SPECULAR) && defined(GSB_NAIVE)
    h = normalize(l + v);
    term += specular * pow(max(dot(nHat, h), 0.0), shininess);
#elif defined(GSB_SPECULAR)
    safeNormalize(l + v, h);  // zero when l = -v: no highlight (pow(0, p) = 0 for p >= 1)
    term += specular * pow(max(dot(nHat, h), 0.0), shininess);
#endif
    color += lightColor[k] * (nl * term);
  }
  return color;
}
