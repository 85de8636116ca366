// Per-pixel cotangent frame from screen-space derivatives (Schüler, "Normal Mapping
// Without Precomputed Tangents", 2013): no tangent attribute and no geometry stage.
// Fragment stage only (dFdx/dFdy); it has no C++ twin, since derivatives exist only on
// the GPU. Like Kilgard's, the frame holds texture-coordinate gradients, so it equals
// Lengyel's only for orthogonal UVs. `p` should be eye-relative to keep its bits.
#include "lib/tangent_frame.glsl"

FrameRows derivativeFrame(vec3 p, vec3 n, vec2 uv) {
  vec3 dp1 = dFdx(p), dp2 = dFdy(p);
  vec2 duv1 = dFdx(uv), duv2 = dFdy(uv);
  vec3 dp2perp = cross(dp2, n), dp1perp = cross(n, dp1);
  vec3 t = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;
  float m = max(dot(t, t), dot(b, b));
  FrameRows f;
  f.n = n;
  if (m > 0.0 && !isinf(m)) {
    float s = inversesqrt(m);
    f.t = t * s;
    f.b = b * s;
  } else {
    // No texture-coordinate derivatives (a degenerate pixel quad): basis around N.
    duffBasis(n, f.t, f.b);
  }
  return f;
}
