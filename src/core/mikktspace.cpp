// MikkTSpace tangents: see core/mikktspace.h (the manual: the seven steps).
//
// Layout, for speed (the results are those of the step-by-step description, bit for bit):
//  - the input is read through a MeshView (core/mesh_view.h): every attribute read is a
//    memcpy at base + v * stride, which compiles to a plain load;
//  - welding hashes each vertex's 8 floats into an open-addressing table of 64-bit
//    entries (hash, vertex), the slot of the vertex a fixed distance ahead prefetched;
//  - the per-triangle quantities of step 2, the degenerate test (equal positions), the
//    welded id of each corner and what step 5 needs per corner (the projected unit dP/ds
//    and the corner angle) come from one branch-free loop over blocks of triangles in
//    structure-of-arrays staging, which the compiler vectorises (AVX-512 or AVX2 where the
//    CPU has it), into one 16-byte record per corner and dP/dt per triangle. A group's
//    members all sit at one welded vertex, whose normal they share (equal floats), so each
//    corner's own normal is the group's;
//  - the vertex-to-corner lists are CSR arrays of corner ids, the neighbour of an edge is
//    stored as the neighbour's edge (so its corner at a vertex is known without a search);
//  - the depth-first pass of step 4 uses the corner flags as its "assigned" marks (0xff
//    until a group takes the corner) and lists each group's members; step 5 then sums a
//    group's records in member order and writes its frame to its members. On one thread
//    that follows each group at once (its members in a buffer the size of the largest
//    vertex valence); on several, the depth-first pass lists every group first and the
//    groups are summed in ranges, one per thread. Either way each group's sums are the
//    same additions in the same order, so the output does not depend on the thread count;
//  - only triangles flagged degenerate or UV-degenerate can have corners without a group,
//    so steps 6 and 7 visit those alone.
#include <gsbump/core/mikktspace.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>

#include "core/mikktspace_fault.h"
#include "core/simd_staging.h"
#include "core/view_staging.h"

namespace gsb {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
constexpr std::uint8_t kOrient = 1;                  // orientation-preserving (UV area > 0)
constexpr std::uint8_t kAny = 2;                     // UV-degenerate: groups with any neighbour
constexpr std::uint8_t kDegen = 4;                   // two corners at one position
constexpr std::uint8_t kUnassigned = 0xff;           // corner flag before a group (or step 6 or 7) sets it
constexpr int kBlock = 64;                           // triangles per staging block
constexpr std::size_t kMinBlocksPerThread = 64;      // 4096 triangles: fewer threads below that
constexpr std::size_t kMinCornersPerThread = 12288;  // the same for the per-group sums

inline bool notZero(float x) { return std::fabs(x) > FLT_MIN; }
inline bool vNotZero(glm::vec3 v) { return notZero(v.x) || notZero(v.y) || notZero(v.z); }
[[gnu::always_inline]] inline glm::vec3 unitIfNotZero(glm::vec3 v) { return vNotZero(v) ? v * (1.0f / std::sqrt(glm::dot(v, v))) : v; }

// Bits of x with -0 made +0 (float == is bit equality on the rest, NaN aside).
inline std::uint64_t bitsOf(float x) { return std::bit_cast<std::uint32_t>(x + 0.0f); }

// The view's three arrays with their strides resolved, and the corners' vertices as 32-bit
// values: the fast generators' (core/view_staging.h).
using Arrays = staging::ViewArrays;
using staging::cornerIndices;

std::uint32_t hashVertex(const Arrays& a, std::size_t v) {
  const glm::vec3 p = a.position(v), n = a.normal(v);
  const glm::vec2 t = a.texcoord(v);
  const std::uint64_t x = (bitsOf(p.x) | bitsOf(p.y) << 32) * 0x9e3779b97f4a7c15ull;
  const std::uint64_t y = (bitsOf(p.z) | bitsOf(n.x) << 32) * 0xc2b2ae3d27d4eb4full;
  const std::uint64_t z = (bitsOf(n.y) | bitsOf(n.z) << 32) * 0x165667b19e3779f9ull;
  const std::uint64_t d = (bitsOf(t.x) | bitsOf(t.y) << 32) * 0xff51afd7ed558ccdull;
  std::uint64_t h = x ^ std::rotl(y, 17) ^ std::rotl(z, 31) ^ std::rotl(d, 47);
  h ^= h >> 33;  // murmur3's finaliser: every input bit reaches the low bits
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return std::uint32_t(h);
}

bool sameVertex(const Arrays& a, std::size_t u, std::size_t v) {
  return a.position(u) == a.position(v) && a.normal(u) == a.normal(v) && a.texcoord(u) == a.texcoord(v);
}

bool hasNan(const Arrays& a, std::size_t v) {
  const glm::vec3 p = a.position(v), n = a.normal(v);
  const glm::vec2 t = a.texcoord(v);
  return std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z) || std::isnan(n.x) || std::isnan(n.y) || std::isnan(n.z) ||
         std::isnan(t.x) || std::isnan(t.y);
}

