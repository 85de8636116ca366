// Length checks before every normalisation, shared by the setup and shading stages.
// C++ twins: scaleToUnit(), safeNormalize() in include/gsbump/core/tangent_frame.h.
// kFloatMin and safeNormalize's limits come from lib/shared_defs.glsl (shaders/shared.defs).
#include "lib/shared_defs.glsl"

// Written without branches: SIMD rasterisers (llvmpipe) run both sides of a branch under
// a mask, so a rarely taken slow path would cost every pixel; each choice below is a
// select, taking the same decision as the C++ twin's branch.

// Scales x and y by one power of two (exact) so that their largest |component| m lands in
// [0.5, 1), except that m in [kScaleFreeLow, kScaleFreeHigh] = [2^-20, 2^20] is left
// unscaled, as in the C++ twin (the argument for that range is in its header); false when
// m is zero, below FLT_MIN or infinite (then x and y are not used: every caller flags the
// triangle degenerate and takes a fallback that ignores them).
bool scaleToUnit(inout vec3 x, inout vec3 y) {
  vec3 a = max(abs(x), abs(y));
  float m = max(a.x, max(a.y, a.z));
  int e;
  frexp(m, e);
  e = m >= kScaleFreeLow && m <= kScaleFreeHigh ? 0 : e;
  x = ldexp(x, ivec3(-e));
  y = ldexp(y, ivec3(-e));
  return m >= kFloatMin && !isinf(m);
}

bool scaleToUnit(inout vec2 x, inout vec2 y) {
  vec2 a = max(abs(x), abs(y));
  float m = max(a.x, a.y);
  int e;
  frexp(m, e);
  e = m >= kScaleFreeLow && m <= kScaleFreeHigh ? 0 : e;
  x = ldexp(x, ivec2(-e));
  y = ldexp(y, ivec2(-e));
  return m >= kFloatMin && !isinf(m);
}

// Unit vector along v, or false (and the zero vector) when v is too short or too long to
// have a direction. The same steps as the C++ twin: one select of the exact factor
// kNormalizeDown, 1 or kNormalizeUp by the largest component m brings m into
// [2^-50, 2^60] (dot(v, v) cannot overflow, and a flushed subnormal square is below half
// its ulp: the twin's header says why), then v * inversesqrt(dot(v, v)). Cheaper than
// scaleToUnit, and per pixel that matters.
bool safeNormalize(vec3 v, out vec3 o) {
  vec3 a = abs(v);
  float m = max(a.x, max(a.y, a.z));
  float s = m > kNormalizeLarge ? kNormalizeDown : (m < kNormalizeSmall ? kNormalizeUp : 1.0);
  vec3 w = v * s;
  bool ok = m >= kFloatMin && !isinf(m);
  o = ok ? w * inversesqrt(dot(w, w)) : vec3(0.0);
  return ok;
}
