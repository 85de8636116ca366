// Fast float32 Lengyel tangents: see core/fast_tangents.h (the manual) and
// docs/cpu-tangents.md (the certificates' margins and the agreement budget).
//
// Layout: each generator gathers a block of triangles into structure-of-arrays staging
// (one float array per corner and component), runs a branch-free loop over the block
// that the compiler vectorises (comparisons become masks, selects become blends, the
// square root is the IEEE instruction), and finally redoes the triangles (vertices)
// whose certificate failed with the reference's scalar double code.
#include <gsbump/core/fast_tangents.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>
#include <thread>

#include <gsbump/core/tangent_frame.h>
#include "core/simd_staging.h"
#include "core/view_checks.h"
#include "core/view_staging.h"

namespace gsb {
namespace {

constexpr int kBlock = 128;                                 // triangles per staging block (about 20 KiB of staging: stays in L1)
constexpr std::size_t kStreamBytes = std::size_t(8) << 20;  // outputs this large are written around the caches

// Certificate constants (docs/cpu-tangents.md derives each margin).
constexpr float kRangeLow = 0x1p-40f;  // squared edge / texcoord-delta lengths
constexpr float kRangeHigh = 0x1p40f;
constexpr float kTiny = 0x1p-100f;  // |sdir|^2, |tdir|^2, |s1 t2| + |s2 t1| at least this
constexpr float kHuge = 0x1p100f;
constexpr float kAreaTest = 4.0f * float(kDegenerateEps * kDegenerateEps);  // (2 eps)^2
constexpr float kUvTest = 2.0f * float(kDegenerateEps);                     // 2 eps
constexpr float kAlpha2 = 0x1p16f;                                          // alpha <= 2^8
constexpr float kNormalLow = 0x1p-16f;                                      // |N|^2
constexpr float kNormalHigh = 0x1p16f;
constexpr float kCollapse2 = 0x1p-18f;        // sin(N, dP/ds) > 2^-9 (robust: 2^-10)
constexpr float kHanded2 = 0x1p-20f;          // |triple| > 2^-10 of its scale
constexpr float kVertexRel2 = 0x1p-28f;       // per-vertex sum error <= 2^-14 of the sum
constexpr float kVertexCollapse2 = 0x1p-12f;  // per-vertex sin(N, sum dP/ds) > 2^-6
constexpr float kUnit = 0x1p-24f;             // u = 2^-24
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

// x where ok (0 or 1) is 1, else a quiet NaN; bit operations, so the loop stays
// branch-free for the vectoriser.
GSB_ALWAYS_INLINE float poisonUnless(int ok, float x) {
  const std::uint32_t mask = (std::uint32_t(ok) - 1u) & 0x7fc00000u;
  return std::bit_cast<float>(std::bit_cast<std::uint32_t>(x) | mask);
}

// ---------------------------------------------------------------- per-corner

struct CornerStage {
  alignas(64) float px[3][kBlock], py[3][kBlock], pz[3][kBlock];
  alignas(64) float u[3][kBlock], v[3][kBlock];
  alignas(64) float nx[3][kBlock], ny[3][kBlock], nz[3][kBlock];
  alignas(64) int ok[kBlock];
  alignas(64) float ox[3][kBlock], oy[3][kBlock], oz[3][kBlock], ow[3][kBlock];  // kernel output, per corner
};

// The branch-free loop: tangents of n triangles into out (12 floats per triangle), the
// certificate into s.ok. Operation order is the one docs/cpu-tangents.md counts.
GSB_ALWAYS_INLINE void cornerKernel(CornerStage& __restrict s, int n) {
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
    int ok = inRange(ee1, kRangeLow, kRangeHigh) & inRange(ee2, kRangeLow, kRangeHigh) & inRange(dd1, kRangeLow, kRangeHigh) &
             inRange(dd2, kRangeLow, kRangeHigh);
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
      s.ox[c][i] = px * inv;
      s.oy[c][i] = py * inv;
      s.oz[c][i] = pz * inv;
      s.ow[c][i] = h < 0.0f ? -1.0f : 1.0f;
    }
    s.ok[i] = ok;
  }
}

