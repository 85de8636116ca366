// Length checks before every normalisation, shared by the setup and shading stages.
// C++ twins: scaleToUnit(), safeNormalize() in src/core/tangent_frame.h.

const float kFloatMin = 1.17549435e-38;  // FLT_MIN: smaller counts as zero (GPUs may flush denormals)

// Written without branches: SIMD rasterisers (llvmpipe) run both sides of a branch under
// a mask, so a rarely taken slow path would cost every pixel. The scaling is always
// applied here; it is exact, so the results are those of the C++ twin, which skips it
// where it changes nothing.

// Scales x and y by one power of two (exact) so that their largest |component| lands in
// [0.5, 1); false when that component is zero, below FLT_MIN or infinite.
bool scaleToUnit(inout vec3 x, inout vec3 y) {
  vec3 a = max(abs(x), abs(y));
  float m = max(a.x, max(a.y, a.z));
  int e;
  frexp(m, e);
  x = ldexp(x, ivec3(-e));
  y = ldexp(y, ivec3(-e));
  return m >= kFloatMin && !isinf(m);
}

bool scaleToUnit(inout vec2 x, inout vec2 y) {
  vec2 a = max(abs(x), abs(y));
  float m = max(a.x, a.y);
  int e;
  frexp(m, e);
  x = ldexp(x, ivec2(-e));
  y = ldexp(y, ivec2(-e));
  return m >= kFloatMin && !isinf(m);
}

// Unit vector along v, or false (and the zero vector) when v is too short or too long to
// have a direction. Cheaper than scaleToUnit, and per pixel that matters: one select of
// the exact factor 2^-64, 1 or 2^64 by the largest component keeps dot(v, v) in float's
// normal range for every finite v (|v| in [2^-60, 2^60] is left alone), and exact
// power-of-two scaling does not change the normalised result.
bool safeNormalize(vec3 v, out vec3 o) {
  vec3 a = abs(v);
  float m = max(a.x, max(a.y, a.z));
  float s = m > 1152921504606846976.0 ? 1.0 / 18446744073709551616.0 : (m < 1.0 / 1152921504606846976.0 ? 18446744073709551616.0 : 1.0);
  vec3 w = v * s;
  bool ok = m >= kFloatMin && !isinf(m);
  o = ok ? w * inversesqrt(dot(w, w)) : vec3(0.0);
  return ok;
}