// Step 1: per mesh vertex, its welded id (dense, in order of first appearance) or kNone
// when an attribute is NaN (never equal to anything). Returns the number of ids; *nans
// is set when some vertex had a NaN.
std::uint32_t weldVertices(const Arrays& a, std::size_t n, MikkWorkspace& w, bool* nans) {
  w.weld.resize(n);
  std::uint32_t* weld = w.weld.data();
  std::size_t cap = 16;
  while (cap < 2 * n) cap *= 2;
  w.table.assign(cap, kEmpty);
  std::uint64_t* table = w.table.data();
  std::uint32_t ids = 0;
  bool anyNan = false;
  // The hashes of the next kAhead vertices, their slots prefetched.
  constexpr std::size_t kAhead = 32;
  std::uint32_t ring[kAhead];
  for (std::size_t v = 0; v < std::min(kAhead, n); ++v) {
    ring[v] = hashVertex(a, v);
    __builtin_prefetch(table + (ring[v] & (cap - 1)));
  }
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint64_t h = ring[v % kAhead];
    if (v + kAhead < n) {
      const std::uint32_t g = hashVertex(a, v + kAhead);
      ring[v % kAhead] = g;
      __builtin_prefetch(table + (g & (cap - 1)));
    }
    if (hasNan(a, v)) {
      weld[v] = kNone;
      anyNan = true;
      continue;
    }
    std::size_t slot = h & (cap - 1);
    while (true) {
      const std::uint64_t e = table[slot];
      if (e == kEmpty) {
        table[slot] = h << 32 | v;
        weld[v] = ids++;
        break;
      }
      const std::uint32_t u = std::uint32_t(e);
      if (e >> 32 == h && sameVertex(a, u, v)) {
        weld[v] = weld[u];
        break;
      }
      slot = (slot + 1) & (cap - 1);
    }
  }
  *nans = anyNan;
  return ids;
}

// Runs f(k) for k in [0, parts) on parts threads (the calling thread takes k = 0).
template <class F>
void onThreads(std::size_t parts, const F& f) {
  if (parts <= 1) return f(std::size_t(0));
  std::vector<std::thread> pool;
  pool.reserve(parts - 1);
  for (std::size_t k = 1; k < parts; ++k) pool.emplace_back([&f, k] { f(k); });
  f(std::size_t(0));
  for (std::thread& t : pool) t.join();
}

// c ? a : b for c in {0, 1}, with bit operations (the vectoriser takes it as a blend).
GSB_ALWAYS_INLINE float pick(int c, float a, float b) {
  const std::uint32_t m = 0u - std::uint32_t(c);
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & m) | (std::bit_cast<std::uint32_t>(b) & ~m));
}

// Abramowitz and Stegun 4.4.46 on [0,1], reflected for negative x.
GSB_ALWAYS_INLINE float acosPoly(float x) {
  const float a = std::fabs(x);
  float p = -0.0012624911f;
  p = p * a + 0.0066700901f;
  p = p * a - 0.0170881256f;
  p = p * a + 0.0308918810f;
  p = p * a - 0.0501743046f;
  p = p * a + 0.0889789874f;
  p = p * a - 0.2145988016f;
  p = p * a + 1.5707963050f;
  const float r = std::sqrt(1.0f - a) * p;
  return pick(int(x < 0.0f), 3.14159265358979f - r, r);
}

GSB_ALWAYS_INLINE float clampedAcos(float x) { return acosPoly(pick(int(x > 1.0f), 1.0f, pick(int(x < -1.0f), -1.0f, x))); }

// Staging of one block of triangles: inputs per corner, outputs per triangle and corner.
struct MikkStage {
  alignas(64) float px[3][kBlock], py[3][kBlock], pz[3][kBlock];
  alignas(64) float nx[3][kBlock], ny[3][kBlock], nz[3][kBlock];
  alignas(64) float u[3][kBlock], v[3][kBlock];
  alignas(64) float ox[3][kBlock], oy[3][kBlock], oz[3][kBlock], ow[3][kBlock];  // per corner: unit s, angle
  alignas(64) float tx[kBlock], ty[kBlock], tz[kBlock];                          // per triangle: dP/dt (unit unless degenerate)
  alignas(64) float magS[kBlock], magT[kBlock];
  alignas(64) int flags[kBlock];  // kOrient | kAny | kDegen
  std::uint32_t ix[3 * kBlock];   // the block's corners' mesh vertices
};