// The reference's code for one triangle (cornerTangents, robust branch): bit-identical.
void cornerFallback(const MeshView& view, std::size_t tri, glm::vec4* out, int* flags) {
  robustTriangleCorners(view, tri, out, nullptr, flags);
}

template <bool kAvx2>
GSB_ALWAYS_INLINE FastTangentStats cornerDriver(const MeshView& view, glm::vec4* out, int* flags, std::size_t begin, std::size_t end) {
  FastTangentStats st;
  CornerStage s;
  alignas(64) std::uint32_t scratch[3 * kBlock];  // the block's indices where the view's are not aligned 32-bit ones
  const staging::ViewArrays arrays(view);
  [[maybe_unused]] const bool stream = view.triangleCount() * 3 * sizeof(glm::vec4) >= kStreamBytes;
  for (std::size_t t0 = begin; t0 < end; t0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, end - t0));
    const std::uint32_t* I = staging::blockIndices(view, t0, n, scratch);
    int from = 0;
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) from = staging::gatherViewCornersAvx2<true>(arrays, I, n, s);
#endif
    staging::gatherViewCorners<true>(arrays, I, from, n, s);
    cornerKernel(s, n);
    int done = 0;
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) done = staging::emitCornersAvx2(s, n, out + 3 * t0, stream);
#endif
    staging::emitCorners(s, done, n, out + 3 * t0);
    if (flags) std::memset(flags + 3 * t0, 0, sizeof(int) * 3 * std::size_t(n));
    for (int i = 0; i < n; ++i) {
      if (s.ok[i]) continue;
      ++st.fallbackCount;
      cornerFallback(view, t0 + std::size_t(i), out + 3 * (t0 + std::size_t(i)), flags ? flags + 3 * (t0 + std::size_t(i)) : nullptr);
    }
  }
#if GSB_HAVE_AVX2_CLONE
  if constexpr (kAvx2)
    if (stream) _mm_sfence();
#endif
  st.fastCount = end - begin - st.fallbackCount;
  return st;
}

// Triangles [begin, end) of the view.
FastTangentStats cornerPortable(const MeshView& view, glm::vec4* out, int* flags, std::size_t begin, std::size_t end) {
  return cornerDriver<false>(view, out, flags, begin, end);
}
#if GSB_HAVE_AVX2_CLONE
GSB_TARGET_AVX2 FastTangentStats cornerAvx2(const MeshView& view, glm::vec4* out, int* flags, std::size_t begin, std::size_t end) {
  return cornerDriver<true>(view, out, flags, begin, end);
}
GSB_TARGET_AVX512 FastTangentStats cornerAvx512(const MeshView& view, glm::vec4* out, int* flags, std::size_t begin, std::size_t end) {
  return cornerDriver<true>(view, out, flags, begin, end);
}
#endif

FastTangentStats cornerRange(const MeshView& view, glm::vec4* out, int* flags, FastIsa use, std::size_t begin, std::size_t end) {
#if GSB_HAVE_AVX2_CLONE
  if (use == FastIsa::kAvx512) return cornerAvx512(view, out, flags, begin, end);
  if (use == FastIsa::kAvx2) return cornerAvx2(view, out, flags, begin, end);
#else
  (void)use;
#endif
  return cornerPortable(view, out, flags, begin, end);
}

// ---------------------------------------------------------------- per-vertex

struct VertexStage {
  alignas(64) float px[3][kBlock], py[3][kBlock], pz[3][kBlock];
  alignas(64) float u[3][kBlock], v[3][kBlock];
  alignas(64) float rec[8][kBlock];  // per triangle: dP/ds (3), its error bound, dP/dt (3), its error bound
  alignas(64) float recAos[kBlock][8];
};

#if GSB_HAVE_AVX2_CLONE

