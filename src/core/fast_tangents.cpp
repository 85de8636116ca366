// Fast float32 Lengyel tangents: see core/fast_tangents.h (the manual) and
// docs/cpu-tangents.md (the certificates' margins and the agreement budget).
//
// Layout: each generator gathers a block of triangles into structure-of-arrays staging
// (one float array per corner and component), runs a branch-free loop over the block
// that the compiler vectorises (comparisons become masks, selects become blends, the
// square root is the IEEE instruction), and finally redoes the triangles (vertices)
// whose certificate failed with the reference's scalar double code.
#include "core/fast_tangents.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/tangent_frame.h"

#if defined(__GNUC__)
#define GSB_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define GSB_ALWAYS_INLINE inline
#endif

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define GSB_HAVE_AVX2_CLONE 1
#define GSB_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define GSB_HAVE_AVX2_CLONE 0
#endif

namespace gsb {
namespace {

constexpr int kBlock = 128;  // triangles per staging block (about 14 KiB of staging: stays in L1)

// Certificate constants (docs/cpu-tangents.md derives each margin).
constexpr float kRangeLow = 0x1p-40f;   // squared edge / texcoord-delta lengths
constexpr float kRangeHigh = 0x1p40f;
constexpr float kTiny = 0x1p-100f;      // |sdir|^2, |tdir|^2, |s1 t2| + |s2 t1| at least this
constexpr float kHuge = 0x1p100f;
constexpr float kAreaTest = 4.0f * float(kDegenerateEps * kDegenerateEps);  // (2 eps)^2
constexpr float kUvTest = 2.0f * float(kDegenerateEps);                     // 2 eps
constexpr float kAlpha2 = 0x1p16f;      // alpha <= 2^8
constexpr float kNormalLow = 0x1p-16f;  // |N|^2
constexpr float kNormalHigh = 0x1p16f;
constexpr float kCollapse2 = 0x1p-18f;  // sin(N, dP/ds) > 2^-9 (robust: 2^-10)
constexpr float kHanded2 = 0x1p-20f;    // |triple| > 2^-10 of its scale
constexpr float kVertexRel2 = 0x1p-28f; // per-vertex sum error <= 2^-14 of the sum
constexpr float kVertexCollapse2 = 0x1p-12f;  // per-vertex sin(N, sum dP/ds) > 2^-6
constexpr float kUnit = 0x1p-24f;       // u = 2^-24
constexpr float kBoundSlack = 1.0f + 0x1p-8f;

// 2^-floor(log2(q)/2) for a positive normal q: multiplying a vector whose squared length
// is q by it is exact and brings the squared length into [1, 4). Integer bit operations
// only (vectorise). Any other q gives some finite power of two (its lane is rejected).
GSB_ALWAYS_INLINE float pow2ScaleForSquared(float q) {
  const std::int32_t e = std::int32_t(std::bit_cast<std::uint32_t>(q) >> 23) - 127;
  const std::int32_t h = e >> 1;
  return std::bit_cast<float>(std::uint32_t(127 - h) << 23);
}

// 2^-floor(log2(m)) for a positive normal m: m times it lies in [1, 2).
GSB_ALWAYS_INLINE float pow2ScaleForMax(float m) {
  const std::int32_t e = std::int32_t(std::bit_cast<std::uint32_t>(m) >> 23) - 127;
  return std::bit_cast<float>(std::uint32_t(127 - e) << 23);
}

GSB_ALWAYS_INLINE int inRange(float x, float lo, float hi) { return int(x >= lo) & int(x <= hi); }

// ---------------------------------------------------------------- per-corner

struct CornerStage {
  alignas(64) float px[3][kBlock], py[3][kBlock], pz[3][kBlock];
  alignas(64) float u[3][kBlock], v[3][kBlock];
  alignas(64) float nx[3][kBlock], ny[3][kBlock], nz[3][kBlock];
  alignas(64) int ok[kBlock];
};

GSB_ALWAYS_INLINE void gatherCorners(const Mesh& mesh, std::size_t t0, int n, CornerStage& s) {
  const float* P = &mesh.positions[0].x;
  const float* N = &mesh.normals[0].x;
  const float* W = &mesh.texcoords[0].x;
  const std::uint32_t* I = mesh.indices.data() + 3 * t0;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = I[3 * i + c];
      s.px[c][i] = P[3 * k];
      s.py[c][i] = P[3 * k + 1];
      s.pz[c][i] = P[3 * k + 2];
      s.nx[c][i] = N[3 * k];
      s.ny[c][i] = N[3 * k + 1];
      s.nz[c][i] = N[3 * k + 2];
      s.u[c][i] = W[2 * k];
      s.v[c][i] = W[2 * k + 1];
    }
  }
}