// The branch-free loop of steps 2 and 5 (per corner) over one block. Every expression
// is the scalar description's, in its order (the file is built without FMA contraction
// and without -ffast-math, so vector lanes round as scalar code does).
GSB_ALWAYS_INLINE void triangleKernel(MikkStage& __restrict s, int n, bool areaWeights) {
  for (int i = 0; i < n; ++i) {
    // Degenerate: two corners at equal positions (==, so NaN never is), whatever their
    // normals and texcoords, as the reference decides it.
    const int d01 = int(s.px[0][i] == s.px[1][i]) & int(s.py[0][i] == s.py[1][i]) & int(s.pz[0][i] == s.pz[1][i]);
    const int d02 = int(s.px[0][i] == s.px[2][i]) & int(s.py[0][i] == s.py[2][i]) & int(s.pz[0][i] == s.pz[2][i]);
    const int d12 = int(s.px[1][i] == s.px[2][i]) & int(s.py[1][i] == s.py[2][i]) & int(s.pz[1][i] == s.pz[2][i]);
    const int degen = d01 | d02 | d12;
    const float e1x = s.px[1][i] - s.px[0][i], e1y = s.py[1][i] - s.py[0][i], e1z = s.pz[1][i] - s.pz[0][i];
    const float e2x = s.px[2][i] - s.px[0][i], e2y = s.py[2][i] - s.py[0][i], e2z = s.pz[2][i] - s.pz[0][i];
    const float s1 = s.u[1][i] - s.u[0][i], r1 = s.v[1][i] - s.v[0][i];
    const float s2 = s.u[2][i] - s.u[0][i], r2 = s.v[2][i] - s.v[0][i];
    const float area = s1 * r2 - r1 * s2;
    float osx = r2 * e1x - r1 * e2x, osy = r2 * e1y - r1 * e2y, osz = r2 * e1z - r1 * e2z;
    float otx = s1 * e2x - s2 * e1x, oty = s1 * e2y - s2 * e1y, otz = s1 * e2z - s2 * e1z;
    const int orient = int(area > 0.0f);
    const int areaOk = int(std::fabs(area) > FLT_MIN);
    const float absArea = std::fabs(area);
    const float lenS = std::sqrt(osx * osx + osy * osy + osz * osz), lenT = std::sqrt(otx * otx + oty * oty + otz * otz);
    const float sgn = pick(orient, 1.0f, -1.0f);
    const float qs = sgn / lenS, qt = sgn / lenT;
    const int scaleS = areaOk & int(std::fabs(lenS) > FLT_MIN), scaleT = areaOk & int(std::fabs(lenT) > FLT_MIN);
    osx = pick(scaleS, osx * qs, osx), osy = pick(scaleS, osy * qs, osy), osz = pick(scaleS, osz * qs, osz);
    otx = pick(scaleT, otx * qt, otx), oty = pick(scaleT, oty * qt, oty), otz = pick(scaleT, otz * qt, otz);
    // Divisions unconditional, results selected (a conditional division is control flow).
    const float divS = lenS / absArea, divT = lenT / absArea;
    const float mS = pick(areaOk, divS, 0.0f), mT = pick(areaOk, divT, 0.0f);
    const int any = 1 - (areaOk & int(std::fabs(mS) > FLT_MIN) & int(std::fabs(mT) > FLT_MIN));
    s.tx[i] = otx, s.ty[i] = oty, s.tz[i] = otz;
    s.magS[i] = mS;
    s.magT[i] = mT;
    s.flags[i] = orient * kOrient + any * kAny + degen * kDegen;
    // The fault's weight: the triangle's area, glm::length(glm::cross(e1, e2)).
    const float fx = e1y * e2z - e2y * e1z, fy = e1z * e2x - e2z * e1x, fz = e1x * e2y - e2x * e1y;
    const float faceLen = std::sqrt(fx * fx + fy * fy + fz * fz);
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      const int prev = c == 0 ? 2 : c - 1, next = c == 2 ? 0 : c + 1;
      const float nx = s.nx[c][i], ny = s.ny[c][i], nz = s.nz[c][i];
      // s = unitIfNotZero(project(os, n)), b = project(ot, n).
      const float ds = nx * osx + ny * osy + nz * osz;
      const float px = osx - nx * ds, py = osy - ny * ds, pz = osz - nz * ds;
      const int pNz = int(std::fabs(px) > FLT_MIN) | int(std::fabs(py) > FLT_MIN) | int(std::fabs(pz) > FLT_MIN);
      const float pq = 1.0f / std::sqrt(px * px + py * py + pz * pz);
      // The corner angle between the projected edges (cos 0 when an edge projects to zero).
      const float ax = s.px[prev][i] - s.px[c][i], ay = s.py[prev][i] - s.py[c][i], az = s.pz[prev][i] - s.pz[c][i];
      const float bx = s.px[next][i] - s.px[c][i], by = s.py[next][i] - s.py[c][i], bz = s.pz[next][i] - s.pz[c][i];
      const float da = nx * ax + ny * ay + nz * az, db = nx * bx + ny * by + nz * bz;
      const float v1x = ax - nx * da, v1y = ay - ny * da, v1z = az - nz * da;
      const float v2x = bx - nx * db, v2y = by - ny * db, v2z = bz - nz * db;
      // Each edge normalised where it is not zero, then their dot product, as the
      // reference rounds it: two edges that float32 makes parallel give cos 1 and angle 0
      // exactly (a zero-area corner adds nothing), where dot / (|v1| |v2|) may not.
      const int v1Nz = int(std::fabs(v1x) > FLT_MIN) | int(std::fabs(v1y) > FLT_MIN) | int(std::fabs(v1z) > FLT_MIN);
      const int v2Nz = int(std::fabs(v2x) > FLT_MIN) | int(std::fabs(v2y) > FLT_MIN) | int(std::fabs(v2z) > FLT_MIN);
      const float q1 = 1.0f / std::sqrt(v1x * v1x + v1y * v1y + v1z * v1z), q2 = 1.0f / std::sqrt(v2x * v2x + v2y * v2y + v2z * v2z);
      const float u1x = pick(v1Nz, v1x * q1, v1x), u1y = pick(v1Nz, v1y * q1, v1y), u1z = pick(v1Nz, v1z * q1, v1z);
      const float u2x = pick(v2Nz, v2x * q2, v2x), u2y = pick(v2Nz, v2y * q2, v2y), u2z = pick(v2Nz, v2z * q2, v2z);
      const float cosine = u1x * u2x + u1y * u2y + u1z * u2z;
      const float arc = clampedAcos(cosine);
      const float angle = pick(int(areaWeights), faceLen, arc);
      s.ox[c][i] = pick(pNz, px * pq, px);
      s.oy[c][i] = pick(pNz, py * pq, py);
      s.oz[c][i] = pick(pNz, pz * pq, pz);
      s.ow[c][i] = pick(any, 0.0f, angle);
    }
  }
}

