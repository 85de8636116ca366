#include "core/mikktspace.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace gsb {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
constexpr std::uint8_t kOrient = 1;  // orientation-preserving (UV area > 0)
constexpr std::uint8_t kAny = 2;     // UV-degenerate: groups with any neighbour
constexpr std::uint8_t kDegen = 4;   // two corners welded to one vertex

inline bool notZero(float x) { return std::fabs(x) > FLT_MIN; }
inline bool vNotZero(glm::vec3 v) { return notZero(v.x) || notZero(v.y) || notZero(v.z); }
[[gnu::always_inline]] inline glm::vec3 unitIfNotZero(glm::vec3 v) { return vNotZero(v) ? v * (1.0f / std::sqrt(glm::dot(v, v))) : v; }
[[gnu::always_inline]] inline glm::vec3 project(glm::vec3 v, glm::vec3 n) { return v - n * glm::dot(n, v); }

std::uint32_t hashKey(const float* k) {
  std::uint32_t w[8];
  std::memcpy(w, k, sizeof w);
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (std::uint32_t x : w) h = (h ^ x) * 0xff51afd7ed558ccdull;
  h ^= h >> 33;  // murmur3's finaliser: every input bit reaches the low bits
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return std::uint32_t(h);
}

// Step 1: per mesh vertex, its welded id (dense, in order of first appearance) or kNone
// when an attribute is NaN (never equal to anything). Returns the number of ids.
std::uint32_t weldVertices(const Mesh& m, MikkWorkspace& w) {
  const std::size_t n = m.vertexCount();
  w.keys.resize(n * 8);
  w.weld.assign(n, kNone);
  std::size_t cap = 16;
  while (cap < 2 * n) cap *= 2;
  w.table.assign(cap, kNone);
  std::uint32_t ids = 0;
  for (std::size_t v = 0; v < n; ++v) {
    float* k = &w.keys[v * 8];
    const float src[8] = {m.positions[v].x, m.positions[v].y, m.positions[v].z, m.normals[v].x,
                          m.normals[v].y,   m.normals[v].z,   m.texcoords[v].x, m.texcoords[v].y};
    bool nan = false;
    for (int i = 0; i < 8; ++i) {
      k[i] = src[i] + 0.0f;  // -0 becomes +0: float == is bit equality from here on
      nan |= std::isnan(src[i]);
    }
    if (nan) continue;
    std::size_t slot = hashKey(k) & (cap - 1);
    while (true) {
      const std::uint32_t u = w.table[slot];
      if (u == kNone) {
        w.table[slot] = std::uint32_t(v);
        w.weld[v] = ids++;
        break;
      }
      if (std::memcmp(&w.keys[std::size_t(u) * 8], k, 8 * sizeof(float)) == 0) {
        w.weld[v] = w.weld[u];
        break;
      }
      slot = (slot + 1) & (cap - 1);
    }
  }
  return ids;
}

// Abramowitz and Stegun 4.4.46 on [0,1], reflected for negative x.
float acosPoly(float x) {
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
  return x < 0.0f ? 3.14159265358979f - r : r;
}

}  // namespace

float mikkAcos(float x) { return acosPoly(x > 1.0f ? 1.0f : (x < -1.0f ? -1.0f : x)); }

