// Tangent frames per triangle: the GLSL twin of include/gsbump/core/tangent_frame.h.
// Same names, same arguments, the same arithmetic in the same order (selects where the
// C++ branches, taking the same decisions); see that header for the
// notation, the handedness convention, the preconditions of the naive formulation and
// the fallback chain of the robust one.
#include "lib/safe_math.glsl"

struct TriangleDerivatives {
  vec3 sdir;  // dP/ds
  vec3 tdir;  // dP/dt
  float det;
};

// Lengyel's 2x2 solve in edge-difference form. C++: lengyelTriangle().
TriangleDerivatives lengyelTriangle(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  vec3 e1 = p1 - p0;
  vec3 e2 = p2 - p0;
  float s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  float s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  float det = s1 * t2 - s2 * t1;
  float r = 1.0 / det;
  TriangleDerivatives d;
  d.sdir = (t2 * e1 - t1 * e2) * r;
  d.tdir = (s1 * e2 - s2 * e1) * r;
  d.det = det;
  return d;
}

// Gram-Schmidt against the vertex normal n (unit) and handedness. C++: lengyelTangent().
vec4 lengyelTangent(vec3 n, vec3 sdir, vec3 tdir) {
  vec3 t = normalize(sdir - n * dot(n, sdir));
  float w = dot(cross(n, sdir), tdir) < 0.0 ? -1.0 : 1.0;
  return vec4(t, w);
}

struct KilgardGradients {
  vec3 cn;  // normalize(C), C = -det * dP/ds
  vec3 dn;  // normalize(D), D = det * dP/dt
};

// Kilgard 2007, edge-difference form. C++: kilgardGradients().
KilgardGradients kilgardGradients(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  vec3 e1 = p1 - p0;
  vec3 e2 = p2 - p0;
  float s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  float s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  vec3 c = -(t2 * e1 - t1 * e2);
  vec3 d = s1 * e2 - s2 * e1;
  KilgardGradients g;
  g.cn = normalize(c);
  g.dn = normalize(d);
  return g;
}

struct FrameRows {
  vec3 t;
  vec3 b;
  vec3 n;
};

// Kilgard's rows T_i = cross(Dn, N_i), B_i = cross(Cn, N_i). C++: kilgardFrame().
FrameRows kilgardFrame(vec3 n, vec3 cn, vec3 dn) {
  FrameRows f;
  f.t = cross(dn, n);
  f.b = cross(cn, n);
  f.n = n;
  return f;
}

// Rows from a tangent with handedness: B = w * cross(N, T). C++: lengyelFrame().
FrameRows lengyelFrame(vec3 n, vec4 tangent) {
  FrameRows f;
  f.t = tangent.xyz;
  f.b = tangent.w * cross(n, tangent.xyz);
  f.n = n;
  return f;
}

// (dot(T,v), dot(B,v), dot(N,v)). C++: toTangentSpace().
vec3 toTangentSpace(FrameRows f, vec3 v) {
  return vec3(dot(f.t, v), dot(f.b, v), dot(f.n, v));
}

// ------------------------------------------------------------ robust formulation

// kDegenerateEps, kCollapseEps and the kFlag* bits (kFlagUpParallel for lib/up_frame.glsl too):
// lib/shared_defs.glsl (shaders/shared.defs).

struct RobustTriangle {
  vec3 sdir;        // along dP/ds (any positive length)
  vec3 tdir;        // along dP/dt
  vec3 faceNormal;  // cross(e1, e2), scaled
  vec3 sHat, tHat;  // unit sdir, tdir, once per triangle (valid when sOk, tOk)
  bool sOk, tOk;
  float detSign;    // sign(det), +1 for det = 0
  int flags;
};

// C++: robustTriangle().
RobustTriangle robustTriangle(vec3 p0, vec3 p1, vec3 p2, vec2 w0, vec2 w1, vec2 w2) {
  RobustTriangle r;
  r.flags = 0;
  vec3 e1 = p1 - p0, e2 = p2 - p0;
  vec2 d1 = w1 - w0, d2 = w2 - w0;
  bool edgesOk = scaleToUnit(e1, e2);
  bool uvOk = scaleToUnit(d1, d2);
  r.faceNormal = cross(e1, e2);
  float eps = kDegenerateEps;
  if (!edgesOk || dot(r.faceNormal, r.faceNormal) <= eps * eps * dot(e1, e1) * dot(e2, e2))
    r.flags |= kFlagAreaDegenerate;
  float det = d1.x * d2.y - d2.x * d1.y;
  if (!uvOk || abs(det) <= eps * (abs(d1.x * d2.y) + abs(d2.x * d1.y))) r.flags |= kFlagUvDegenerate;
  float sgn = det < 0.0 ? -1.0 : 1.0;
  r.detSign = sgn;
  r.sdir = (d2.y * e1 - d1.y * e2) * sgn;
  r.tdir = (d1.x * e2 - d2.x * e1) * sgn;
  r.sOk = safeNormalize(r.sdir, r.sHat);
  r.tOk = safeNormalize(r.tdir, r.tHat);
  return r;
}

