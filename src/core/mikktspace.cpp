// MikkTSpace tangents: see core/mikktspace.h (the manual: the seven steps).
//
// Layout, for speed (the results are those of the step-by-step description, bit for bit):
//  - welding hashes each vertex's 8 floats into an open-addressing table of 64-bit
//    entries (hash, vertex), probed in batches with the slots prefetched;
//  - the per-triangle quantities of step 2 and what step 5 needs per corner (the
//    projected unit dP/ds and the corner angle) come from one branch-free loop over
//    blocks of triangles in structure-of-arrays staging (core/simd_staging.h), which the
//    compiler vectorises (AVX-512 or AVX2 where the CPU has it), into one 16-byte record
//    per corner and dP/dt per triangle. A group's members all sit at one welded vertex,
//    whose normal they share (equal floats), so each corner's own normal is the group's;
//  - the vertex-to-corner lists are CSR arrays of corner ids, the neighbour of an edge is
//    stored as the neighbour's edge (so its corner at a vertex is known without a search);
//  - a group's sums are taken as its members join it (member order), dP/dt projected on
//    the group's normal there; a frame shared by a whole group is written to its corners
//    in corner order at the end.
#include <gsbump/core/mikktspace.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "core/simd_staging.h"

namespace gsb {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
constexpr std::uint8_t kOrient = 1;  // orientation-preserving (UV area > 0)
constexpr std::uint8_t kAny = 2;     // UV-degenerate: groups with any neighbour
constexpr std::uint8_t kDegen = 4;   // two corners welded to one vertex
constexpr int kBlock = 64;           // triangles per staging block

inline bool notZero(float x) { return std::fabs(x) > FLT_MIN; }
inline bool vNotZero(glm::vec3 v) { return notZero(v.x) || notZero(v.y) || notZero(v.z); }
[[gnu::always_inline]] inline glm::vec3 unitIfNotZero(glm::vec3 v) { return vNotZero(v) ? v * (1.0f / std::sqrt(glm::dot(v, v))) : v; }

// Bits of x with -0 made +0 (float == is bit equality on the rest, NaN aside).
inline std::uint64_t bitsOf(float x) { return std::bit_cast<std::uint32_t>(x + 0.0f); }

std::uint32_t hashVertex(const Mesh& m, std::size_t v) {
  const glm::vec3 p = m.positions[v], n = m.normals[v];
  const glm::vec2 t = m.texcoords[v];
  const std::uint64_t a = (bitsOf(p.x) | bitsOf(p.y) << 32) * 0x9e3779b97f4a7c15ull;
  const std::uint64_t b = (bitsOf(p.z) | bitsOf(n.x) << 32) * 0xc2b2ae3d27d4eb4full;
  const std::uint64_t c = (bitsOf(n.y) | bitsOf(n.z) << 32) * 0x165667b19e3779f9ull;
  const std::uint64_t d = (bitsOf(t.x) | bitsOf(t.y) << 32) * 0xff51afd7ed558ccdull;
  std::uint64_t h = a ^ std::rotl(b, 17) ^ std::rotl(c, 31) ^ std::rotl(d, 47);
  h ^= h >> 33;  // murmur3's finaliser: every input bit reaches the low bits
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return std::uint32_t(h);
}

bool sameVertex(const Mesh& m, std::size_t u, std::size_t v) {
  return m.positions[u] == m.positions[v] && m.normals[u] == m.normals[v] && m.texcoords[u] == m.texcoords[v];
}

bool hasNan(const Mesh& m, std::size_t v) {
  const glm::vec3 p = m.positions[v], n = m.normals[v];
  const glm::vec2 t = m.texcoords[v];
  return std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z) || std::isnan(n.x) || std::isnan(n.y) || std::isnan(n.z) ||
         std::isnan(t.x) || std::isnan(t.y);
}