// The branch-free loop: tangents of n triangles into out (12 floats per triangle), the
// certificate into s.ok. Operation order is the one docs/cpu-tangents.md counts.
GSB_ALWAYS_INLINE void cornerKernel(CornerStage& __restrict s, int n, float* __restrict out) {
  for (int i = 0; i < n; ++i) {
    const float e1x = s.px[1][i] - s.px[0][i], e1y = s.py[1][i] - s.py[0][i], e1z = s.pz[1][i] - s.pz[0][i];
    const float e2x = s.px[2][i] - s.px[0][i], e2y = s.py[2][i] - s.py[0][i], e2z = s.pz[2][i] - s.pz[0][i];
    const float s1 = s.u[1][i] - s.u[0][i], t1 = s.v[1][i] - s.v[0][i];
    const float s2 = s.u[2][i] - s.u[0][i], t2 = s.v[2][i] - s.v[0][i];
    const float ee1 = e1x * e1x + e1y * e1y + e1z * e1z;
    const float ee2 = e2x * e2x + e2y * e2y + e2z * e2z;
    const float dd1 = s1 * s1 + t1 * t1;
    const float dd2 = s2 * s2 + t2 * t2;
    // Face normal e1 x e2 (area test).
    const float fx = e1y * e2z - e1z * e2y, fy = e1z * e2x - e1x * e2z, fz = e1x * e2y - e1y * e2x;
    const float ff = fx * fx + fy * fy + fz * fz;
    // det and its scale.
    const float a = s1 * t2, b = s2 * t1;
    const float det = a - b;
    const float terms = std::fabs(a) + std::fabs(b);
    const float sgn = det < 0.0f ? -1.0f : 1.0f;
    // Lengyel's numerators times sign(det): along dP/ds and dP/dt.
    const float sx = (t2 * e1x - t1 * e2x) * sgn, sy = (t2 * e1y - t1 * e2y) * sgn, sz = (t2 * e1z - t1 * e2z) * sgn;
    const float tx = (s1 * e2x - s2 * e1x) * sgn, ty = (s1 * e2y - s2 * e1y) * sgn, tz = (s1 * e2z - s2 * e1z) * sgn;
    const float ss = sx * sx + sy * sy + sz * sz;
    const float tt = tx * tx + ty * ty + tz * tz;
    // Cancellation: alpha * |sdir| <= Ls (1-norms bound the 2-norms).
    const float l1 = std::fabs(e1x) + std::fabs(e1y) + std::fabs(e1z);
    const float l2 = std::fabs(e2x) + std::fabs(e2y) + std::fabs(e2z);
    const float ls = std::fabs(t2) * l1 + std::fabs(t1) * l2;
    const float lt = std::fabs(s1) * l2 + std::fabs(s2) * l1;
    int ok = inRange(ee1, kRangeLow, kRangeHigh) & inRange(ee2, kRangeLow, kRangeHigh) &
             inRange(dd1, kRangeLow, kRangeHigh) & inRange(dd2, kRangeLow, kRangeHigh);
    ok &= int(ff > kAreaTest * (ee1 * ee2));
    ok &= int(std::fabs(det) > kUvTest * terms) & int(terms >= kTiny);
    ok &= inRange(ss, kTiny, kHuge) & inRange(tt, kTiny, kHuge);
    ok &= int(ls * ls <= kAlpha2 * ss) & int(lt * lt <= kAlpha2 * tt);
    // Exact power-of-two scaling to |.|^2 in [1, 4).
    const float ks = pow2ScaleForSquared(ss), kt = pow2ScaleForSquared(tt);
    const float hx = sx * ks, hy = sy * ks, hz = sz * ks;
    const float gx = tx * kt, gy = ty * kt, gz = tz * kt;
    const float hh = hx * hx + hy * hy + hz * hz;
    const float gg = gx * gx + gy * gy + gz * gz;
    const float cx = hy * gz - hz * gy, cy = hz * gx - hx * gz, cz = hx * gy - hy * gx;
    float* o = out + 12 * i;
    for (int c = 0; c < 3; ++c) {
      const float nx = s.nx[c][i], ny = s.ny[c][i], nz = s.nz[c][i];
      const float nn = nx * nx + ny * ny + nz * nz;
      const float ns = nx * hx + ny * hy + nz * hz;
      // |N|^2 (sdir - N^ (N^.sdir)): Gram-Schmidt without normalising N first.
      const float px = hx * nn - nx * ns, py = hy * nn - ny * ns, pz = hz * nn - nz * ns;
      const float pp = px * px + py * py + pz * pz;
      const float h = nx * cx + ny * cy + nz * cz;
      ok &= inRange(nn, kNormalLow, kNormalHigh);
      ok &= int(pp > kCollapse2 * (nn * nn) * hh);
      ok &= int(h * h > kHanded2 * nn * (hh * gg));
      const float inv = 1.0f / std::sqrt(pp);
      o[4 * c + 0] = px * inv;
      o[4 * c + 1] = py * inv;
      o[4 * c + 2] = pz * inv;
      o[4 * c + 3] = h < 0.0f ? -1.0f : 1.0f;
    }
    s.ok[i] = ok;
  }
}