std::size_t MikkWorkspace::bytes() const {
  std::size_t b = keys.capacity() * sizeof(float) + tflags.capacity() + (os.capacity() + ot.capacity()) * sizeof(glm::vec3);
  for (const auto* v : {&table, &weld, &cornerId, &nb, &group, &vstart, &vtri, &gstart, &gvert, &members, &stack})
    b += v->capacity() * sizeof(std::uint32_t);
  b += cflags.capacity();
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

  // Step 2: per-triangle derivatives and flags.
  w.tflags.resize(T);
  w.os.resize(T);
  w.ot.resize(T);
  std::vector<glm::vec2> mags;
  if (!extras.empty()) mags.resize(T);
  for (std::size_t f = 0; f < T; ++f) {
    const std::uint32_t a = cid[3 * f], b = cid[3 * f + 1], c = cid[3 * f + 2];
    std::uint8_t fl = kAny;
    if (a == b || a == c || b == c) {
      fl |= kDegen;
      ++st.degenerateTriangles;
    }
    const glm::vec3 p0 = m.positions[idx[3 * f]], p1 = m.positions[idx[3 * f + 1]], p2 = m.positions[idx[3 * f + 2]];
    const glm::vec2 t0 = m.texcoords[idx[3 * f]], t1 = m.texcoords[idx[3 * f + 1]], t2 = m.texcoords[idx[3 * f + 2]];
    const float s1 = t1.x - t0.x, r1 = t1.y - t0.y, s2 = t2.x - t0.x, r2 = t2.y - t0.y;
    const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
    const float area = s1 * r2 - r1 * s2;
    glm::vec3 os = r2 * e1 - r1 * e2, ot = s2 * e1 * -1.0f + s1 * e2;
    if (area > 0.0f) fl |= kOrient;
    glm::vec2 mag(0.0f);
    if (notZero(area)) {
      const float absArea = std::fabs(area);
      const float lenS = std::sqrt(glm::dot(os, os)), lenT = std::sqrt(glm::dot(ot, ot));
      const float sgn = (fl & kOrient) ? 1.0f : -1.0f;
      if (notZero(lenS)) os *= sgn / lenS;
      if (notZero(lenT)) ot *= sgn / lenT;
      mag = glm::vec2(lenS / absArea, lenT / absArea);
      if (notZero(mag.x) && notZero(mag.y)) fl &= std::uint8_t(~kAny);
    }
    w.tflags[f] = fl;
    w.os[f] = os;
    w.ot[f] = ot;
    if (!mags.empty()) mags[f] = mag;
  }
  std::uint8_t* tf = w.tflags.data();

  // Vertex-to-triangle lists of the non-degenerate triangles, in triangle order.
  w.vstart.assign(std::size_t(ids) + 1, 0);
  for (std::size_t f = 0; f < T; ++f)
    if (!(tf[f] & kDegen))
      for (int k = 0; k < 3; ++k) ++w.vstart[cid[3 * f + k] + 1];
  for (std::size_t v = 0; v < ids; ++v) w.vstart[v + 1] += w.vstart[v];
  w.vtri.resize(w.vstart[ids]);
  {
    w.stack.assign(w.vstart.begin(), w.vstart.end() - 1);  // fill cursors
    for (std::size_t f = 0; f < T; ++f)
      if (!(tf[f] & kDegen))
        for (int k = 0; k < 3; ++k) w.vtri[w.stack[cid[3 * f + k]]++] = std::uint32_t(f);
  }
  const std::uint32_t* vs = w.vstart.data();
  const std::uint32_t* vt = w.vtri.data();
  const auto cornerOf = [&](std::uint32_t t, std::uint32_t v) -> int { return cid[3 * t] == v ? 0 : (cid[3 * t + 1] == v ? 1 : 2); };

  // Step 3: neighbours across edge k (corner k to corner k+1).
  w.nb.assign(C, kNone);
  std::uint32_t* nb = w.nb.data();
  for (std::size_t f = 0; f < T; ++f) {
    if (tf[f] & kDegen) continue;
    for (int k = 0; k < 3; ++k) {
      if (nb[3 * f + k] != kNone) continue;
      const std::uint32_t a = cid[3 * f + k], b = cid[3 * f + (k + 1) % 3];
      const std::uint32_t* lo = std::upper_bound(vt + vs[a], vt + vs[a + 1], std::uint32_t(f));
      for (const std::uint32_t* p = lo; p != vt + vs[a + 1]; ++p) {
        const std::uint32_t t = *p;
        const int j = cornerOf(t, a);
        const int e = (j + 2) % 3;  // t's edge arriving at a
        if (cid[3 * t + e] == b && nb[3 * t + e] == kNone) {
          nb[3 * f + k] = t;
          nb[3 * t + e] = std::uint32_t(f);
          break;
        }
      }
    }
  }

  // Step 4: groups. members holds corner indices (3*t + corner), contiguous per group.
  w.group.assign(C, kNone);
  std::uint32_t* grp = w.group.data();
  w.members.clear();
  w.gstart.clear();
  w.gvert.clear();
  w.stack.clear();
  for (std::size_t f = 0; f < T; ++f) {
    if (tf[f] & (kDegen | kAny)) continue;
    for (int i = 0; i < 3; ++i) {
      if (grp[3 * f + i] != kNone) continue;
      const std::uint32_t g = std::uint32_t(w.gstart.size()), v = cid[3 * f + i];
      const bool orient = tf[f] & kOrient;
      w.gstart.push_back(std::uint32_t(w.members.size()));
      w.gvert.push_back(v);
      grp[3 * f + i] = g;
      w.members.push_back(std::uint32_t(3 * f + i));
      const auto pushNeighbours = [&](std::size_t t, int c) {
        const std::uint32_t r = nb[3 * t + (c + 2) % 3], l = nb[3 * t + c];
        if (r != kNone) w.stack.push_back(r);
        if (l != kNone) w.stack.push_back(l);
      };
      pushNeighbours(f, i);
      while (!w.stack.empty()) {
        const std::uint32_t t = w.stack.back();
        w.stack.pop_back();
        const int c = cornerOf(t, v);
        if (grp[3 * t + c] != kNone) continue;
        if ((tf[t] & kAny) && grp[3 * t] == kNone && grp[3 * t + 1] == kNone && grp[3 * t + 2] == kNone)
          tf[t] = std::uint8_t((tf[t] & ~kOrient) | (orient ? kOrient : 0));
        if (bool(tf[t] & kOrient) != orient && fault != MikkFault::kNoHandednessSplit) continue;
        grp[3 * t + c] = g;
        w.members.push_back(std::uint32_t(3 * t + c));
        pushNeighbours(t, c);
      }
    }
  }
  const std::size_t G = w.gstart.size();
  w.gstart.push_back(std::uint32_t(w.members.size()));
  st.groups = G;

  // Defaults first (step 7); groups overwrite their corners.
  for (std::size_t c = 0; c < C; ++c) out[c] = glm::vec4(1.0f, 0.0f, 0.0f, -1.0f);
  w.cflags.assign(C, kMikkDefault);
  std::uint8_t* cf = w.cflags.data();
  if (!extras.empty()) std::fill(extras.begin(), extras.end(), MikkExtras{});

  // Step 5: per group, the projected unit directions and corner angles of its members.
  for (std::size_t g = 0; g < G; ++g) {
    const std::uint32_t* mem = w.members.data() + w.gstart[g];
    const std::size_t k = w.gstart[g + 1] - w.gstart[g];
    const glm::vec3 n = m.normals[idx[mem[0]]];
    w.scratchS.resize(k);
    w.scratchT.resize(k);
    w.scratchA.resize(k);
    bool screened = true;
    int first = -1;
    glm::vec3 sumS(0.0f), sumT(0.0f);
    float magS = 0.0f, magT = 0.0f, angles = 0.0f;
    for (std::size_t q = 0; q < k; ++q) {
      const std::uint32_t cc = mem[q], t = cc / 3, c = cc % 3;
      // b stays unnormalised unless needed (extras, or the per-corner member sets below).
      const glm::vec3 s = unitIfNotZero(project(w.os[t], n)), bp = project(w.ot[t], n);
      const glm::vec3 b = extras.empty() ? bp : unitIfNotZero(bp);
      w.scratchS[q] = s;
      w.scratchT[q] = bp;
      w.scratchA[q] = 0.0f;
      if (tf[t] & kAny) continue;
      const glm::vec3 p1 = m.positions[idx[cc]];
      const std::uint32_t prev = c == 0 ? 2 : c - 1, next = c == 2 ? 0 : c + 1;
      const glm::vec3 v1 = project(m.positions[idx[3 * t + prev]] - p1, n);
      const glm::vec3 v2 = project(m.positions[idx[3 * t + next]] - p1, n);
      // cos of the corner angle between the projected edges; a zero edge (not made unit by
      // the reference) gives cos 0.
      const float l12 = std::sqrt(glm::dot(v1, v1)) * std::sqrt(glm::dot(v2, v2));  // no overflow below 1e19
      const float cosine = vNotZero(v1) && vNotZero(v2) && l12 > 0.0f ? glm::dot(v1, v2) / l12 : 0.0f;
      const float a = fault == MikkFault::kAreaWeights ? glm::length(glm::cross(m.positions[idx[3 * t + 1]] - m.positions[idx[3 * t]],
                                                                                m.positions[idx[3 * t + 2]] - m.positions[idx[3 * t]]))
                                                       : mikkAcos(cosine);
      w.scratchA[q] = a;
      sumS += a * s;
      sumT += a * b;
      if (!mags.empty()) magS += a * mags[t].x, magT += a * mags[t].y;
      angles += a;
      if (first < 0) {
        first = int(q);
      } else if (screened) {
        // Within 89 degrees of the first member's directions: no two are antiparallel.
        const glm::vec3 b0 = w.scratchT[std::size_t(first)];
        const float db = glm::dot(bp, b0);
        screened = glm::dot(s, w.scratchS[std::size_t(first)]) > 0.0175f && db > 0.0f &&
                   db * db > 0.0175f * 0.0175f * glm::dot(bp, bp) * glm::dot(b0, b0);
      }
    }
    const float sgn = (tf[mem[0] / 3] & kOrient) ? 1.0f : -1.0f;  // the group's
    // One corner's frame from its members' sums.
    const auto put = [&](std::uint32_t cc, glm::vec3 sS, glm::vec3 sT, float mS, float mT, float angleSum) {
      const bool none = !vNotZero(sS);
      out[cc] = glm::vec4(none ? glm::vec3(1.0f, 0.0f, 0.0f) : unitIfNotZero(sS), sgn);
      cf[cc] = none ? kMikkDefault : kMikkNone;
      if (!extras.empty()) {
        if (angleSum > 0.0f) mS /= angleSum, mT /= angleSum;
        extras[cc] = MikkExtras{unitIfNotZero(sT), mS, mT};
      }
    };
    if (screened || first < 0) {
      // Every corner's members are the whole group: one sum, shared.
      put(mem[0], sumS, sumT, magS, magT, angles);
      for (std::size_t q = 1; q < k; ++q) {
        out[mem[q]] = out[mem[0]];
        cf[mem[q]] = cf[mem[0]];
        if (!extras.empty()) extras[mem[q]] = extras[mem[0]];
      }
      continue;
    }
    ++st.pairwiseGroups;
    for (std::size_t q = 0; q < k; ++q) w.scratchT[q] = unitIfNotZero(w.scratchT[q]);
    for (std::size_t q = 0; q < k; ++q) {
      const bool anyQ = tf[mem[q] / 3] & kAny;
      glm::vec3 sS(0.0f), sT(0.0f);
      float mS = 0.0f, mT = 0.0f, angleSum = 0.0f;
      for (std::size_t r = 0; r < k; ++r) {
        const bool in = r == q || anyQ || (tf[mem[r] / 3] & kAny) ||
                        (glm::dot(w.scratchS[q], w.scratchS[r]) > -1.0f && glm::dot(w.scratchT[q], w.scratchT[r]) > -1.0f);
        if (!in) continue;
        const float a = w.scratchA[r];
        sS += a * w.scratchS[r];
        sT += a * w.scratchT[r];
        if (!mags.empty()) mS += a * mags[mem[r] / 3].x, mT += a * mags[mem[r] / 3].y;
        angleSum += a;
      }
      put(mem[q], sS, sT, mS, mT, angleSum);
    }
  }

  // Step 6: degenerate triangles inherit from the first non-degenerate corner at the vertex.
  for (std::size_t f = 0; f < T; ++f) {
    if (!(tf[f] & kDegen)) continue;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t v = cid[3 * f + i];
      if (vs[v] == vs[v + 1]) continue;
      const std::uint32_t t = vt[vs[v]], src = 3 * t + std::uint32_t(cornerOf(t, v));
      out[3 * f + i] = out[src];
      cf[3 * f + i] = std::uint8_t(cf[src] | kMikkInherited);
      if (!extras.empty()) extras[3 * f + i] = extras[src];
    }
  }
  for (std::size_t c = 0; c < C; ++c) st.defaultCorners += (cf[c] & kMikkDefault) != 0;
  if (!flags.empty()) std::copy(cf, cf + C, flags.begin());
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