// rec (8 rows of kBlock) -> recAos (kBlock records of 8), 8 triangles at a time.
GSB_TARGET_AVX2 int recordsToAosAvx2(VertexStage& s, int n) {
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    __m256 r[8];
    for (int j = 0; j < 8; ++j) r[j] = _mm256_load_ps(&s.rec[j][i]);
    staging::transpose8(r);
    for (int j = 0; j < 8; ++j) _mm256_store_ps(s.recAos[i + j], r[j]);
  }
  return i;
}
#endif

GSB_SCALAR_LOOP void recordsToAos(VertexStage& s, int from, int n) {
  for (int i = from; i < n; ++i)
    for (int j = 0; j < 8; ++j) s.recAos[i][j] = s.rec[j][i];
}

// Per triangle: Lengyel's dP/ds, dP/dt (with 1/det, as smoothVertexTangents) and a
// first-order bound on each one's float32 error (docs/cpu-tangents.md):
//   |dc| <= u |r| (3 Ls + (3 kappa + 4) |num|_1),  kappa = (|s1 t2| + |s2 t1|) / |det|.
// A triangle outside the fast range gets a NaN bound, which poisons its vertices' sums;
// so does one that may be UV-degenerate (|det| <= 2 eps (|s1 t2| + |s2 t1|), twice the
// robust test), which the reference leaves out of its sums.
GSB_ALWAYS_INLINE void triangleKernel(VertexStage& __restrict s, int n) {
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
    const int ok = inRange(ee1, kRangeLow, kRangeHigh) & inRange(ee2, kRangeLow, kRangeHigh) & inRange(dd1, kRangeLow, kRangeHigh) &
                   inRange(dd2, kRangeLow, kRangeHigh) & int(terms >= kTiny) & int(aa >= kTiny) & int(bb >= kTiny) &
                   int(std::fabs(det) > kUvTest * terms);
    s.rec[0][i] = ax * r;
    s.rec[1][i] = ay * r;
    s.rec[2][i] = az * r;
    s.rec[3][i] = poisonUnless(ok, ar * (3.0f * ls + kap * na));
    s.rec[4][i] = bx * r;
    s.rec[5][i] = by * r;
    s.rec[6][i] = bz * r;
    s.rec[7][i] = poisonUnless(ok, ar * (3.0f * lt + kap * nb));
  }
}

// acc[v] += record of each triangle at v, in triangle and corner order (the order of the
// reference's sums). Scalar: the portable compilation, and the reference the vector
// version is tested against (GCC does not vectorise this loop: 8 scalar adds and stores).
// I: the block's indices (staging::blockIndices).
GSB_SCALAR_LOOP void scatterTriangles(const std::uint32_t* I, int n, const VertexStage& s, float* __restrict acc,
                                      std::uint32_t* __restrict count) {
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = I[3 * i + c];
      float* a = acc + 8 * k;
      for (int j = 0; j < 8; ++j) a[j] += s.recAos[i][j];
      ++count[k];
    }
  }
}

#if GSB_HAVE_AVX2_CLONE
// The same sums with one 256-bit add per corner: each lane is the same IEEE float
// addition in the same order, so the sums are bit-identical to scatterTriangles'.
GSB_TARGET_AVX2 void scatterTrianglesAvx2(const std::uint32_t* I, int n, const VertexStage& s, float* __restrict acc,
                                          std::uint32_t* __restrict count) {
  for (int i = 0; i < n; ++i) {
    const __m256 r = _mm256_load_ps(s.recAos[i]);
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = I[3 * i + c];
      float* a = acc + 8 * k;
      _mm256_storeu_ps(a, _mm256_add_ps(_mm256_loadu_ps(a), r));
      ++count[k];
    }
  }
}
#endif

struct SumStage {
  alignas(64) float a[8][kBlock];  // acc transposed: one row per component
  alignas(64) float nx[kBlock], ny[kBlock], nz[kBlock];
  alignas(64) float ox[kBlock], oy[kBlock], oz[kBlock], ow[kBlock];
  alignas(64) int ok[kBlock];
};