// The reference's code for one triangle (cornerTangents, robust branch): bit-identical.
void cornerFallback(const Mesh& mesh, std::size_t tri, glm::vec4* out, int* flags) {
  const auto raw = [&](int c) { return mesh.indices[3 * tri + std::size_t(c)]; };
  const RobustTriangle<double> rt = robustTriangle<double>(
      glm::dvec3(mesh.positions[raw(0)]), glm::dvec3(mesh.positions[raw(1)]), glm::dvec3(mesh.positions[raw(2)]),
      glm::dvec2(mesh.texcoords[raw(0)]), glm::dvec2(mesh.texcoords[raw(1)]), glm::dvec2(mesh.texcoords[raw(2)]));
  for (int c = 0; c < 3; ++c) {
    const RobustCorner<double> rc = robustTangent<double>(glm::dvec3(mesh.normals[raw(c)]), rt);
    out[c] = glm::vec4(rc.tangent);
    if (flags) flags[c] = rc.flags;
  }
}

GSB_ALWAYS_INLINE FastTangentStats cornerDriver(const Mesh& mesh, glm::vec4* out, int* flags) {
  FastTangentStats st;
  CornerStage s;
  const std::size_t tris = mesh.triangleCount();
  for (std::size_t t0 = 0; t0 < tris; t0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, tris - t0));
    gatherCorners(mesh, t0, n, s);
    cornerKernel(s, n, &out[3 * t0].x);
    if (flags) std::memset(flags + 3 * t0, 0, sizeof(int) * 3 * std::size_t(n));
    for (int i = 0; i < n; ++i) {
      if (s.ok[i]) continue;
      ++st.fallbackCount;
      cornerFallback(mesh, t0 + std::size_t(i), out + 3 * (t0 + std::size_t(i)), flags ? flags + 3 * (t0 + std::size_t(i)) : nullptr);
    }
  }
  st.fastCount = tris - st.fallbackCount;
  return st;
}

FastTangentStats cornerPortable(const Mesh& mesh, glm::vec4* out, int* flags) { return cornerDriver(mesh, out, flags); }
#if GSB_HAVE_AVX2_CLONE
GSB_TARGET_AVX2 FastTangentStats cornerAvx2(const Mesh& mesh, glm::vec4* out, int* flags) { return cornerDriver(mesh, out, flags); }
#endif

// ---------------------------------------------------------------- per-vertex