// Triangles from..n-1 of the block (the corners' vertices in s.ix), scalar.
GSB_SCALAR_LOOP void gatherCorners(const Arrays& a, int from, int n, MikkStage& s) {
  for (int i = from; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = s.ix[3 * i + c];
      const glm::vec3 p = a.position(k), nn = a.normal(k);
      const glm::vec2 t = a.texcoord(k);
      s.px[c][i] = p.x, s.py[c][i] = p.y, s.pz[c][i] = p.z;
      s.nx[c][i] = nn.x, s.ny[c][i] = nn.y, s.nz[c][i] = nn.z;
      s.u[c][i] = t.x, s.v[c][i] = t.y;
    }
  }
}

#if GSB_HAVE_AVX2_CLONE
// The same staging (the same values: data movement only), 8 triangles at a time with the
// vector transposes of core/simd_staging.h on rows at base + stride * vertex; the tail of
// the block is left to the scalar loop. The empty asm statements between the transposes
// make the compiler compute the row pointers again for each (L1 hits) instead of keeping
// 24 of them live, which it could only do by spilling them to the stack.
GSB_TARGET_AVX2 int gatherCornersAvx2(const Arrays& a, int n, MikkStage& s) {
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t* idx = s.ix + 3 * i + c;
      const float* r[8];
      for (int j = 0; j < 8; ++j) r[j] = a.pos(idx[3 * j]);
      staging::transpose3(r, &s.px[c][i], &s.py[c][i], &s.pz[c][i]);
      asm volatile("" ::: "memory");
      for (int j = 0; j < 8; ++j) r[j] = a.nrm(idx[3 * j]);
      staging::transpose3(r, &s.nx[c][i], &s.ny[c][i], &s.nz[c][i]);
      asm volatile("" ::: "memory");
      for (int j = 0; j < 8; ++j) r[j] = a.tex(idx[3 * j]);
      staging::transpose2(r, &s.u[c][i], &s.v[c][i]);
    }
  }
  return i;
}
#endif

// What the per-triangle pass reads and writes.
struct TriangleJob {
  const MeshView* view;
  Arrays arrays;
  MikkWorkspace* w;
  const std::uint32_t* weld;  // per vertex welded id; nullptr when cornerId is already filled
  bool areaWeights, mags;
};

template <bool kAvx2>
GSB_ALWAYS_INLINE void triangleDriver(const TriangleJob& job, std::size_t tBegin, std::size_t tEnd) {
  MikkWorkspace& w = *job.w;
  MikkStage s;
  for (std::size_t t0 = tBegin; t0 < tEnd; t0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, tEnd - t0));
    cornerIndices(*job.view, 3 * t0, 3 * std::size_t(n), s.ix);
    if (job.weld) {
      std::uint32_t* cid = w.cornerId.data() + 3 * t0;
      for (int k = 0; k < 3 * n; ++k) cid[k] = job.weld[s.ix[k]];
    }
    int from = 0, done = 0;
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) from = gatherCornersAvx2(job.arrays, n, s);
#endif
    gatherCorners(job.arrays, from, n, s);
    triangleKernel(s, n, job.areaWeights);
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) done = staging::emitCornersAvx2(s, n, w.rec.data() + 3 * t0, false);
#endif
    staging::emitCorners(s, done, n, w.rec.data() + 3 * t0);
    for (int i = 0; i < n; ++i) w.ot[t0 + std::size_t(i)] = glm::vec3(s.tx[i], s.ty[i], s.tz[i]);
    for (int i = 0; i < n; ++i) w.tflags[t0 + std::size_t(i)] = std::uint8_t(s.flags[i]);
    if (job.mags)
      for (int i = 0; i < n; ++i) w.mags[t0 + std::size_t(i)] = glm::vec2(s.magS[i], s.magT[i]);
  }
}

void trianglesPortable(const TriangleJob& job, std::size_t b, std::size_t e) { triangleDriver<false>(job, b, e); }
#if GSB_HAVE_AVX2_CLONE
GSB_TARGET_AVX2 void trianglesAvx2(const TriangleJob& job, std::size_t b, std::size_t e) { triangleDriver<true>(job, b, e); }
GSB_TARGET_AVX512 void trianglesAvx512(const TriangleJob& job, std::size_t b, std::size_t e) { triangleDriver<true>(job, b, e); }
#endif

// Steps 2 and 5's per-corner part for triangles [b, e), with the best compilation the CPU
// has (all round alike).
void perTriangle(const TriangleJob& job, std::size_t b, std::size_t e) {
#if GSB_HAVE_AVX2_CLONE
  static const bool avx2 = __builtin_cpu_supports("avx2");
  static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  if (avx512) return trianglesAvx512(job, b, e);
  if (avx2) return trianglesAvx2(job, b, e);
#endif
  trianglesPortable(job, b, e);
}

// Four floats in one register (GCC and Clang vector extensions): +, -, * are lane-wise
// IEEE operations, so (x, y, z) in lanes 0..2 round exactly as glm's scalar code does.
typedef float F4 __attribute__((vector_size(16)));
typedef std::int32_t I4 __attribute__((vector_size(16)));