// N: the view's normals, ns bytes apart.
GSB_SCALAR_LOOP void stageSums(const float* acc, const unsigned char* N, std::size_t ns, std::size_t v0, int from, int n, SumStage& s) {
  for (int i = from; i < n; ++i) {
    const std::size_t v = v0 + std::size_t(i);
    for (int j = 0; j < 8; ++j) s.a[j][i] = acc[8 * v + std::size_t(j)];
    float q[3];
    std::memcpy(q, N + ns * v, sizeof q);
    s.nx[i] = q[0];
    s.ny[i] = q[1];
    s.nz[i] = q[2];
  }
}

GSB_SCALAR_LOOP void emitVertices(const SumStage& s, int from, int n, glm::vec4* out) {
  for (int i = from; i < n; ++i) out[i] = glm::vec4(s.ox[i], s.oy[i], s.oz[i], s.ow[i]);
}

#if GSB_HAVE_AVX2_CLONE
GSB_TARGET_AVX2 int stageSumsAvx2(const float* acc, const unsigned char* N, std::size_t ns, std::size_t v0, int n, SumStage& s) {
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    __m256 r[8];
    for (int j = 0; j < 8; ++j) r[j] = _mm256_loadu_ps(acc + 8 * (v0 + std::size_t(i + j)));
    staging::transpose8(r);
    for (int j = 0; j < 8; ++j) _mm256_store_ps(&s.a[j][i], r[j]);
    const float* np[8];
    for (int j = 0; j < 8; ++j) np[j] = reinterpret_cast<const float*>(N + ns * (v0 + std::size_t(i + j)));
    staging::transpose3(np, &s.nx[i], &s.ny[i], &s.nz[i]);
  }
  return i;
}

GSB_TARGET_AVX2 int emitVerticesAvx2(const SumStage& s, int n, glm::vec4* out) {
  float* o = &out[0].x;
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 x = _mm256_load_ps(&s.ox[i]), y = _mm256_load_ps(&s.oy[i]);
    const __m256 z = _mm256_load_ps(&s.oz[i]), w = _mm256_load_ps(&s.ow[i]);
    const __m256 t0 = _mm256_unpacklo_ps(x, y), t1 = _mm256_unpackhi_ps(x, y);
    const __m256 t2 = _mm256_unpacklo_ps(z, w), t3 = _mm256_unpackhi_ps(z, w);
    const __m256 q0 = _mm256_shuffle_ps(t0, t2, 0x44), q1 = _mm256_shuffle_ps(t0, t2, 0xEE);
    const __m256 q2 = _mm256_shuffle_ps(t1, t3, 0x44), q3 = _mm256_shuffle_ps(t1, t3, 0xEE);
    float* d = o + 4 * i;
    _mm256_storeu_ps(d, _mm256_permute2f128_ps(q0, q1, 0x20));       // vertices i, i+1
    _mm256_storeu_ps(d + 8, _mm256_permute2f128_ps(q2, q3, 0x20));   // i+2, i+3
    _mm256_storeu_ps(d + 16, _mm256_permute2f128_ps(q0, q1, 0x31));  // i+4, i+5
    _mm256_storeu_ps(d + 24, _mm256_permute2f128_ps(q2, q3, 0x31));  // i+6, i+7
  }
  return i;
}
#endif

