// Length checks before every normalisation, shared by the setup and shading stages.
// C++ twins: scaleToUnit(), safeNormalize() in src/core/tangent_frame.h.

const float kFloatMin = 1.17549435e-38;  // FLT_MIN: smaller counts as zero (GPUs may flush denormals)
// Within [2^-20, 2^20] the scaling is skipped: the results are the scaled ones (the C++
// twin's comment says why).
const float kScaleFreeLow = 1.0 / 1048576.0;
const float kScaleFreeHigh = 1048576.0;

// Scales x and y by one power of two (exact) so that their largest |component| lands in
// [0.5, 1); false when that component is zero, below FLT_MIN or infinite.
bool scaleToUnit(inout vec3 x, inout vec3 y) {
  vec3 a = max(abs(x), abs(y));
  float m = max(a.x, max(a.y, a.z));
  if (m >= kScaleFreeLow && m <= kScaleFreeHigh) return true;
  if (!(m >= kFloatMin) || isinf(m)) return false;
  int e;
  frexp(m, e);
  x = ldexp(x, ivec3(-e));
  y = ldexp(y, ivec3(-e));
  return true;
}

bool scaleToUnit(inout vec2 x, inout vec2 y) {
  vec2 a = max(abs(x), abs(y));
  float m = max(a.x, a.y);
  if (m >= kScaleFreeLow && m <= kScaleFreeHigh) return true;
  if (!(m >= kFloatMin) || isinf(m)) return false;
  int e;
  frexp(m, e);
  x = ldexp(x, ivec2(-e));
  y = ldexp(y, ivec2(-e));
  return true;
}

// Unit vector along v, or false when v is too short (or too long) to have a direction.
// Fast path: |v|^2 in [2^-40, 2^40] needs no scaling (no component's square can then
// overflow, and one whose square underflows is below half an ulp of the sum).
bool safeNormalize(vec3 v, out vec3 o) {
  float d = dot(v, v);
  if (d >= kScaleFreeLow * kScaleFreeLow && d <= kScaleFreeHigh * kScaleFreeHigh) {
    o = v * inversesqrt(d);
    return true;
  }
  vec3 dummy = vec3(0.0);
  o = vec3(0.0);
  if (!scaleToUnit(v, dummy)) return false;
  o = v * inversesqrt(dot(v, v));
  return true;
}