// 16 bytes from p (a vec4, or a vec3 and the 4 bytes after it: the arrays read this way
// have a spare element at the end). Lane 3 is never used where it is not the vec4's w.
GSB_ALWAYS_INLINE F4 load4(const void* p) {
  F4 v;
  std::memcpy(&v, p, 16);
  return v;
}
// glm::dot's order: (x * x' + y * y') + z * z'.
GSB_ALWAYS_INLINE float dot3(F4 a, F4 b) {
  const F4 p = a * b;
  return (p[0] + p[1]) + p[2];
}

// Step 5 for one group (its members gm[0..k), gm[0] its first corner, in member order):
// the sums, and the frame written to every member's out, flags and extras.
struct GroupSums {
  const Arrays* arrays;
  const MeshView* view;
  const std::uint8_t* tf;
  const glm::vec4* rec;
  const glm::vec3* ot;
  const glm::vec2* mags;  // nullptr without extras
  glm::vec4* out;
  std::uint8_t* cf;
  MikkExtras* extras;

  // Returns whether the group needed the per-corner member sets.
  GSB_ALWAYS_INLINE bool operator()(const std::uint32_t* gm, std::size_t k, MikkScratch& scratch) const {
    const std::uint32_t start = gm[0];
    const glm::vec3 n = arrays->normal(view->index(start));  // the group's normal (its vertex's)
    const bool orient = tf[start / 3] & kOrient;             // a UV-degenerate triangle never starts a group
    const float sgn = orient ? 1.0f : -1.0f;
    if (!mags) {
      // The sums of dP/ds and the screening (below) in vector lanes; the same operations
      // in the same order as the scalar code further down.
      const F4 n4 = {n.x, n.y, n.z, 0.0f};
      F4 sum = {0.0f, 0.0f, 0.0f, 0.0f}, s0 = sum, b0 = sum;
      float b0b0 = 0.0f;
      bool screened = true;
      for (std::size_t q = 0; q < k; ++q) {
        const std::uint32_t cc = gm[q], t = cc / 3;
        if (tf[t] & kAny) continue;
        const F4 sd = load4(&rec[cc]), o = load4(&ot[t]);  // sd[3]: the corner angle
        const F4 bp = o - n4 * dot3(n4, o);
        sum += sd[3] * sd;
        if (q == 0) {
          s0 = sd, b0 = bp, b0b0 = dot3(b0, b0);
        } else if (screened) {
          const float db = dot3(bp, b0);
          screened = dot3(sd, s0) > 0.0175f && db > 0.0f && db * db > 0.0175f * 0.0175f * dot3(bp, bp) * b0b0;
        }
      }
      if (screened) {
        // Every corner's members are the whole group: one frame, shared.
        const bool none = !(notZero(sum[0]) || notZero(sum[1]) || notZero(sum[2]));
        const F4 unit = none ? F4{1.0f, 0.0f, 0.0f, 0.0f} : sum * (1.0f / std::sqrt(dot3(sum, sum)));
        const I4 xyz = {-1, -1, -1, 0}, w = {0, 0, 0, std::bit_cast<std::int32_t>(sgn)};
        const F4 frame = F4((I4(unit) & xyz) | w);
        const std::uint8_t flag = none ? kMikkDefault : kMikkNone;
        for (std::size_t q = 0; q < k; ++q) std::memcpy(&out[gm[q]], &frame, 16), cf[gm[q]] = flag;
        return false;
      }
    }
    return general(gm, k, n, sgn, scratch);
  }