struct VertexStage {
  alignas(64) float px[3][kBlock], py[3][kBlock], pz[3][kBlock];
  alignas(64) float u[3][kBlock], v[3][kBlock];
  alignas(64) float rec[kBlock][8];  // dP/ds (3), its error bound, dP/dt (3), its error bound
};

GSB_ALWAYS_INLINE void gatherTriangles(const Mesh& mesh, std::size_t t0, int n, VertexStage& s) {
  const float* P = &mesh.positions[0].x;
  const float* W = &mesh.texcoords[0].x;
  const std::uint32_t* I = mesh.indices.data() + 3 * t0;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = I[3 * i + c];
      s.px[c][i] = P[3 * k];
      s.py[c][i] = P[3 * k + 1];
      s.pz[c][i] = P[3 * k + 2];
      s.u[c][i] = W[2 * k];
      s.v[c][i] = W[2 * k + 1];
    }
  }
}

// Per triangle: Lengyel's dP/ds, dP/dt (with 1/det, as smoothVertexTangents) and a
// first-order bound on each one's float32 error (docs/cpu-tangents.md):
//   |dc| <= u |r| (3 Ls + (3 kappa + 4) |num|_1),  kappa = (|s1 t2| + |s2 t1|) / |det|.
// A triangle outside the fast range gets a NaN bound, which poisons its vertices' sums.
GSB_ALWAYS_INLINE void triangleKernel(VertexStage& __restrict s, int n) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < n; ++i) {
    const float e1x = s.px[1][i] - s.px[0][i], e1y = s.py[1][i] - s.py[0][i], e1z = s.pz[1][i] - s.pz[0][i];
    const float e2x = s.px[2][i] - s.px[0][i], e2y = s.py[2][i] - s.py[0][i], e2z = s.pz[2][i] - s.pz[0][i];
    const float s1 = s.u[1][i] - s.u[0][i], t1 = s.v[1][i] - s.v[0][i];
    const float s2 = s.u[2][i] - s.u[0][i], t2 = s.v[2][i] - s.v[0][i];
    const float ee1 = e1x * e1x + e1y * e1y + e1z * e1z;
    const float ee2 = e2x * e2x + e2y * e2y + e2z * e2z;
    const float dd1 = s1 * s1 + t1 * t1;
    const float dd2 = s2 * s2 + t2 * t2;
    const float a = s1 * t2, b = s2 * t1;
    const float det = a - b;
    const float terms = std::fabs(a) + std::fabs(b);
    const float r = 1.0f / det;
    const float ax = t2 * e1x - t1 * e2x, ay = t2 * e1y - t1 * e2y, az = t2 * e1z - t1 * e2z;
    const float bx = s1 * e2x - s2 * e1x, by = s1 * e2y - s2 * e1y, bz = s1 * e2z - s2 * e1z;
    const float aa = ax * ax + ay * ay + az * az;
    const float bb = bx * bx + by * by + bz * bz;
    const float l1 = std::fabs(e1x) + std::fabs(e1y) + std::fabs(e1z);
    const float l2 = std::fabs(e2x) + std::fabs(e2y) + std::fabs(e2z);
    const float ls = std::fabs(t2) * l1 + std::fabs(t1) * l2;
    const float lt = std::fabs(s1) * l2 + std::fabs(s2) * l1;
    const float na = std::fabs(ax) + std::fabs(ay) + std::fabs(az);
    const float nb = std::fabs(bx) + std::fabs(by) + std::fabs(bz);
    const float ar = std::fabs(r);
    const float kap = 3.0f * (terms * ar) + 4.0f;
    const int ok = inRange(ee1, kRangeLow, kRangeHigh) & inRange(ee2, kRangeLow, kRangeHigh) &
                   inRange(dd1, kRangeLow, kRangeHigh) & inRange(dd2, kRangeLow, kRangeHigh) & int(terms >= kTiny) &
                   int(aa >= kTiny) & int(bb >= kTiny);
    float* o = s.rec[i];
    o[0] = ax * r;
    o[1] = ay * r;
    o[2] = az * r;
    o[3] = ok ? ar * (3.0f * ls + kap * na) : nan;
    o[4] = bx * r;
    o[5] = by * r;
    o[6] = bz * r;
    o[7] = ok ? ar * (3.0f * lt + kap * nb) : nan;
  }
}

