// The lecture's 'tangent = up' frame: the GLSL twin of include/gsbump/core/up_frame.h (methods up and
// cpu-up). Same names, same arguments, same order of operations; see that header for the
// choice of axes, the handedness rule and the float32 budget.
#include "lib/tangent_frame.glsl"

// kUpAxis, kUpSecondAxis and kFlagUpParallel: lib/shared_defs.glsl (shaders/shared.defs).

// C++: upTangent(). Selects instead of a branch, as robustTangent.
vec3 upTangent(vec3 n, inout int flags) {
  float eps2 = kCollapseEps * kCollapseEps;
  vec3 b = cross(kUpAxis, n);
  bool parallel = !(dot(b, b) > eps2);
  b = parallel ? cross(kUpSecondAxis, n) : b;
  flags |= parallel ? kFlagUpParallel : 0;
  b = normalize(b);
  return normalize(cross(n, b));
}

// C++: upFrame(). nIn is the vertex normal as stored (any length). The result is a
// RobustCorner like robustTangent's: rows are lengyelFrame(c.normal, c.tangent).
RobustCorner upFrame(vec3 nIn, RobustTriangle tri) {
  RobustCorner c;
  RobustNormal cnorm = robustNormal(nIn, tri);
  c.flags = cnorm.flags;
  float w = cnorm.uvOk ? cnorm.w : 1.0;
  vec3 t = upTangent(cnorm.n, c.flags);
  c.tangent = vec4(t, w);
  c.normal = cnorm.n;
  if (!cnorm.haveNormal) {
    c.tangent = vec4(1.0, 0.0, 0.0, 1.0);
    c.normal = vec3(0.0, 0.0, 1.0);
    c.flags = cnorm.flags;
  }
  return c;
}