  // The rest: with extras, or where the screening failed.
  [[gnu::noinline]] bool general(const std::uint32_t* gm, std::size_t k, glm::vec3 n, float sgn, MikkScratch& scratch) const {
    const auto project = [n](glm::vec3 v) { return v - n * glm::dot(n, v); };
    bool screened = true;
    glm::vec3 sumS(0.0f), sumT(0.0f), s0(0.0f), b0(0.0f);
    float magS = 0.0f, magT = 0.0f, angles = 0.0f;
    for (std::size_t q = 0; q < k; ++q) {
      const std::uint32_t cc = gm[q], t = cc / 3;
      if (tf[t] & kAny) continue;  // UV-degenerate triangles add nothing
      const glm::vec3 sd(rec[cc]), bp = project(ot[t]);
      const float a = rec[cc].w;
      sumS += a * sd;
      if (mags) {
        sumT += a * unitIfNotZero(bp);
        magS += a * mags[t].x, magT += a * mags[t].y;
      }
      angles += a;
      if (q == 0) {
        s0 = sd, b0 = bp;
      } else if (screened) {
        // Within 89 degrees of the first member's directions: no two are antiparallel.
        const float db = glm::dot(bp, b0);
        screened = glm::dot(sd, s0) > 0.0175f && db > 0.0f && db * db > 0.0175f * 0.0175f * glm::dot(bp, bp) * glm::dot(b0, b0);
      }
    }
    // One corner's frame from its members' sums.
    const auto put = [&](std::uint32_t cc, glm::vec3 sS, glm::vec3 sT, float mS, float mT, float angleSum) {
      const bool none = !vNotZero(sS);
      out[cc] = glm::vec4(none ? glm::vec3(1.0f, 0.0f, 0.0f) : unitIfNotZero(sS), sgn);
      cf[cc] = none ? kMikkDefault : kMikkNone;
      if (mags) {
        if (angleSum > 0.0f) mS /= angleSum, mT /= angleSum;
        extras[cc] = MikkExtras{unitIfNotZero(sT), mS, mT};
      }
    };
    if (screened) {
      put(gm[0], sumS, sumT, magS, magT, angles);
      for (std::size_t q = 1; q < k; ++q) {
        out[gm[q]] = out[gm[0]];
        cf[gm[q]] = cf[gm[0]];
        extras[gm[q]] = extras[gm[0]];
      }
      return false;
    }
    scratch.s.resize(k);
    scratch.t.resize(k);
    scratch.a.resize(k);
    for (std::size_t q = 0; q < k; ++q) {
      const std::uint32_t cc = gm[q];
      scratch.s[q] = glm::vec3(rec[cc]);
      scratch.t[q] = unitIfNotZero(project(ot[cc / 3]));
      scratch.a[q] = (tf[cc / 3] & kAny) ? 0.0f : rec[cc].w;
    }
    for (std::size_t q = 0; q < k; ++q) {
      const bool anyQ = tf[gm[q] / 3] & kAny;
      glm::vec3 sS(0.0f), sT(0.0f);
      float mS = 0.0f, mT = 0.0f, angleSum = 0.0f;
      for (std::size_t r = 0; r < k; ++r) {
        const bool in = r == q || anyQ || (tf[gm[r] / 3] & kAny) ||
                        (glm::dot(scratch.s[q], scratch.s[r]) > -1.0f && glm::dot(scratch.t[q], scratch.t[r]) > -1.0f);
        if (!in) continue;
        const float a = scratch.a[r];
        sS += a * scratch.s[r];
        sT += a * scratch.t[r];
        if (mags) mS += a * mags[gm[r] / 3].x, mT += a * mags[gm[r] / 3].y;
        angleSum += a;
      }
      put(gm[q], sS, sT, mS, mT, angleSum);
    }
    return true;
  }
};

}  // namespace

float mikkAcos(float x) { return clampedAcos(x); }

std::size_t MikkWorkspace::bytes() const {
  std::size_t b = table.capacity() * sizeof(std::uint64_t) + tflags.capacity() + cflags.capacity();
  for (const auto* v : {&weld, &cornerId, &nb, &vstart, &vtri, &gstart, &members, &stack}) b += v->capacity() * sizeof(std::uint32_t);
  b += rec.capacity() * sizeof(glm::vec4) + ot.capacity() * sizeof(glm::vec3) + mags.capacity() * sizeof(glm::vec2);
  for (const MikkScratch& s : scratch) b += (s.s.capacity() + s.t.capacity()) * sizeof(glm::vec3) + s.a.capacity() * sizeof(float);
  return b;
}

namespace {

// The implementation, on a view whose preconditions hold.
MikkStats mikkImpl(const MeshView& view, std::span<glm::vec4> outSpan, MikkWorkspace& w, std::span<std::uint8_t> flags,
                   std::span<MikkExtras> extras, std::span<std::uint32_t> weldOut, MikkFault fault, unsigned threads) {
  MikkStats st;
  const std::size_t T = view.triangleCount(), C = 3 * T;
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const Arrays arrays(view);
  glm::vec4* const out = outSpan.data();

  // Step 1: welded id per corner; corners of NaN vertices get ids of their own, in corner
  // order (then serially here; otherwise the per-triangle pass looks the ids up).
  bool nans = false;
  std::uint32_t ids = weldVertices(arrays, view.vertexCount, w, &nans);
  w.cornerId.resize(C);
  if (nans) {
    std::uint32_t ix[3 * kBlock];
    for (std::size_t c0 = 0; c0 < C; c0 += 3 * kBlock) {
      const std::size_t n = std::min<std::size_t>(3 * kBlock, C - c0);
      cornerIndices(view, c0, n, ix);
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t id = w.weld[ix[k]];
        w.cornerId[c0 + k] = id != kNone ? id : ids++;
      }
    }
  }
  st.weldedVertices = ids;