GSB_ALWAYS_INLINE void scatterTriangles(const Mesh& mesh, std::size_t t0, int n, const VertexStage& s, float* __restrict acc,
                                        std::uint32_t* __restrict count) {
  const std::uint32_t* I = mesh.indices.data() + 3 * t0;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = I[3 * i + c];
      float* a = acc + 8 * k;
      for (int j = 0; j < 8; ++j) a[j] += s.rec[i][j];
      ++count[k];
    }
  }
}

// Per vertex: Gram-Schmidt of the sums and the certificate; ok[v] = 0 where it fails.
GSB_ALWAYS_INLINE void vertexKernel(const float* __restrict acc, const std::uint32_t* __restrict count, const float* __restrict N,
                                    std::size_t v0, int n, float* __restrict out, int* __restrict okOut) {
  for (int i = 0; i < n; ++i) {
    const std::size_t v = v0 + std::size_t(i);
    const float* a = acc + 8 * v;
    const float nx = N[3 * v], ny = N[3 * v + 1], nz = N[3 * v + 2];
    const std::uint32_t m = count[v];
    const float m1 = std::max(std::fabs(a[0]), std::max(std::fabs(a[1]), std::fabs(a[2])));
    const float m2 = std::max(std::fabs(a[4]), std::max(std::fabs(a[5]), std::fabs(a[6])));
    const float k1 = pow2ScaleForMax(m1), k2 = pow2ScaleForMax(m2);
    const float hx = a[0] * k1, hy = a[1] * k1, hz = a[2] * k1, e1 = a[3] * k1;
    const float gx = a[4] * k2, gy = a[5] * k2, gz = a[6] * k2, e2 = a[7] * k2;
    const float q1 = hx * hx + hy * hy + hz * hz;
    const float q2 = gx * gx + gy * gy + gz * gz;
    // Summation error of m float32 terms: (m - 1) u sum|c|_1 <= (m - 1)/4 * u * bound.
    const float sum = (1.0f + 0.25f * (float(std::int32_t(m)) - 1.0f)) * (kUnit * kBoundSlack);
    const float d1 = e1 * sum, d2 = e2 * sum;
    const float nn = nx * nx + ny * ny + nz * nz;
    const float ns = nx * hx + ny * hy + nz * hz;
    const float px = hx * nn - nx * ns, py = hy * nn - ny * ns, pz = hz * nn - nz * ns;
    const float pp = px * px + py * py + pz * pz;
    const float cx = hy * gz - hz * gy, cy = hz * gx - hx * gz, cz = hx * gy - hy * gx;
    const float h = nx * cx + ny * cy + nz * cz;
    int ok = int(m >= 1u) & int(m < (1u << 30)) & inRange(m1, kTiny, kHuge) & inRange(m2, kTiny, kHuge) &
             inRange(nn, kNormalLow, kNormalHigh);
    ok &= int(d1 * d1 <= kVertexRel2 * q1) & int(d2 * d2 <= kVertexRel2 * q2);
    ok &= int(pp > kVertexCollapse2 * (nn * nn) * q1);
    ok &= int(h * h > kHanded2 * nn * (q1 * q2));
    const float inv = 1.0f / std::sqrt(pp);
    float* o = out + 4 * i;
    o[0] = px * inv;
    o[1] = py * inv;
    o[2] = pz * inv;
    o[3] = h < 0.0f ? -1.0f : 1.0f;
    okOut[i] = ok;
  }
}

GSB_ALWAYS_INLINE FastTangentStats vertexDriver(const Mesh& mesh, glm::vec4* out, float* acc, std::uint32_t* count,
                                                std::vector<std::uint32_t>& redo) {
  const std::size_t tris = mesh.triangleCount(), verts = mesh.vertexCount();
  std::memset(acc, 0, sizeof(float) * 8 * verts);
  std::memset(count, 0, sizeof(std::uint32_t) * verts);
  VertexStage s;
  for (std::size_t t0 = 0; t0 < tris; t0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, tris - t0));
    gatherTriangles(mesh, t0, n, s);
    triangleKernel(s, n);
    scatterTriangles(mesh, t0, n, s, acc, count);
  }
  alignas(64) int ok[kBlock];
  const float* N = &mesh.normals[0].x;
  for (std::size_t v0 = 0; v0 < verts; v0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, verts - v0));
    vertexKernel(acc, count, N, v0, n, &out[v0].x, ok);
    for (int i = 0; i < n; ++i)
      if (!ok[i]) redo.push_back(std::uint32_t(v0 + std::size_t(i)));
  }
  FastTangentStats st;
  st.fallbackCount = redo.size();
  st.fastCount = verts - redo.size();
  return st;
}