// Per vertex: Gram-Schmidt of the sums and the certificate; s.ok[i] = 0 where it fails.
GSB_ALWAYS_INLINE void vertexKernel(SumStage& __restrict s, const std::uint32_t* __restrict count, int n) {
  for (int i = 0; i < n; ++i) {
    const float nx = s.nx[i], ny = s.ny[i], nz = s.nz[i];
    const std::uint32_t m = count[i];
    const float a0 = s.a[0][i], a1 = s.a[1][i], a2 = s.a[2][i], a3 = s.a[3][i];
    const float a4 = s.a[4][i], a5 = s.a[5][i], a6 = s.a[6][i], a7 = s.a[7][i];
    const float m1 = std::max(std::fabs(a0), std::max(std::fabs(a1), std::fabs(a2)));
    const float m2 = std::max(std::fabs(a4), std::max(std::fabs(a5), std::fabs(a6)));
    const float k1 = pow2ScaleForMax(m1), k2 = pow2ScaleForMax(m2);
    const float hx = a0 * k1, hy = a1 * k1, hz = a2 * k1, e1 = a3 * k1;
    const float gx = a4 * k2, gy = a5 * k2, gz = a6 * k2, e2 = a7 * k2;
    const float q1 = hx * hx + hy * hy + hz * hz;
    const float q2 = gx * gx + gy * gy + gz * gz;
    // Summation error of m float32 terms: (m - 1) u sum|c|_1 <= (m - 1)/4 * u * bound.
    const float sum = (1.0f + 0.25f * (float(std::int32_t(m & 0x3fffffffu)) - 1.0f)) * (kUnit * kBoundSlack);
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
    s.ox[i] = px * inv;
    s.oy[i] = py * inv;
    s.oz[i] = pz * inv;
    s.ow[i] = h < 0.0f ? -1.0f : 1.0f;
    s.ok[i] = ok;
  }
}

template <bool kAvx2>
GSB_ALWAYS_INLINE FastTangentStats vertexDriver(const MeshView& view, glm::vec4* out, float* acc, std::uint32_t* count,
                                                std::vector<std::uint32_t>& redo) {
  // acc and count arrive zero (fastVertexTangents sees to it) and are left zero: each
  // block of sums is cleared as soon as it has been read, while it is in the cache, which
  // costs less than clearing the whole workspace in a pass of its own.
  const std::size_t tris = view.triangleCount(), verts = view.vertexCount;
  VertexStage s;
  alignas(64) std::uint32_t scratch[3 * kBlock];  // the block's indices where the view's are not aligned 32-bit ones
  const staging::ViewArrays arrays(view);
  for (std::size_t t0 = 0; t0 < tris; t0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, tris - t0));
    const std::uint32_t* I = staging::blockIndices(view, t0, n, scratch);
    int from = 0, done = 0;
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) from = staging::gatherViewCornersAvx2<false>(arrays, I, n, s);
#endif
    staging::gatherViewCorners<false>(arrays, I, from, n, s);
    triangleKernel(s, n);
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) done = recordsToAosAvx2(s, n);
#endif
    recordsToAos(s, done, n);
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) {
      scatterTrianglesAvx2(I, n, s, acc, count);
      continue;
    }
#endif
    scatterTriangles(I, n, s, acc, count);
  }
  SumStage q;
  const unsigned char* N = arrays.n;
  for (std::size_t v0 = 0; v0 < verts; v0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, verts - v0));
    int from = 0, done = 0;
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) from = stageSumsAvx2(acc, N, arrays.ns, v0, n, q);
#endif
    stageSums(acc, N, arrays.ns, v0, from, n, q);
    vertexKernel(q, count + v0, n);
    std::memset(acc + 8 * v0, 0, sizeof(float) * 8 * std::size_t(n));
    std::memset(count + v0, 0, sizeof(std::uint32_t) * std::size_t(n));
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) done = emitVerticesAvx2(q, n, out + v0);
#endif
    emitVertices(q, done, n, out + v0);
    for (int i = 0; i < n; ++i)
      if (!q.ok[i]) redo.push_back(std::uint32_t(v0 + std::size_t(i)));
  }
  FastTangentStats st;
  st.fallbackCount = redo.size();
  st.fastCount = verts - redo.size();
  return st;
}

FastTangentStats vertexPortable(const MeshView& view, glm::vec4* out, float* acc, std::uint32_t* count, std::vector<std::uint32_t>& redo) {
  return vertexDriver<false>(view, out, acc, count, redo);
}
#if GSB_HAVE_AVX2_CLONE
GSB_TARGET_AVX2 FastTangentStats vertexAvx2(const MeshView& view, glm::vec4* out, float* acc, std::uint32_t* count,
                                            std::vector<std::uint32_t>& redo) {
  return vertexDriver<true>(view, out, acc, count, redo);
}
GSB_TARGET_AVX512 FastTangentStats vertexAvx512(const MeshView& view, glm::vec4* out, float* acc, std::uint32_t* count,
                                                std::vector<std::uint32_t>& redo) {
  return vertexDriver<true>(view, out, acc, count, redo);
}
#endif