  // Step 2, the degenerate test and the per-corner records of step 5, in ranges of whole
  // blocks (each block's results are its own triangles' whichever thread computes them).
  w.tflags.resize(T);
  w.rec.resize(C);
  w.ot.resize(T + 1);  // one spare: the group sums read each as 16 bytes
  if (!extras.empty()) w.mags.resize(T);
  {
    const TriangleJob job{&view, arrays, &w, nans ? nullptr : w.weld.data(), fault == MikkFault::kAreaWeights, !extras.empty()};
    const std::size_t blocks = (T + kBlock - 1) / kBlock;
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, blocks / kMinBlocksPerThread));
    onThreads(parts, [&](std::size_t k) {
      perTriangle(job, std::min(T, blocks * k / parts * kBlock), std::min(T, blocks * (k + 1) / parts * kBlock));
    });
  }
  const std::uint32_t* cid = w.cornerId.data();
  if (!weldOut.empty()) std::copy(cid, cid + C, weldOut.begin());
  std::uint8_t* tf = w.tflags.data();
  const glm::vec4* rec = w.rec.data();
  const glm::vec3* ot = w.ot.data();

  // Vertex-to-corner lists (corner ids 3t + k) of the non-degenerate triangles, in order.
  w.vstart.assign(std::size_t(ids) + 1, 0);
  std::uint32_t* vsw = w.vstart.data();
  for (std::size_t f = 0; f < T; ++f) {
    if (tf[f] & kDegen) {
      ++st.degenerateTriangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) ++vsw[cid[3 * f + k] + 1];
  }
  for (std::size_t v = 0; v < ids; ++v) vsw[v + 1] += vsw[v];
  w.vtri.resize(vsw[ids]);
  {
    w.stack.assign(w.vstart.begin(), w.vstart.end() - 1);  // fill cursors
    std::uint32_t* cur = w.stack.data();
    std::uint32_t* vtw = w.vtri.data();
    for (std::size_t f = 0; f < T; ++f)
      if (!(tf[f] & kDegen))
        for (std::uint32_t k = 0; k < 3; ++k) vtw[cur[cid[3 * f + k]]++] = std::uint32_t(3 * f) + k;
  }
  const std::uint32_t* vs = w.vstart.data();
  const std::uint32_t* vt = w.vtri.data();

  // Step 3: nb[3f + k] = the neighbour's edge (3t + e) across edge k (corner k to k + 1).
  // Edge e of t runs from corner e to e + 1, the other way, so t's corner at f's corner
  // k + 1 is e and at f's corner k is e + 1.
  w.nb.assign(C, kNone);
  std::uint32_t* nb = w.nb.data();
  for (std::size_t f = 0; f < T; ++f) {
    if (tf[f] & kDegen) continue;
    for (int k = 0; k < 3; ++k) {
      if (nb[3 * f + k] != kNone) continue;
      const std::uint32_t a = cid[3 * f + k], b = cid[3 * f + (k + 1) % 3];
      const std::uint32_t* end = vt + vs[a + 1];
      const std::uint32_t* p = vt + vs[a];
      while (p != end && *p <= 3 * f + 2) ++p;  // the triangles after f
      for (; p != end; ++p) {
        const std::uint32_t j = *p % 3, t3 = *p - j;
        const std::uint32_t e = t3 + (j + 2) % 3;  // t's edge arriving at a
        if (cid[e] == b && nb[e] == kNone) {
          nb[3 * f + k] = e;
          nb[e] = std::uint32_t(3 * f) + std::uint32_t(k);
          break;
        }
      }
    }
  }

  // Step 4: groups, depth first. cf[c] == kUnassigned until a group takes corner c (its
  // flag is written when the group's frame is); the stack holds corner ids at the group's
  // vertex. The members of a group are listed contiguously in member order: all groups'
  // in w.members (with w.gstart) when the sums are taken on several threads, else one
  // group's at a time, each summed (step 5) as soon as it is complete.
  w.cflags.resize(C);
  std::uint8_t* cf = w.cflags.data();
  if (C) std::memset(cf, kUnassigned, C);
  std::uint32_t valence = 0;
  for (std::size_t v = 0; v < ids; ++v) valence = std::max(valence, vs[v + 1] - vs[v]);
  const std::size_t sumParts = std::max<std::size_t>(1, std::min<std::size_t>(threads, vs[ids] / kMinCornersPerThread));
  const bool listAll = sumParts > 1;
  // A group's corners are all at one welded vertex: at most `valence` of them.
  w.members.resize(listAll ? std::size_t(vs[ids]) : std::size_t(valence));
  w.gstart.clear();
  w.scratch.resize(sumParts);
  std::uint32_t* const mem = w.members.data();
  // The stack: an assigned corner pushes at most its two neighbours at the vertex, so it
  // never holds more than 2 + 2 (corners at the vertex).
  w.stack.resize(2 * std::size_t(valence) + 2);
  std::uint32_t* const stack = w.stack.data();
  std::uint32_t* top = stack;
  const GroupSums sums{&arrays, &view, tf, rec, ot, extras.empty() ? nullptr : w.mags.data(), out, cf, extras.data()};
  // Pushes the corners at the same vertex across the edges arriving at and leaving cc
  // (in that order) that no group has yet: skipping an assigned corner here is what
  // popping it would do.
  const auto pushNeighbours = [&](std::uint32_t cc) {
    const std::uint32_t c = cc % 3, t3 = cc - c;
    const std::uint32_t r = nb[t3 + (c + 2) % 3], l = nb[cc];
    if (r != kNone && cf[r] == kUnassigned) *top++ = r;
    if (l != kNone) {
      const std::uint32_t e = l % 3, at = l - e + (e == 2 ? 0 : e + 1);
      if (cf[at] == kUnassigned) *top++ = at;
    }
  };
  std::size_t memberCount = 0, groups = 0;
  for (std::size_t f = 0; f < T; ++f) {
    if (tf[f] & (kDegen | kAny)) continue;
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t start = std::uint32_t(3 * f) + i;
      if (cf[start] != kUnassigned) continue;
      ++groups;
      const bool orient = tf[f] & kOrient;
      const std::size_t first = memberCount;
      if (listAll) w.gstart.push_back(std::uint32_t(first));
      cf[start] = kMikkNone;
      mem[memberCount++] = start;
      pushNeighbours(start);
      while (top != stack) {
        const std::uint32_t cc = *--top;
        if (cf[cc] != kUnassigned) continue;
        const std::uint32_t t = cc / 3;
        if ((tf[t] & kAny) && cf[3 * t] == kUnassigned && cf[3 * t + 1] == kUnassigned && cf[3 * t + 2] == kUnassigned)
          tf[t] = std::uint8_t((tf[t] & ~kOrient) | (orient ? kOrient : 0));
        if (bool(tf[t] & kOrient) != orient && fault != MikkFault::kNoHandednessSplit) continue;
        cf[cc] = kMikkNone;
        mem[memberCount++] = cc;
        pushNeighbours(cc);
      }
      if (!listAll) {
        st.pairwiseGroups += sums(mem, memberCount, w.scratch[0]);
        memberCount = 0;
      }
    }
  }
  st.groups = groups;
  if (listAll) {
    // Step 5 in ranges of groups of about equal member counts.
    w.gstart.push_back(std::uint32_t(memberCount));
    const std::uint32_t* gs = w.gstart.data();
    const std::size_t G = groups;
    std::vector<std::size_t> pairwise(sumParts, 0);
    onThreads(sumParts, [&](std::size_t k) {
      const auto bound = [&](std::size_t part) {
        const std::uint32_t target = std::uint32_t(memberCount * part / sumParts);
        return std::size_t(std::lower_bound(gs, gs + G, target) - gs);
      };
      const std::size_t gEnd = k + 1 == sumParts ? G : bound(k + 1);
      for (std::size_t g = bound(k); g < gEnd; ++g) pairwise[k] += sums(mem + gs[g], gs[g + 1] - gs[g], w.scratch[k]);
    });
    for (std::size_t p : pairwise) st.pairwiseGroups += p;
  }

  // Step 7: the default where no group reached a corner (only corners of degenerate and
  // UV-degenerate triangles can be without one); then step 6: degenerate triangles
  // inherit from the first non-degenerate corner at the vertex.
  for (std::size_t f = 0; f < T; ++f) {
    if (!(tf[f] & (kDegen | kAny))) continue;
    for (std::size_t c = 3 * f; c < 3 * f + 3; ++c) {
      if (cf[c] != kUnassigned) continue;
      out[c] = glm::vec4(1.0f, 0.0f, 0.0f, -1.0f);
      cf[c] = kMikkDefault;
      if (!extras.empty()) extras[c] = MikkExtras{};
    }
  }
  for (std::size_t f = 0; f < T; ++f) {
    if (!(tf[f] & kDegen)) continue;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t v = cid[3 * f + i];
      if (vs[v] == vs[v + 1]) continue;
      const std::uint32_t src = vt[vs[v]];
      out[3 * f + i] = out[src];
      cf[3 * f + i] = std::uint8_t(cf[src] | kMikkInherited);
      if (!extras.empty()) extras[3 * f + i] = extras[src];
    }
  }
  for (std::size_t c = 0; c < C; ++c) st.defaultCorners += (cf[c] & kMikkDefault) != 0;
  if (!flags.empty()) std::copy(cf, cf + C, flags.begin());
  return st;
}

