// gsbump core: per-triangle tangent frames, the C++ twin of shaders/lib/tangent_frame.glsl.
//
// Notation (as in Lengyel 2001 and the lecture): P = position, (s,t) = texcoord,
// e1 = P1-P0, e2 = P2-P0, (s1,t1) = uv1-uv0, (s2,t2) = uv2-uv0,
// det = s1*t2 - s2*t1 (twice the signed UV area).
//
// Every function below exists twice, here and in the GLSL file, with the same name,
// the same arguments and the same arithmetic in the same order (where C++ branches, the
// GLSL selects with the same decision), so the CPU path (double) and the geometry shader
// (float32) evaluate the same expression. normalizeMirror stands for GLSL's normalize.
// The templates also run in float, which the error-budget tests use to emulate the
// shader; tests/gpu/twin_test.cpp compares them with the captured GPU frames (bit-equal
// on the stability battery; elsewhere the GPU's inversesqrt may differ by an ulp:
// docs/equivalence.md, section 9).
//
// Handedness: w = +1 when (T, B, N) with B = dP/dt is right-handed, i.e.
// dot(cross(N, dP/ds), dP/dt) >= 0; the shader rebuilds B = w * cross(N, T).
// The boundary case dot == 0 gives w = +1 (pinned by a unit test).
//
// Two formulations of the Lengyel frame exist, both in GLSL and here:
// - naive (lengyelTriangle, lengyelTangent): Lengyel's text as written. Preconditions:
//   det != 0, N not parallel to dP/ds, no overflow in |dP/ds|^2. Kept, as a named
//   variant, to measure what the robust one buys (docs/stability.md).
// - robust (robustTriangle, robustTangent): the default of the gs and cpu paths. The
//   same frame wherever the naive one is well defined, and a documented fallback,
//   flagged per corner, wherever it is not (see FrameFlag).
// Kilgard's gradient frame likewise:
// - naive (kilgardGradients, kilgardFrame): as published. Preconditions: C != 0, D != 0
//   (det != 0 and a triangle of nonzero area), N not zero, no overflow in |C|^2, |D|^2.
// - robust (robustTriangle, robustKilgardFrame): the default of the gs-kilgard path. The
//   same triangle step, tests and flags as the robust Lengyel frame, the same rows as
//   the naive Kilgard frame wherever those are well defined, and the same fallbacks.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>
#include <gsbump/core/mesh_view.h>
#include <gsbump/core/shared_defs.h>
#include <gsbump/core/status.h>