FastTangentStats vertexPortable(const Mesh& mesh, glm::vec4* out, float* acc, std::uint32_t* count, std::vector<std::uint32_t>& redo) {
  return vertexDriver(mesh, out, acc, count, redo);
}
#if GSB_HAVE_AVX2_CLONE
GSB_TARGET_AVX2 FastTangentStats vertexAvx2(const Mesh& mesh, glm::vec4* out, float* acc, std::uint32_t* count,
                                            std::vector<std::uint32_t>& redo) {
  return vertexDriver(mesh, out, acc, count, redo);
}
#endif

// The reference's code (smoothVertexTangents) for the vertices in `redo`: the same
// double sums in the same triangle order, so bit-identical to it.
void vertexFallback(const Mesh& mesh, const std::vector<std::uint32_t>& redo, glm::vec4* out, std::uint32_t* slotOf) {
  // slotOf (the count array, no longer needed) maps a vertex to 1 + its slot, or 0.
  std::memset(slotOf, 0, sizeof(std::uint32_t) * mesh.vertexCount());
  for (std::size_t i = 0; i < redo.size(); ++i) slotOf[redo[i]] = std::uint32_t(i + 1);
  std::vector<glm::dvec3> tan1(redo.size(), glm::dvec3(0)), tan2(redo.size(), glm::dvec3(0));
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const std::uint32_t* k = &mesh.indices[3 * tri];
    if (!slotOf[k[0]] && !slotOf[k[1]] && !slotOf[k[2]]) continue;
    const CornerD a = cornerOf(mesh, tri, 0), b = cornerOf(mesh, tri, 1), c = cornerOf(mesh, tri, 2);
    const TriangleDerivatives<double> d = lengyelTriangle<double>(a.p, b.p, c.p, a.uv, b.uv, c.uv);
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t slot = slotOf[k[j]];
      if (!slot) continue;
      tan1[slot - 1] += d.sdir;
      tan2[slot - 1] += d.tdir;
    }
  }
  for (std::size_t i = 0; i < redo.size(); ++i) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(mesh.normals[redo[i]]));
    out[redo[i]] = glm::vec4(lengyelTangent<double>(n, tan1[i], tan2[i]));
  }
}

bool useAvx2(FastIsa isa) {
#if GSB_HAVE_AVX2_CLONE
  static const bool has = __builtin_cpu_supports("avx2");
  return isa == FastIsa::kAuto && has;
#else
  (void)isa;
  return false;
#endif
}

}  // namespace

const char* fastTangentIsa() { return useAvx2(FastIsa::kAuto) ? "avx2" : "portable"; }

std::size_t fastCornerStagingBytes() { return sizeof(CornerStage); }

FastTangentStats fastCornerTangents(const Mesh& mesh, std::span<glm::vec4> out, std::span<int> flags, FastIsa isa) {
  if (mesh.indices.empty()) return {};
  int* f = flags.empty() ? nullptr : flags.data();
#if GSB_HAVE_AVX2_CLONE
  if (useAvx2(isa)) return cornerAvx2(mesh, out.data(), f);
#endif
  return cornerPortable(mesh, out.data(), f);
}

std::vector<glm::vec4> fastCornerTangents(const Mesh& mesh, std::vector<int>* flags, FastIsa isa) {
  std::vector<glm::vec4> out(mesh.indices.size());
  if (flags) flags->assign(mesh.indices.size(), kFlagNone);
  fastCornerTangents(mesh, out, flags ? std::span<int>(*flags) : std::span<int>(), isa);
  return out;
}