Status sizeError(const char* what, std::size_t have, std::size_t corners) {
  return makeError(ErrorCode::kInvalidInput, std::string("mikkTangents: ") + what + " has " + std::to_string(have) + " entries, not " +
                                                 std::to_string(corners) + " (3 per triangle)");
}

}  // namespace

Result<MikkStats> mikkTangents(const MeshView& view, std::span<glm::vec4> out, MikkWorkspace& work, std::span<std::uint8_t> flags,
                               std::span<MikkExtras> extras, std::span<std::uint32_t> weld, unsigned threads) {
  if (Status s = checkMeshView(view); !s) return s;
  const std::size_t corners = 3 * view.triangleCount();
  if (out.size() != corners) return sizeError("out", out.size(), corners);
  if (!flags.empty() && flags.size() != corners) return sizeError("flags", flags.size(), corners);
  if (!extras.empty() && extras.size() != corners) return sizeError("extras", extras.size(), corners);
  if (!weld.empty() && weld.size() != corners) return sizeError("weld", weld.size(), corners);
  if (corners > kNone) return makeError(ErrorCode::kInvalidInput, "mikkTangents: " + std::to_string(corners) + " corners exceed 2^32 - 1");
  return mikkImpl(view, out, work, flags, extras, weld, MikkFault::kNone, threads);
}

MikkStats mikkTangents(const Mesh& mesh, std::span<glm::vec4> out, MikkWorkspace& work, std::span<std::uint8_t> flags,
                       std::span<MikkExtras> extras, std::span<std::uint32_t> weld, unsigned threads) {
  return mikkImpl(viewOf(mesh), out, work, flags, extras, weld, MikkFault::kNone, threads);
}

MikkStats mikkTangentsWithFault(const Mesh& mesh, std::span<glm::vec4> out, MikkWorkspace& work, std::span<std::uint8_t> flags,
                                std::span<MikkExtras> extras, std::span<std::uint32_t> weld, MikkFault fault, unsigned threads) {
  return mikkImpl(viewOf(mesh), out, work, flags, extras, weld, fault, threads);
}

std::vector<glm::vec4> mikkTangents(const Mesh& mesh, std::vector<std::uint8_t>* flags, unsigned threads) {
  std::vector<glm::vec4> out(mesh.indices.size());
  MikkWorkspace w;
  if (flags) flags->assign(out.size(), 0);
  mikkTangents(mesh, out, w, flags ? std::span<std::uint8_t>(*flags) : std::span<std::uint8_t>{}, {}, {}, threads);
  return out;
}

}  // namespace gsb