// Step 1: per mesh vertex, its welded id (dense, in order of first appearance) or kNone
// when an attribute is NaN (never equal to anything). Returns the number of ids.
std::uint32_t weldVertices(const Mesh& m, MikkWorkspace& w) {
  const std::size_t n = m.vertexCount();
  w.weld.resize(n);
  std::size_t cap = 16;
  while (cap < 2 * n) cap *= 2;
  w.table.assign(cap, kEmpty);
  std::uint64_t* table = w.table.data();
  std::uint32_t ids = 0;
  constexpr std::size_t kBatch = 32;  // hashes ahead of the probes, their slots prefetched
  std::uint32_t hashes[kBatch];
  for (std::size_t v0 = 0; v0 < n; v0 += kBatch) {
    const std::size_t k = std::min(kBatch, n - v0);
    for (std::size_t i = 0; i < k; ++i) {
      hashes[i] = hashVertex(m, v0 + i);
      __builtin_prefetch(table + (hashes[i] & (cap - 1)));
    }
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t v = v0 + i;
      if (hasNan(m, v)) {
        w.weld[v] = kNone;
        continue;
      }
      const std::uint64_t h = hashes[i];
      std::size_t slot = h & (cap - 1);
      while (true) {
        const std::uint64_t e = table[slot];
        if (e == kEmpty) {
          table[slot] = h << 32 | v;
          w.weld[v] = ids++;
          break;
        }
        const std::uint32_t u = std::uint32_t(e);
        if (e >> 32 == h && sameVertex(m, u, v)) {
          w.weld[v] = w.weld[u];
          break;
        }
        slot = (slot + 1) & (cap - 1);
      }
    }
  }
  return ids;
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
  alignas(64) int flags[kBlock];  // kOrient | kAny
};

// The branch-free loop of steps 2 and 5 (per corner) over one block. Every expression
// is the scalar description's, in its order (the file is built without FMA contraction
// and without -ffast-math, so vector lanes round as scalar code does).
GSB_ALWAYS_INLINE void triangleKernel(MikkStage& __restrict s, int n, bool areaWeights) {
  for (int i = 0; i < n; ++i) {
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
    s.flags[i] = orient * kOrient + any * kAny;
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

template <bool kAvx2>
GSB_ALWAYS_INLINE void triangleDriver(const Mesh& m, MikkWorkspace& w, bool areaWeights, bool mags) {
  const std::size_t T = m.triangleCount();
  MikkStage s;
  for (std::size_t t0 = 0; t0 < T; t0 += kBlock) {
    const int n = int(std::min<std::size_t>(kBlock, T - t0));
    int from = 0, done = 0;
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) from = staging::gatherCornersAvx2<true>(m, t0, n, s);
#endif
    staging::gatherCorners<true>(m, t0, from, n, s);
    triangleKernel(s, n, areaWeights);
#if GSB_HAVE_AVX2_CLONE
    if constexpr (kAvx2) done = staging::emitCornersAvx2(s, n, w.rec.data() + 3 * t0, false);
#endif
    staging::emitCorners(s, done, n, w.rec.data() + 3 * t0);
    for (int i = 0; i < n; ++i) w.ot[t0 + std::size_t(i)] = glm::vec3(s.tx[i], s.ty[i], s.tz[i]);
    for (int i = 0; i < n; ++i) w.tflags[t0 + std::size_t(i)] = std::uint8_t(s.flags[i]);
    if (mags)
      for (int i = 0; i < n; ++i) w.mags[t0 + std::size_t(i)] = glm::vec2(s.magS[i], s.magT[i]);
  }
}

void trianglesPortable(const Mesh& m, MikkWorkspace& w, bool areaWeights, bool mags) { triangleDriver<false>(m, w, areaWeights, mags); }
#if GSB_HAVE_AVX2_CLONE
GSB_TARGET_AVX2 void trianglesAvx2(const Mesh& m, MikkWorkspace& w, bool areaWeights, bool mags) {
  triangleDriver<true>(m, w, areaWeights, mags);
}
GSB_TARGET_AVX512 void trianglesAvx512(const Mesh& m, MikkWorkspace& w, bool areaWeights, bool mags) {
  triangleDriver<true>(m, w, areaWeights, mags);
}
#endif

// Steps 2 and 5's per-corner part, with the best compilation the CPU has (all round alike).
void perTriangle(const Mesh& m, MikkWorkspace& w, bool areaWeights, bool mags) {
#if GSB_HAVE_AVX2_CLONE
  static const bool avx2 = __builtin_cpu_supports("avx2");
  static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  if (avx512) return trianglesAvx512(m, w, areaWeights, mags);
  if (avx2) return trianglesAvx2(m, w, areaWeights, mags);
#endif
  trianglesPortable(m, w, areaWeights, mags);
}

}  // namespace