FastTangentStats fastVertexTangents(const Mesh& mesh, std::span<glm::vec4> out, FastVertexWorkspace& work, FastIsa isa) {
  const std::size_t verts = mesh.vertexCount();
  if (verts == 0) return {};
  work.acc.resize(8 * verts);
  work.count.resize(verts);
  std::vector<std::uint32_t> redo;
  FastTangentStats st;
#if GSB_HAVE_AVX2_CLONE
  if (useAvx2(isa))
    st = vertexAvx2(mesh, out.data(), work.acc.data(), work.count.data(), redo);
  else
#endif
    st = vertexPortable(mesh, out.data(), work.acc.data(), work.count.data(), redo);
  if (!redo.empty()) vertexFallback(mesh, redo, out.data(), work.count.data());
  return st;
}

std::vector<glm::vec4> fastVertexTangents(const Mesh& mesh, FastIsa isa) {
  std::vector<glm::vec4> out(mesh.vertexCount());
  FastVertexWorkspace work;
  fastVertexTangents(mesh, out, work, isa);
  return out;
}

// ---------------------------------------------------------------- agreement budgets (double)

double fastCornerTangentBound(const Mesh& mesh, std::size_t tri, int corner) {
  const CornerD a = cornerOf(mesh, tri, 0), b = cornerOf(mesh, tri, 1), c = cornerOf(mesh, tri, 2);
  const glm::dvec3 e1 = b.p - a.p, e2 = c.p - a.p;
  const double t1 = b.uv.y - a.uv.y, t2 = c.uv.y - a.uv.y;
  const glm::dvec3 sdir = t2 * e1 - t1 * e2;
  const double alpha = (std::abs(t2) * glm::length(e1) + std::abs(t1) * glm::length(e2)) / glm::length(sdir);
  const glm::dvec3 n = cornerOf(mesh, tri, corner).n;
  const glm::dvec3 sh = glm::normalize(sdir);
  const double sinGs = glm::length(sh - n * glm::dot(n, sh));
  return double(kUnit) * ((3.0 * alpha + 10.0) / sinGs + 7.0);
}

std::vector<double> fastVertexTangentBounds(const Mesh& mesh) {
  const std::size_t verts = mesh.vertexCount();
  std::vector<glm::dvec3> sum(verts, glm::dvec3(0));
  std::vector<double> err(verts, 0.0), abs1(verts, 0.0), m(verts, 0.0);
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const CornerD a = cornerOf(mesh, tri, 0), b = cornerOf(mesh, tri, 1), c = cornerOf(mesh, tri, 2);
    const glm::dvec3 e1 = b.p - a.p, e2 = c.p - a.p;
    const double s1 = b.uv.x - a.uv.x, t1 = b.uv.y - a.uv.y, s2 = c.uv.x - a.uv.x, t2 = c.uv.y - a.uv.y;
    const double det = s1 * t2 - s2 * t1;
    const double kappa = (std::abs(s1 * t2) + std::abs(s2 * t1)) / std::abs(det);
    const glm::dvec3 num = t2 * e1 - t1 * e2;
    const double ls = std::abs(t2) * glm::length(e1) + std::abs(t1) * glm::length(e2);
    const double e = (3.0 * ls + (3.0 * kappa + 4.0) * glm::length(num)) / std::abs(det);
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t v = mesh.indices[3 * tri + std::size_t(j)];
      sum[v] += num / det;
      err[v] += e;
      abs1[v] += glm::length(num) / std::abs(det);
      m[v] += 1.0;
    }
  }
  std::vector<double> bound(verts);
  for (std::size_t v = 0; v < verts; ++v) {
    const double len = glm::length(sum[v]);
    const double delta = (err[v] + (m[v] - 1.0) * abs1[v]) / len;  // in units of u
    const glm::dvec3 n = glm::normalize(glm::dvec3(mesh.normals[v]));
    const glm::dvec3 sh = sum[v] / len;
    const double sinGs = glm::length(sh - n * glm::dot(n, sh));
    bound[v] = double(kUnit) * ((delta + 10.0) / sinGs + 7.0);
  }
  return bound;
}

}  // namespace gsb