namespace gsb {

template <class T>
using Vec2 = glm::vec<2, T, glm::defaultp>;
template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T>
using Vec4 = glm::vec<4, T, glm::defaultp>;

// GLSL normalize(v) = v * inversesqrt(dot(v, v)).
template <class T>
Vec3<T> normalizeMirror(Vec3<T> v) {
  return v * (T(1) / std::sqrt(glm::dot(v, v)));
}

// dP/ds and dP/dt of one triangle: Lengyel's 2x2 solve in edge-difference form.
// GLSL: lengyelTriangle().
template <class T>
struct TriangleDerivatives {
  Vec3<T> sdir;  // dP/ds
  Vec3<T> tdir;  // dP/dt
  T det;
};

template <class T>
TriangleDerivatives<T> lengyelTriangle(Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  const Vec3<T> e1 = p1 - p0;
  const Vec3<T> e2 = p2 - p0;
  const T s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  const T s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  const T det = s1 * t2 - s2 * t1;
  const T r = T(1) / det;
  TriangleDerivatives<T> d;
  d.sdir = (t2 * e1 - t1 * e2) * r;
  d.tdir = (s1 * e2 - s2 * e1) * r;
  d.det = det;
  return d;
}

// Per-vertex tangent (xyz) and handedness (w) from the triangle's dP/ds, dP/dt and the
// vertex normal n (unit): Gram-Schmidt T = normalize(sdir - n*dot(n,sdir)).
// GLSL: lengyelTangent().
template <class T>
Vec4<T> lengyelTangent(Vec3<T> n, Vec3<T> sdir, Vec3<T> tdir) {
  const Vec3<T> t = normalizeMirror<T>(sdir - n * glm::dot(n, sdir));
  const T w = glm::dot(glm::cross(n, sdir), tdir) < T(0) ? T(-1) : T(1);
  return Vec4<T>(t, w);
}

// Kilgard's normalised texture-coordinate gradient directions, edge-difference form:
// C = -(t2*e1 - t1*e2) = -det * dP/ds, D = s1*e2 - s2*e1 = det * dP/dt.
// GLSL: kilgardGradients().
template <class T>
struct KilgardGradients {
  Vec3<T> cn;  // normalize(C)
  Vec3<T> dn;  // normalize(D)
};

template <class T>
KilgardGradients<T> kilgardGradients(Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  const Vec3<T> e1 = p1 - p0;
  const Vec3<T> e2 = p2 - p0;
  const T s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  const T s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  const Vec3<T> c = -(t2 * e1 - t1 * e2);
  const Vec3<T> d = s1 * e2 - s2 * e1;
  return {normalizeMirror<T>(c), normalizeMirror<T>(d)};
}

// Kilgard's per-vertex rows: T_i = cross(Dn, N_i) (direction of grad s in the tangent
// plane), B_i = cross(Cn, N_i) (direction of grad t). A cotangent frame: it equals
// Lengyel's (T, B) only for orthogonal UVs and N_i = face normal.
// GLSL: kilgardFrame().
template <class T>
struct FrameRows {
  Vec3<T> t, b, n;
};

template <class T>
FrameRows<T> kilgardFrame(Vec3<T> n, Vec3<T> cn, Vec3<T> dn) {
  return {glm::cross(dn, n), glm::cross(cn, n), n};
}

// Lengyel frame rows from a tangent with handedness: B = w * cross(N, T).
// GLSL: lengyelFrame().
template <class T>
FrameRows<T> lengyelFrame(Vec3<T> n, Vec4<T> tangent) {
  const Vec3<T> t = Vec3<T>(tangent);
  return {t, tangent.w * glm::cross(n, t), n};
}

// Rotates an object-space vector into the frame: (dot(T,v), dot(B,v), dot(N,v)).
// GLSL: toTangentSpace().
template <class T>
Vec3<T> toTangentSpace(const FrameRows<T>& f, Vec3<T> v) {
  return Vec3<T>(glm::dot(f.t, v), glm::dot(f.b, v), glm::dot(f.n, v));
}

// ------------------------------------------------------------ robust formulation
//
// Stable by construction (GLSL: robustTriangle(), robustTangent() in
// shaders/lib/tangent_frame.glsl):
// 1. edge and texcoord differences, each pre-scaled by a power of two (exact) so its
//    largest component is in [0.5, 1): no overflow in squared lengths, no denormals;
// 2. scale-relative degeneracy tests with kDegenerateEps = 2^-18:
//      UV:   |det| <= eps * (|s1 t2| + |s2 t1|)   (det's sign is then uncertain)
//      area: |e1 x e2| <= eps * |e1| |e2|
//    and 1/det is never formed: only sign(det) is used, since the frame is normalised;
// 3. a length check before every normalisation;
// 4. the fallback chain, taken identically on the GPU and the CPU, flagged per corner:
//      vertex normal unusable (zero, or below FLT_MIN after scaling) -> face normal
//      Gram-Schmidt of dP/ds collapses (sin < kCollapseEps = 2^-10)  -> T from dP/dt
//      no usable UV direction (degenerate UV or area, or both collapse) -> orthonormal
//        basis around N (Duff et al. 2017, JCGT 6(1)); normal-map x/y lose their meaning
//      no usable normal either                                         -> unperturbed
//        (identity frame; the shading uses the flat normal)
// Handedness is w = sign(dot(N, cross(dP/ds, dP/dt))), which equals Lengyel's
// sign(dot(cross(N, dP/ds), dP/dt)) (scalar triple product) but stays defined when
// dP/ds is parallel to N. Neighbour frames (MikkTSpace's choice for degenerate faces)
// need adjacency, which a geometry shader does not have: left out on both sides.

// FrameFlag (kFlagUvDegenerate ... kFlagFromTangent, and kFlagUpParallel of the 'tangent =
// up' method, core/up_frame.h), kDegenerateEps = 2^-18, kCollapseEps = 2^-10 and kFloatMin =
// FLT_MIN come from core/shared_defs.h, generated with the GLSL's lib/shared_defs.glsl
// from shaders/shared.defs.
std::string frameFlagNames(int flags);  // "uv-degenerate+basis-from-normal", "none"

enum class Formulation { kRobust, kNaive };

// 2^k as T, exactly, for the range scaleToUnit needs (|k| <= 130); built from the
// exponent bits instead of calling ldexp (a libm call per component cost the CPU path
// 5x its time). Below T's normal range it takes two exact steps.
template <class T>
T exactPow2(int k) {
  if constexpr (sizeof(T) == 4) {
    if (k < -126) return exactPow2<T>(-64) * exactPow2<T>(k + 64);
    return std::bit_cast<float>(std::uint32_t(k + 127) << 23);
  } else {
    return std::bit_cast<double>(std::uint64_t(k + 1023) << 52);
  }
}

// Exponent e with m = f * 2^e, f in [0.5, 1), for a positive normal m (as frexp).
template <class T>
int frexpExponent(T m) {
  if constexpr (sizeof(T) == 4) return int((std::bit_cast<std::uint32_t>(m) >> 23) & 0xffu) - 126;
  else return int((std::bit_cast<std::uint64_t>(m) >> 52) & 0x7ffu) - 1022;
}

// x * 2^-e with e chosen so the largest |component| m of x and y lands in [0.5, 1).
// Returns false when m is 0, below FLT_MIN or not finite (x and y are then left as they
// are, and no caller uses them). The scaling is exact; multiplying by an exact power of
// two rounds like ldexp where a result leaves the normal range. GLSL: scaleToUnit() in
// lib/safe_math.glsl, the same decisions: frexp/ldexp there, exponent bits here.
//
// Range left unscaled (both languages): for m in [kScaleFreeLow, kScaleFreeHigh] =
// [2^-20, 2^20] e = 0. Every later product of up to four such values (the area test
// multiplies four lengths, then by eps^2 = 2^-36) stays in float's normal range, and
// since scaling by a power of two commutes with rounding, the decisions and the
// normalised results are those of the scaled values (a component whose products
// underflow is far below half an ulp of the sums it enters).
template <class T, int N>
bool scaleToUnit(glm::vec<N, T, glm::defaultp>& x, glm::vec<N, T, glm::defaultp>& y) {
  T m = 0;
  for (int i = 0; i < N; ++i) m = std::max({m, std::abs(x[i]), std::abs(y[i])});
  if (m >= T(kScaleFreeLow) && m <= T(kScaleFreeHigh)) return true;
  if (!(m >= T(kFloatMin)) || !std::isfinite(m)) return false;
  const T s = exactPow2<T>(-frexpExponent<T>(m));
  for (int i = 0; i < N; ++i) x[i] *= s, y[i] *= s;
  return true;
}

template <class T>
struct RobustTriangle {
  Vec3<T> sdir;        // along dP/ds (any positive length)
  Vec3<T> tdir;        // along dP/dt
  Vec3<T> faceNormal;  // cross(e1, e2), scaled
  Vec3<T> sHat, tHat;  // unit sdir, tdir, once per triangle (valid when sOk, tOk)
  bool sOk = false, tOk = false;
  T detSign = T(1);  // sign(det) (+1 for det = 0): Kilgard's Cn = -detSign sHat, Dn = detSign tHat
  int flags = kFlagNone;
};

template <class T>
bool safeNormalize(Vec3<T> v, Vec3<T>& out);

// GLSL: robustTriangle().
template <class T>
RobustTriangle<T> robustTriangle(Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  RobustTriangle<T> r;
  Vec3<T> e1 = p1 - p0, e2 = p2 - p0;
  Vec2<T> d1 = w1 - w0, d2 = w2 - w0;
  const bool edgesOk = scaleToUnit<T, 3>(e1, e2);
  const bool uvOk = scaleToUnit<T, 2>(d1, d2);
  r.faceNormal = glm::cross(e1, e2);
  const T eps = T(kDegenerateEps);
  if (!edgesOk || glm::dot(r.faceNormal, r.faceNormal) <= eps * eps * glm::dot(e1, e1) * glm::dot(e2, e2)) r.flags |= kFlagAreaDegenerate;
  const T det = d1.x * d2.y - d2.x * d1.y;
  if (!uvOk || std::abs(det) <= eps * (std::abs(d1.x * d2.y) + std::abs(d2.x * d1.y))) r.flags |= kFlagUvDegenerate;
  const T sgn = det < T(0) ? T(-1) : T(1);
  r.detSign = sgn;
  r.sdir = (d2.y * e1 - d1.y * e2) * sgn;
  r.tdir = (d1.x * e2 - d2.x * e1) * sgn;
  r.sOk = safeNormalize<T>(r.sdir, r.sHat);
  r.tOk = safeNormalize<T>(r.tdir, r.tHat);
  return r;
}

// Orthonormal basis (b1, b2) with (b1, b2, n) right-handed, n unit (Duff et al. 2017).
// GLSL: duffBasis().
template <class T>
void duffBasis(Vec3<T> n, Vec3<T>& b1, Vec3<T>& b2) {
  const T sgn = n.z >= T(0) ? T(1) : T(-1);
  const T a = T(-1) / (sgn + n.z);
  const T b = n.x * n.y * a;
  b1 = Vec3<T>(T(1) + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
  b2 = Vec3<T>(b, sgn + n.y * n.y * a, -n.y);
}

// Unit vector along v, or false (and the zero vector) when v is too short or too long
// to have a direction: its largest |component| m below FLT_MIN (GPUs may flush it) or
// infinite. GLSL: safeNormalize() in lib/safe_math.glsl, the same steps: one select of
// the exact factor kNormalizeDown, 1 or kNormalizeUp by m (2^-70 above 2^60, 2^80 below
// 2^-50, core/shared_defs.h), then v * (1 / sqrt(dot(v, v))), which mirrors GLSL's
// v * inversesqrt(dot(v, v)) (docs/equivalence.md, "C++ twins against the GPU"). After
// the scaling m is in [2^-50, 2^60]: dot(v, v) cannot overflow, and the squares a GPU may
// flush to zero (subnormal ones, below 2^-126) change it by less than 2^-26 of its value,
// a quarter of an ulp, so flushing or not gives the same float unless the exact sum lies
// that close to a rounding boundary (measured: docs/equivalence.md). Power-of-two scaling is exact,
// so it does not change the result where it is not needed. Branch-free, so a SIMD
// rasteriser pays nothing for the rare case. Preconditions: v not NaN, every component
// zero or normal (a GPU may flush a subnormal input); for T = double, |components| <
// 2^580 (dot(v, v) stays finite after the scaling).
template <class T>
bool safeNormalize(Vec3<T> v, Vec3<T>& out) {
  const Vec3<T> a = glm::abs(v);
  const T m = std::max(a.x, std::max(a.y, a.z));
  const T s = m > T(kNormalizeLarge) ? T(kNormalizeDown) : (m < T(kNormalizeSmall) ? T(kNormalizeUp) : T(1));
  const Vec3<T> w = v * s;
  const bool ok = m >= T(kFloatMin) && !std::isinf(m);
  out = ok ? w * (T(1) / std::sqrt(glm::dot(w, w))) : Vec3<T>(0);
  return ok;
}

// The frame of one corner of a draw without bump mapping (Draw::bump false), the same on
// every path: the unit vertex normal, or +Z where it has no direction, and as tangent the
// first vector of Duff's basis about the triangle's reference normal (its first corner's,
// made unit the same way), made perpendicular to this corner's normal (Gram-Schmidt), or
// Duff's own about this corner's normal where that leaves no direction (w = +1). The
// shading uses the normal alone, but the fragment stage interpolates tangent-space vectors
// made with these frames: the three corners of a triangle must turn together, or the
// interpolated vectors shrink and the triangle shades brighter. Duff's basis per vertex
// turns by up to 180 degrees across n.z = 0 (a bright band along a whole great circle of a
// sphere); one reference per triangle keeps its three tangents within the angle between its
// normals. The renderer uploads it per corner in float (render/mesh_upload.cpp flatMesh);
// referenceCorners evaluates it in double.
template <class T>
struct FlatCorner {
  Vec3<T> normal;
  Vec4<T> tangent;
};
template <class T>
FlatCorner<T> flatFrame(Vec3<T> vertexNormal, Vec3<T> referenceNormal) {
  FlatCorner<T> f;
  if (!safeNormalize<T>(vertexNormal, f.normal)) f.normal = Vec3<T>(0, 0, 1);
  Vec3<T> ref, b1, b2;
  if (!safeNormalize<T>(referenceNormal, ref)) ref = Vec3<T>(0, 0, 1);
  duffBasis<T>(ref, b1, b2);
  Vec3<T> t;
  if (!safeNormalize<T>(b1 - glm::dot(b1, f.normal) * f.normal, t)) {
    duffBasis<T>(f.normal, b1, b2);
    t = b1;
  }
  f.tangent = Vec4<T>(t, T(1));
  return f;
}

template <class T>
struct RobustCorner {
  Vec4<T> tangent;  // xyz unit, w = +-1
  Vec3<T> normal;   // the unit normal the frame is built around
  int flags = kFlagNone;
};

// The normal a corner's frame is built around, the first step of robustTangent and
// robustKilgardFrame: the vertex normal; else the face normal (face-normal); else none
// (unperturbed: the caller returns the identity frame). `w` is the triangle's handedness
// about it, `uvOk` whether its UV directions may be used. GLSL: robustNormal().
template <class T>
struct RobustNormal {
  Vec3<T> n{0};
  int flags = kFlagNone;  // the triangle's flags plus face-normal or unperturbed
  bool haveNormal = false;
  T w = T(1);
  bool uvOk = false;
};

template <class T>
RobustNormal<T> robustNormal(Vec3<T> nIn, const RobustTriangle<T>& tri) {
  RobustNormal<T> r;
  r.flags = tri.flags;
  if (safeNormalize<T>(nIn, r.n)) {
    r.haveNormal = true;
  } else if (!(tri.flags & kFlagAreaDegenerate) && safeNormalize<T>(tri.faceNormal, r.n)) {
    r.haveNormal = true;
    r.flags |= kFlagFaceNormal;
  } else {
    r.flags |= kFlagUnperturbed;
    return r;
  }
  r.w = glm::dot(r.n, glm::cross(tri.sdir, tri.tdir)) < T(0) ? T(-1) : T(1);
  r.uvOk = !(tri.flags & (kFlagUvDegenerate | kFlagAreaDegenerate));
  return r;
}

// GLSL: robustTangent(). `nIn` is the vertex normal as stored (any length).
template <class T>
RobustCorner<T> robustTangent(Vec3<T> nIn, const RobustTriangle<T>& tri) {
  RobustCorner<T> c;
  const RobustNormal<T> cnorm = robustNormal<T>(nIn, tri);
  c.flags = cnorm.flags;
  if (!cnorm.haveNormal) {
    c.tangent = Vec4<T>(1, 0, 0, 1);
    c.normal = Vec3<T>(0, 0, 1);
    return c;
  }
  const Vec3<T> n = cnorm.n;
  const T w = cnorm.w;
  c.normal = n;
  if (cnorm.uvOk) {
    Vec3<T> tp(0), bp(0);
    const T eps2 = T(kCollapseEps * kCollapseEps);
    if (tri.sOk) {
      tp = tri.sHat - n * glm::dot(n, tri.sHat);
      if (glm::dot(tp, tp) > eps2 && safeNormalize<T>(tp, tp)) {
        c.tangent = Vec4<T>(tp, w);
        return c;
      }
    }
    if (tri.tOk) {
      bp = tri.tHat - n * glm::dot(n, tri.tHat);
      if (glm::dot(bp, bp) > eps2 && safeNormalize<T>(bp, bp)) {
        c.flags |= kFlagFromBitangent;
        c.tangent = Vec4<T>(glm::cross(bp, n) * w, w);  // so that w * cross(N, T) = B
        return c;
      }
    }
  }
  Vec3<T> b1, b2;
  duffBasis<T>(n, b1, b2);
  c.flags |= kFlagBasisFromNormal;
  c.tangent = Vec4<T>(b1, T(1));
  return c;
}

// ------------------------------------------------------------ robust Kilgard frame
//
// The robust treatment of Kilgard's gradient frame (GLSL: robustKilgardFrame() in
// shaders/lib/tangent_frame.glsl), on the same RobustTriangle as the Lengyel frame: the
// same pre-scaled edge and texcoord differences, the same scale-relative UV and area
// tests, so gs and gs-kilgard flag the same triangles uv-degenerate / area-degenerate.
// Kilgard's C = -(t2 e1 - t1 e2) = -det dP/ds and D = s1 e2 - s2 e1 = det dP/dt, so his
// normalised gradients are Cn = -sign(det) sHat and Dn = sign(det) tHat, and his rows
// T = Dn x N, B = Cn x N (|T| = sin(dP/dt, N), |B| = sin(dP/ds, N): not unit where N
// leans, as published). Where every step is defined these are the naive rows (scaling by
// powers of two and by +-1 is exact). The fallback chain, flagged per corner:
//   vertex normal unusable                      -> face normal          face-normal
//   |B| <= kCollapseEps (dP/ds parallel to N)   -> B = w N x T          from-bitangent
//     (the frame is built from dP/dt alone, the same test as gs's Gram-Schmidt collapse)
//   |T| <= kCollapseEps (dP/dt parallel to N)   -> T = w B x N          from-tangent
//   no usable UV direction (UV or area degenerate, or both rows collapse)
//                                               -> (b1, N x b1, N), Duff et al.: the
//                                                  frame gs's basis-from-normal gives
//   no usable normal either                     -> identity rows        unperturbed
// with w = sign(dot(N, cross(dP/ds, dP/dt))) as in robustTangent, so that the rebuilt row
// keeps the triangle's handedness.
template <class T>
struct RobustKilgardCorner {
  FrameRows<T> rows;  // T, B (Kilgard's lengths where no fallback), N unit
  int flags = kFlagNone;
};

// GLSL: robustKilgardFrame(). `nIn` is the vertex normal as stored (any length).
template <class T>
RobustKilgardCorner<T> robustKilgardFrame(Vec3<T> nIn, const RobustTriangle<T>& tri) {
  RobustKilgardCorner<T> c;
  const RobustNormal<T> cnorm = robustNormal<T>(nIn, tri);
  c.flags = cnorm.flags;
  if (!cnorm.haveNormal) {
    c.rows = {Vec3<T>(1, 0, 0), Vec3<T>(0, 1, 0), Vec3<T>(0, 0, 1)};
    return c;
  }
  const Vec3<T> n = cnorm.n;
  const T w = cnorm.w;
  if (cnorm.uvOk) {
    const Vec3<T> cn = -tri.detSign * tri.sHat, dn = tri.detSign * tri.tHat;
    const Vec3<T> t = glm::cross(dn, n), b = glm::cross(cn, n);
    const T eps2 = T(kCollapseEps * kCollapseEps);
    const bool tOk = tri.tOk && glm::dot(t, t) > eps2;
    const bool bOk = tri.sOk && glm::dot(b, b) > eps2;
    if (tOk && bOk) {
      c.rows = {t, b, n};
      return c;
    }
    if (tOk) {
      c.flags |= kFlagFromBitangent;
      c.rows = {t, w * glm::cross(n, t), n};
      return c;
    }
    if (bOk) {
      c.flags |= kFlagFromTangent;
      c.rows = {w * glm::cross(b, n), b, n};
      return c;
    }
  }
  Vec3<T> b1, b2;
  duffBasis<T>(n, b1, b2);
  c.flags |= kFlagBasisFromNormal;
  c.rows = {b1, glm::cross(n, b1), n};
  return c;
}

// ------------------------------------------------------------ mesh-level helpers

// Corner c (0..2) of triangle tri, in double (the normal made unit). The view's
// preconditions are not checked here (tri < triangleCount()).
struct CornerD {
  glm::dvec3 p, n;
  glm::dvec2 uv;
};
CornerD cornerOf(const Mesh& mesh, std::size_t tri, int c);
CornerD cornerOf(const MeshView& view, std::size_t tri, int c);

// The `cpu` path: per triangle corner (3 per triangle, in index order), Lengyel's
// triangle frame orthonormalised against that corner's normal, computed in double and
// rounded once to float. With the robust formulation `normals` (if not null) receives
// the unit normal each corner's frame is built around (the face normal where the vertex
// normal was unusable) and `flags` the FrameFlag bits per corner.
std::vector<glm::vec4> cornerTangents(const Mesh& mesh, Formulation f = Formulation::kRobust, std::vector<glm::vec3>* normals = nullptr,
                                      std::vector<int>* flags = nullptr);
// One triangle of cornerTangents (robust): its three corners' tangents, normals and
// flags (normals, flags may be null). The fast generators' fallback (fast_tangents.h)
// calls the same function, so their uncertified triangles are the reference's by
// construction.
void robustTriangleCorners(const Mesh& mesh, std::size_t tri, glm::vec4* tangents, glm::vec3* normals, int* flags);
// The same on a view (unchecked: tri < triangleCount() of a view checkMeshView accepts).
void robustTriangleCorners(const MeshView& view, std::size_t tri, glm::vec4* tangents, glm::vec3* normals, int* flags);

// cornerTangents on the caller's own arrays, into the caller's buffers: the same code,
// so the same bits as cornerTangents(mesh, f, ...) on a Mesh holding the same floats.
//   view     checkMeshView's preconditions (positions, normals and texcoords all read);
//   out      exactly 3 * view.triangleCount() entries (corner c of triangle i at 3i + c);
//   f        kRobust (flags per corner, fallbacks) or kNaive (Lengyel as published: NaN
//            or Inf where det = 0 or N is parallel to dP/ds; flags all 0);
//   flags    empty, or 3 * triangleCount() entries: FrameFlag bits per corner;
//   normals  empty, or 3 * triangleCount() entries: the unit normal each corner's frame is
//            built around (the face normal where the vertex normal was unusable).
// Returns kInvalidInput, naming the first failed precondition, before writing anything:
//   "cornerTangents: mesh view: ..." (checkMeshView's message), "cornerTangents: out has
//   N tangents, not 3 * triangleCount = M", "cornerTangents: flags has N entries, not 0
//   or M (one per tangent)", the same for normals.
// Threads: single-threaded, no shared state; calls on different outputs may run at once.
// Memory: none beyond the outputs.
[[nodiscard]] Status cornerTangents(const MeshView& view, std::span<glm::vec4> out, Formulation f = Formulation::kRobust,
                                    std::span<int> flags = {}, std::span<glm::vec3> normals = {});

// The UV test of robustTriangle on its own (the same code, so the same decision):
// texcoord deltas pre-scaled, degenerate when |det| <= kDegenerateEps (|s1 t2| + |s2 t1|)
// or when their largest component is below FLT_MIN.
template <class T>
bool uvDegenerate(Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  Vec2<T> d1 = w1 - w0, d2 = w2 - w0;
  const bool uvOk = scaleToUnit<T, 2>(d1, d2);
  const T det = d1.x * d2.y - d2.x * d1.y;
  return !uvOk || std::abs(det) <= T(kDegenerateEps) * (std::abs(d1.x * d2.y) + std::abs(d2.x * d1.y));
}

// The `cpu-smooth` path: classic per-vertex Lengyel. dP/ds and dP/dt (with 1/det) are
// summed over the triangles sharing a vertex, then Gram-Schmidt and
// w = sign(dot(cross(N, tan1), tan2)), in double. Robust at the vertex level: where that
// is well defined the result is exactly Lengyel's; elsewhere a fallback, flagged per vertex
// (`flags`, FrameFlag bits), the same frames the per-corner robust path documents:
//   - UV-degenerate triangles (uvDegenerate, the robust per-corner test) add nothing
//     (their 1/det is infinite or meaningless); zero-area ones add their finite terms;
//   - vertex normal unusable (below FLT_MIN): the sum of the incident faces' cross(e1, e2)
//     stands in (face-normal); if that is zero too: T = (1, 0, 0), w = +1, normal
//     (0, 0, 1) (unperturbed);
//   - tan1 usable when |tan1|_1 > kDegenerateEps * sum |dP/ds|_1 (it did not cancel to
//     zero or nearly, relative to its terms) and sin(N, tan1) > kCollapseEps: Lengyel;
//   - else tan2 usable likewise (from-bitangent): B = normalize(tan2 - N (N.tan2)),
//     w as above where tan1 did not cancel, else +1, T = w B x N;
//   - else (every incident triangle UV-degenerate, no incident triangle, or both sums
//     cancelled or along N): T = the Duff et al. basis vector b1 around N, w = +1
//     (basis-from-normal, with uv-degenerate when every incident triangle was).
// Never a zero or non-finite tangent for finite input. `normals` (if not null) receives
// the unit normal each vertex's frame is built around (the face normal where the vertex
// normal was unusable), as cornerTangents does.
std::vector<glm::vec4> smoothVertexTangents(const Mesh& mesh, std::vector<int>* flags = nullptr, std::vector<glm::vec3>* normals = nullptr);
// smoothVertexTangents on the caller's own arrays, into the caller's buffers: the same
// code, so the same bits as on a Mesh holding the same floats.
//   view     checkMeshView's preconditions (positions, normals and texcoords all read);
//   out      exactly view.vertexCount entries (one per vertex, a vertex no triangle uses
//            gets the basis-from-normal frame);
//   flags    empty, or vertexCount entries: FrameFlag bits per vertex;
//   normals  empty, or vertexCount entries: the unit normal each frame is built around.
// Returns kInvalidInput, naming the first failed precondition, before writing anything:
//   "smoothVertexTangents: mesh view: ...", "smoothVertexTangents: out has N tangents,
//   not vertexCount = M", "... flags has N entries, not 0 or M (one per tangent)", the same
//   for normals.
// Threads: single-threaded, no shared state. Memory: 64 bytes per vertex of scratch (a
// std::vector; std::bad_alloc propagates).
[[nodiscard]] Status smoothVertexTangents(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags = {},
                                          std::span<glm::vec3> normals = {});
// The same for the listed vertices only (each at most once), written to out[v] and, if
// not null, flags[v] and normals[v]: the same sums in the same triangle order, so the
// results are bit-identical to smoothVertexTangents'. `slotScratch` has vertexCount()
// entries of scratch memory. The fast generator's fallback (fast_tangents.h) calls it.
void smoothVertexTangentsOf(const Mesh& mesh, const std::vector<std::uint32_t>& vertices, std::uint32_t* slotScratch, glm::vec4* out,
                            int* flags = nullptr, glm::vec3* normals = nullptr);
// The same on a view (unchecked: a view checkMeshView accepts, vertices below vertexCount).
void smoothVertexTangentsOf(const MeshView& view, const std::vector<std::uint32_t>& vertices, std::uint32_t* slotScratch, glm::vec4* out,
                            int* flags = nullptr, glm::vec3* normals = nullptr);

// 2-norm condition number of the UV Jacobian [[s1, s2], [t1, t2]] of a triangle
// (1 for an isotropic mapping, infinite for det = 0).
double uvJacobianCondition(const Mesh& mesh, std::size_t tri);

// Angle in degrees between Lengyel's tangent and Kilgard's T_i at every corner, and
// between the bitangents: how far the two conventions disagree on this mesh (robust
// formulation of both, so a fallback corner, where both take the same frame, adds 0).
// maxRowDifference is the largest |k - l| of the three rows as vectors: Kilgard's T_i =
// D x N and B_i = C x N are unit only where the UV gradient is perpendicular to the vertex
// normal, so on a smooth-shaded curved mesh the directions can agree exactly while the
// lengths do not, and the tangent-space vectors (hence the picture) differ. Equal frames
// need both: this is the measure the "expected equal" test of gs-kilgard:gs uses.
struct ConventionDifference {
  double maxTangentDeg = 0, meanTangentDeg = 0;
  double maxBitangentDeg = 0, meanBitangentDeg = 0;
  double maxRowDifference = 0;  // max over corners and rows of |kilgard row - lengyel row|
};
ConventionDifference kilgardVersusLengyel(const Mesh& mesh);

double angleDegrees(glm::dvec3 a, glm::dvec3 b);

}  // namespace gsb