// The reference's code (smoothVertexTangentsOf) for the vertices in `redo`: the same
// double sums in the same triangle order and the same fallback chain, so bit-identical to
// smoothVertexTangents.
void vertexFallback(const MeshView& view, const std::vector<std::uint32_t>& redo, glm::vec4* out, std::uint32_t* slotOf) {
  // slotOf: the count array, no longer needed, as the reference's scratch.
  smoothVertexTangentsOf(view, redo, slotOf, out);
}

// Which compilation runs: the one asked for where the CPU has it, else the best one
// below it (kAuto: the best the CPU has).
FastIsa resolveIsa(FastIsa isa) {
#if GSB_HAVE_AVX2_CLONE
  static const bool avx2 = __builtin_cpu_supports("avx2");
  static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  if ((isa == FastIsa::kAuto || isa == FastIsa::kAvx512) && avx512) return FastIsa::kAvx512;
  if (isa != FastIsa::kPortable && avx2) return FastIsa::kAvx2;
#else
  (void)isa;
#endif
  return FastIsa::kPortable;
}

}  // namespace

const char* fastTangentIsa(FastIsa isa) {
  switch (resolveIsa(isa)) {
    case FastIsa::kAvx512: return "avx512";
    case FastIsa::kAvx2: return "avx2";
    default: return "portable";
  }
}

std::size_t fastCornerStagingBytes() { return sizeof(CornerStage); }
std::size_t fastVertexStagingBytes() { return sizeof(VertexStage) + sizeof(SumStage); }

namespace {

// The generators on a view whose preconditions hold (the Mesh overloads' and the checked
// entry points' one implementation).
FastTangentStats cornerAll(const MeshView& view, glm::vec4* out, int* flags, FastIsa isa) {
  if (view.triangleCount() == 0) return {};
  return cornerRange(view, out, flags, resolveIsa(isa), 0, view.triangleCount());
}

FastTangentStats cornerParallel(const MeshView& view, glm::vec4* out, int* flags, unsigned threads, FastIsa isa) {
  const std::size_t tris = view.triangleCount();
  if (tris == 0) return {};
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // Contiguous ranges of whole blocks, at least 64 blocks each (fewer threads below that).
  const std::size_t blocks = (tris + kBlock - 1) / kBlock;
  const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, blocks / 64));
  const FastIsa use = resolveIsa(isa);
  std::vector<FastTangentStats> st(parts);
  std::vector<std::thread> pool;
  pool.reserve(parts - 1);
  const auto range = [&](std::size_t k) {
    const std::size_t b = blocks * k / parts * kBlock, e = std::min(tris, blocks * (k + 1) / parts * kBlock);
    st[k] = cornerRange(view, out, flags, use, b, e);
  };
  std::size_t started = 1;
  try {
    for (; started < parts; ++started) pool.emplace_back(range, started);
  } catch (const std::system_error&) {
    // No thread to be had: the calling thread takes the ranges left over (a range's
    // results do not depend on the thread that computes it).
  }
  range(0);
  for (std::size_t k = started; k < parts; ++k) range(k);
  for (std::thread& t : pool) t.join();
  FastTangentStats sum;
  for (const FastTangentStats& s : st) sum.fastCount += s.fastCount, sum.fallbackCount += s.fallbackCount;
  return sum;
}