float mikkAcos(float x) { return clampedAcos(x); }

std::size_t MikkWorkspace::bytes() const {
  std::size_t b = table.capacity() * sizeof(std::uint64_t) + tflags.capacity() + cflags.capacity();
  for (const auto* v : {&weld, &cornerId, &nb, &group, &vstart, &vtri, &gstart, &members, &stack})
    b += v->capacity() * sizeof(std::uint32_t);
  b += (rec.capacity() + gres.capacity()) * sizeof(glm::vec4) + gflag.capacity() + ot.capacity() * sizeof(glm::vec3) +
       mags.capacity() * sizeof(glm::vec2);
  b += (scratchS.capacity() + scratchT.capacity()) * sizeof(glm::vec3) + scratchA.capacity() * sizeof(float);
  return b;
}

MikkStats mikkTangents(const Mesh& m, std::span<glm::vec4> out, MikkWorkspace& w, std::span<std::uint8_t> flags,
                       std::span<MikkExtras> extras, std::span<std::uint32_t> weldOut, MikkFault fault) {
  MikkStats st;
  const std::size_t T = m.triangleCount(), C = 3 * T;
  const std::uint32_t* idx = m.indices.data();

  // Step 1: welded id per corner; corners of NaN vertices get ids of their own.
  std::uint32_t ids = weldVertices(m, w);
  w.cornerId.resize(C);
  for (std::size_t c = 0; c < C; ++c) {
    const std::uint32_t id = w.weld[idx[c]];
    w.cornerId[c] = id != kNone ? id : ids++;
  }
  st.weldedVertices = ids;
  const std::uint32_t* cid = w.cornerId.data();
  if (!weldOut.empty()) std::copy(cid, cid + C, weldOut.begin());

  // Step 2 and the per-corner records of step 5.
  w.tflags.resize(T);
  w.rec.resize(C);
  w.ot.resize(T);
  if (!extras.empty()) w.mags.resize(T);
  perTriangle(m, w, fault == MikkFault::kAreaWeights, !extras.empty());
  std::uint8_t* tf = w.tflags.data();
  const glm::vec4* rec = w.rec.data();
  const glm::vec3* ot = w.ot.data();
  // Degenerate: two corners at equal positions (==, so NaN never is), whatever their
  // normals and texcoords, as the reference decides it.
  for (std::size_t f = 0; f < T; ++f) {
    const glm::vec3 &a = m.positions[idx[3 * f]], &b = m.positions[idx[3 * f + 1]], &c = m.positions[idx[3 * f + 2]];
    if (a == b || a == c || b == c) {
      tf[f] |= kDegen;
      ++st.degenerateTriangles;
    }
  }

  // Vertex-to-corner lists (corner ids 3t + k) of the non-degenerate triangles, in order.
  w.vstart.assign(std::size_t(ids) + 1, 0);
  std::uint32_t* vsw = w.vstart.data();
  for (std::size_t f = 0; f < T; ++f)
    if (!(tf[f] & kDegen))
      for (int k = 0; k < 3; ++k) ++vsw[cid[3 * f + k] + 1];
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

  // Steps 4 and 5: groups, and each group's sums as its members join it (in member
  // order). members holds corner ids, contiguous per group; the stack holds corner ids at
  // the group's vertex. A group whose corners share one frame keeps it in gres (written to
  // its corners in corner order below); gres[g].w == 0 where the group wrote its corners
  // itself (the per-corner member sets, or extras).
  w.group.assign(C, kNone);
  std::uint32_t* grp = w.group.data();
  w.members.resize(C);
  w.gstart.clear();
  w.gres.clear();
  w.gflag.clear();
  std::uint32_t* mem = w.members.data();
  std::size_t memberCount = 0;
  w.cflags.resize(C);
  std::uint8_t* cf = w.cflags.data();
  const glm::vec2* mags = extras.empty() ? nullptr : w.mags.data();
  // The stack: an assigned corner pushes at most its two neighbours at the vertex, so it
  // never holds more than 2 + 2 (corners at the vertex).
  std::uint32_t valence = 0;
  for (std::size_t v = 0; v < ids; ++v) valence = std::max(valence, vs[v + 1] - vs[v]);
  w.stack.resize(2 * std::size_t(valence) + 2);
  std::uint32_t* const stack = w.stack.data();
  std::uint32_t* top = stack;
  // Pushes the corners at the same vertex across the edges arriving at and leaving cc
  // (in that order) that no group has yet: skipping an assigned corner here is what
  // popping it would do.
  const auto pushNeighbours = [&](std::uint32_t cc) {
    const std::uint32_t c = cc % 3, t3 = cc - c;
    const std::uint32_t r = nb[t3 + (c + 2) % 3], l = nb[cc];
    if (r != kNone && grp[r] == kNone) *top++ = r;
    if (l != kNone) {
      const std::uint32_t e = l % 3, at = l - e + (e == 2 ? 0 : e + 1);
      if (grp[at] == kNone) *top++ = at;
    }
  };
  for (std::size_t f = 0; f < T; ++f) {
    if (tf[f] & (kDegen | kAny)) continue;
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t start = std::uint32_t(3 * f) + i;
      if (grp[start] != kNone) continue;
      const std::uint32_t g = std::uint32_t(w.gstart.size());
      const bool orient = tf[f] & kOrient;
      const std::size_t first = memberCount;
      w.gstart.push_back(std::uint32_t(first));
      const glm::vec3 n = m.normals[idx[start]];  // the group's normal (its vertex's)
      const auto project = [n](glm::vec3 v) { return v - n * glm::dot(n, v); };
      bool screened = true;
      glm::vec3 sumS(0.0f), sumT(0.0f), s0(0.0f), b0(0.0f);
      float magS = 0.0f, magT = 0.0f, angles = 0.0f;
      // Joins cc to the group and adds its record (UV-degenerate triangles add nothing).
      const auto join = [&](std::uint32_t cc, std::uint32_t t) {
        grp[cc] = g;
        mem[memberCount++] = cc;
        if (tf[t] & kAny) return;
        const glm::vec3 sd(rec[cc]), bp = project(ot[t]);
        const float a = rec[cc].w;
        sumS += a * sd;
        if (mags) {
          sumT += a * unitIfNotZero(bp);
          magS += a * mags[t].x, magT += a * mags[t].y;
        }
        angles += a;
        if (cc == start) {
          s0 = sd, b0 = bp;
        } else if (screened) {
          // Within 89 degrees of the first member's directions: no two are antiparallel.
          const float db = glm::dot(bp, b0);
          screened = glm::dot(sd, s0) > 0.0175f && db > 0.0f && db * db > 0.0175f * 0.0175f * glm::dot(bp, bp) * glm::dot(b0, b0);
        }
      };
      join(start, std::uint32_t(f));
      pushNeighbours(start);
      while (top != stack) {
        const std::uint32_t cc = *--top;
        if (grp[cc] != kNone) continue;
        const std::uint32_t t = cc / 3;
        if ((tf[t] & kAny) && grp[3 * t] == kNone && grp[3 * t + 1] == kNone && grp[3 * t + 2] == kNone)
          tf[t] = std::uint8_t((tf[t] & ~kOrient) | (orient ? kOrient : 0));
        if (bool(tf[t] & kOrient) != orient && fault != MikkFault::kNoHandednessSplit) continue;
        join(cc, t);
        pushNeighbours(cc);
      }
      const float sgn = orient ? 1.0f : -1.0f;
      const std::uint32_t* gm = mem + first;
      const std::size_t k = memberCount - first;
      if (screened && !mags) {
        // Every corner's members are the whole group: one frame, shared.
        const bool none = !vNotZero(sumS);
        w.gres.push_back(glm::vec4(none ? glm::vec3(1.0f, 0.0f, 0.0f) : unitIfNotZero(sumS), sgn));
        w.gflag.push_back(none ? kMikkDefault : kMikkNone);
        continue;
      }
      w.gres.push_back(glm::vec4(0.0f));
      w.gflag.push_back(kMikkNone);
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
        continue;
      }
      ++st.pairwiseGroups;
      w.scratchS.resize(k);
      w.scratchT.resize(k);
      w.scratchA.resize(k);
      for (std::size_t q = 0; q < k; ++q) {
        const std::uint32_t cc = gm[q];
        w.scratchS[q] = glm::vec3(rec[cc]);
        w.scratchT[q] = unitIfNotZero(project(ot[cc / 3]));
        w.scratchA[q] = (tf[cc / 3] & kAny) ? 0.0f : rec[cc].w;
      }
      for (std::size_t q = 0; q < k; ++q) {
        const bool anyQ = tf[gm[q] / 3] & kAny;
        glm::vec3 sS(0.0f), sT(0.0f);
        float mS = 0.0f, mT = 0.0f, angleSum = 0.0f;
        for (std::size_t r = 0; r < k; ++r) {
          const bool in = r == q || anyQ || (tf[gm[r] / 3] & kAny) ||
                          (glm::dot(w.scratchS[q], w.scratchS[r]) > -1.0f && glm::dot(w.scratchT[q], w.scratchT[r]) > -1.0f);
          if (!in) continue;
          const float a = w.scratchA[r];
          sS += a * w.scratchS[r];
          sT += a * w.scratchT[r];
          if (mags) mS += a * mags[gm[r] / 3].x, mT += a * mags[gm[r] / 3].y;
          angleSum += a;
        }
        put(gm[q], sS, sT, mS, mT, angleSum);
      }
    }
  }
  const std::size_t G = w.gstart.size();
  w.gstart.push_back(std::uint32_t(memberCount));
  st.groups = G;
  const glm::vec4* gres = w.gres.data();

  // Step 7: the default where no group reached a corner; then step 6: degenerate
  // triangles inherit from the first non-degenerate corner at the vertex.
  for (std::size_t c = 0; c < C; ++c) {
    const std::uint32_t g = grp[c];
    if (g != kNone) {
      if (gres[g].w != 0.0f) out[c] = gres[g], cf[c] = w.gflag[g];
      continue;
    }
    out[c] = glm::vec4(1.0f, 0.0f, 0.0f, -1.0f);
    cf[c] = kMikkDefault;
    if (!extras.empty()) extras[c] = MikkExtras{};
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

std::vector<glm::vec4> mikkTangents(const Mesh& mesh, std::vector<std::uint8_t>* flags) {
  std::vector<glm::vec4> out(mesh.indices.size());
  MikkWorkspace w;
  if (flags) flags->assign(out.size(), 0);
  mikkTangents(mesh, out, w, flags ? std::span<std::uint8_t>(*flags) : std::span<std::uint8_t>{});
  return out;
}

}  // namespace gsb