// Duff et al. 2017: (b1, b2, n) right-handed orthonormal, n unit. C++: duffBasis().
void duffBasis(vec3 n, out vec3 b1, out vec3 b2) {
  float sgn = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (sgn + n.z);
  float b = n.x * n.y * a;
  b1 = vec3(1.0 + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
  b2 = vec3(b, sgn + n.y * n.y * a, -n.y);
}

struct RobustCorner {
  vec4 tangent;  // xyz unit, w = +-1
  vec3 normal;   // the unit normal the frame is built around
  int flags;
};

// C++: robustNormal(). The normal a corner's frame is built around, the first step of
// robustTangent and robustKilgardFrame: the vertex normal, else the face normal
// (face-normal), else none (unperturbed: the caller takes the identity frame); w is the
// triangle's handedness about it, uvOk whether its UV directions may be used.
struct RobustNormal {
  vec3 n;
  int flags;  // the triangle's flags plus face-normal or unperturbed
  bool haveNormal;
  float w;
  bool uvOk;
};

RobustNormal robustNormal(vec3 nIn, RobustTriangle tri) {
  RobustNormal r;
  vec3 nv, nf;
  bool vertexOk = safeNormalize(nIn, nv);
  bool faceOk = (tri.flags & kFlagAreaDegenerate) == 0 && safeNormalize(tri.faceNormal, nf);
  r.haveNormal = vertexOk || faceOk;
  r.n = vertexOk ? nv : nf;
  r.flags = tri.flags | (vertexOk ? 0 : (r.haveNormal ? kFlagFaceNormal : kFlagUnperturbed));
  r.w = dot(r.n, cross(tri.sdir, tri.tdir)) < 0.0 ? -1.0 : 1.0;
  r.uvOk = (tri.flags & (kFlagUvDegenerate | kFlagAreaDegenerate)) == 0;
  return r;
}

// C++: robustTangent(). nIn is the vertex normal as stored (any length).
// Same decisions and results as the C++ twin, written as selects instead of early
// returns: a SIMD geometry stage runs every branch under a mask anyway.
RobustCorner robustTangent(vec3 nIn, RobustTriangle tri) {
  RobustCorner c;
  RobustNormal cnorm = robustNormal(nIn, tri);
  bool haveNormal = cnorm.haveNormal;
  vec3 n = cnorm.n;
  float w = cnorm.w;
  bool uvOk = cnorm.uvOk;
  float eps2 = kCollapseEps * kCollapseEps;
  vec3 tp = tri.sHat - n * dot(n, tri.sHat);
  vec3 bp = tri.tHat - n * dot(n, tri.tHat);
  vec3 tpn, bpn;
  bool fromS = uvOk && tri.sOk && dot(tp, tp) > eps2 && safeNormalize(tp, tpn);
  bool fromT = !fromS && uvOk && tri.tOk && dot(bp, bp) > eps2 && safeNormalize(bp, bpn);
  vec3 b1, b2;
  duffBasis(n, b1, b2);
  c.flags = cnorm.flags | (!haveNormal ? 0 : (fromS ? 0 : (fromT ? kFlagFromBitangent : kFlagBasisFromNormal)));
  c.tangent = fromS ? vec4(tpn, w) : (fromT ? vec4(cross(bpn, n) * w, w) : vec4(b1, 1.0));
  c.normal = n;
  if (!haveNormal) {
    c.tangent = vec4(1.0, 0.0, 0.0, 1.0);
    c.normal = vec3(0.0, 0.0, 1.0);
  }
  return c;
}

struct RobustKilgardCorner {
  FrameRows rows;  // T, B (Kilgard's lengths where no fallback), N unit
  int flags;
};

// C++: robustKilgardFrame(). Kilgard's rows from the robust triangle step: his Cn, Dn are
// -detSign * sHat and detSign * tHat; a collapsed row is rebuilt from the other, and no
// UV direction gives gs's basis-from-normal frame. Selects, as robustTangent.
RobustKilgardCorner robustKilgardFrame(vec3 nIn, RobustTriangle tri) {
  RobustKilgardCorner c;
  RobustNormal cnorm = robustNormal(nIn, tri);
  bool haveNormal = cnorm.haveNormal;
  vec3 n = cnorm.n;
  float w = cnorm.w;
  bool uvOk = cnorm.uvOk;
  float eps2 = kCollapseEps * kCollapseEps;
  vec3 cn = -tri.detSign * tri.sHat;
  vec3 dn = tri.detSign * tri.tHat;
  vec3 t = cross(dn, n);
  vec3 b = cross(cn, n);
  bool tOk = uvOk && tri.tOk && dot(t, t) > eps2;
  bool bOk = uvOk && tri.sOk && dot(b, b) > eps2;
  vec3 b1, b2;
  duffBasis(n, b1, b2);
  c.flags = cnorm.flags |
            (!haveNormal ? 0 : (tOk ? (bOk ? 0 : kFlagFromBitangent) : (bOk ? kFlagFromTangent : kFlagBasisFromNormal)));
  c.rows.t = tOk ? t : (bOk ? w * cross(b, n) : b1);
  c.rows.b = bOk ? b : (tOk ? w * cross(n, t) : cross(n, b1));
  c.rows.n = n;
  if (!haveNormal) {
    c.rows.t = vec3(1.0, 0.0, 0.0);
    c.rows.b = vec3(0.0, 1.0, 0.0);
    c.rows.n = vec3(0.0, 0.0, 1.0);
  }
  return c;
}