FastTangentStats vertexAll(const MeshView& view, glm::vec4* out, FastVertexWorkspace& work, FastIsa isa) {
  const std::size_t verts = view.vertexCount;
  if (verts == 0) return {};
  // 16 floats of slack so that the 32-byte records can start on a 64-byte boundary (a
  // record split across two cache lines forwards stores to the next load slowly).
  // Elements added by resize are zero, and so is everything a previous call left
  // (work.zero); only a workspace in any other state is cleared here.
  work.acc.resize(8 * verts + 16);
  work.count.resize(verts);
  if (!work.zero) {
    std::fill(work.acc.begin(), work.acc.end(), 0.0f);
    std::fill(work.count.begin(), work.count.end(), 0u);
  }
  work.zero = false;
  float* acc = work.acc.data();
  acc += (64 - reinterpret_cast<std::uintptr_t>(acc) % 64) % 64 / sizeof(float);
  std::vector<std::uint32_t> redo;
  FastTangentStats st;
#if GSB_HAVE_AVX2_CLONE
  const FastIsa use = resolveIsa(isa);
  if (use == FastIsa::kAvx512) st = vertexAvx512(view, out, acc, work.count.data(), redo);
  else if (use == FastIsa::kAvx2) st = vertexAvx2(view, out, acc, work.count.data(), redo);
  else
#else
  (void)isa;
#endif
    st = vertexPortable(view, out, acc, work.count.data(), redo);
  if (!redo.empty()) {
    vertexFallback(view, redo, out, work.count.data());
    std::fill(work.count.begin(), work.count.end(), 0u);  // the fallback's scratch
  }
  work.zero = true;
  return st;
}

}  // namespace

FastTangentStats fastCornerTangents(const Mesh& mesh, std::span<glm::vec4> out, std::span<int> flags, FastIsa isa) {
  return cornerAll(viewOf(mesh), out.data(), flags.empty() ? nullptr : flags.data(), isa);
}

FastTangentStats fastCornerTangentsParallel(const Mesh& mesh, std::span<glm::vec4> out, std::span<int> flags, unsigned threads,
                                            FastIsa isa) {
  return cornerParallel(viewOf(mesh), out.data(), flags.empty() ? nullptr : flags.data(), threads, isa);
}

std::vector<glm::vec4> fastCornerTangents(const Mesh& mesh, std::vector<int>* flags, FastIsa isa) {
  std::vector<glm::vec4> out(mesh.indices.size());
  if (flags) flags->assign(mesh.indices.size(), kFlagNone);
  fastCornerTangents(mesh, out, flags ? std::span<int>(*flags) : std::span<int>(), isa);
  return out;
}

FastTangentStats fastVertexTangents(const Mesh& mesh, std::span<glm::vec4> out, FastVertexWorkspace& work, FastIsa isa) {
  return vertexAll(viewOf(mesh), out.data(), work, isa);
}

std::vector<glm::vec4> fastVertexTangents(const Mesh& mesh, FastIsa isa) {
  std::vector<glm::vec4> out(mesh.vertexCount());
  FastVertexWorkspace work;
  fastVertexTangents(mesh, out, work, isa);
  return out;
}

Result<FastTangentStats> fastCornerTangents(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags, FastIsa isa) {
  if (Status s = checkGeneratorArgs("fastCornerTangents", view, TangentsPer::kCorner, out.size(), flags.size()); !s) return s;
  return cornerAll(view, out.data(), flags.empty() ? nullptr : flags.data(), isa);
}

Result<FastTangentStats> fastCornerTangentsParallel(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags, unsigned threads,
                                                    FastIsa isa) {
  if (Status s = checkGeneratorArgs("fastCornerTangentsParallel", view, TangentsPer::kCorner, out.size(), flags.size()); !s) return s;
  return cornerParallel(view, out.data(), flags.empty() ? nullptr : flags.data(), threads, isa);
}

Result<FastTangentStats> fastVertexTangents(const MeshView& view, std::span<glm::vec4> out, FastVertexWorkspace& work, FastIsa isa) {
  if (Status s = checkGeneratorArgs("fastVertexTangents", view, TangentsPer::kVertex, out.size(), 0); !s) return s;
  return vertexAll(view, out.data(), work, isa);
}

Result<FastTangentStats> fastVertexTangents(const MeshView& view, std::span<glm::vec4> out, FastIsa isa) {
  FastVertexWorkspace work;
  return fastVertexTangents(view, out, work, isa);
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
