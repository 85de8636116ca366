#include "bake/baker.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

namespace gsb {
namespace {

// The frame a faulted bake uses in place of the runtime's.
glm::dmat3 faultedFrame(glm::dmat3 a, BakeFault fault) {
  if (fault == BakeFault::kFlipHandedness) a[1] = -a[1];
  if (fault == BakeFault::kRenormalized)
    for (int k = 0; k < 3; ++k) a[k] = unitOr(a[k], a[k]);
  return a;
}

// Owner and barycentrics of every texel: the first covering triangle wins.
void assignTexels(const std::vector<BakeTriangle>& low, BakedMap& map) {
  std::vector<std::uint8_t> again(map.owner.size(), 0);
  for (std::size_t t = 0; t < low.size(); ++t) {
    bool any = false;
    const bool ok = forEachCoveredTexel(low[t].uv, map.width, map.height, kMaxTiles, [&](int x, int y, const glm::dvec3& b) {
      any = true;
      const std::size_t i = std::size_t(y) * std::size_t(map.width) + std::size_t(x);
      if (map.owner[i] >= 0) {
        again[i] = 1;
        return;
      }
      map.owner[i] = std::int32_t(t);
      map.bary[i] = glm::vec3(b);
    });
    if (!ok) ++map.stats.trianglesTooWide;
    else if (!any) ++map.stats.trianglesWithoutUvArea;
  }
  for (std::size_t i = 0; i < again.size(); ++i) {
    map.stats.texelsOwned += map.owner[i] >= 0;
    map.stats.texelsOverlapped += again[i];
  }
}

}  // namespace

BakedMap bakeNormalMap(const std::vector<BakeTriangle>& low, const RayCaster& caster, const BakeOptions& o) {
  BakedMap map;
  map.width = o.width, map.height = o.height, map.maxCode = o.maxCode;
  const std::size_t texels = std::size_t(o.width) * std::size_t(o.height);
  map.owner.assign(texels, -1);
  map.bary.assign(texels, glm::vec3(0.0f));
  map.state.assign(texels, kTexelEmpty);
  map.highNormal.assign(texels, glm::vec3(0.0f));
  map.stats.triangles = low.size();
  assignTexels(low, map);

  std::vector<glm::dvec3> normals(texels, glm::dvec3(0, 0, 1));
  const int threads = o.threads > 0 ? o.threads : std::max(1, int(std::thread::hardware_concurrency()));
  map.stats.threads = threads;
  const int rowsPerChunk = std::max(1, 16384 / std::max(1, o.width));
  std::atomic<int> nextRow{0};
  std::atomic<std::size_t> rowsDone{0};
  std::mutex merge;
  int reported = 0;  // tenths of the texel pass reported, under `merge`
  const auto start = std::chrono::steady_clock::now();
  const auto work = [&] {
    BakeStats s;
    for (;;) {
      const int y0 = nextRow.fetch_add(rowsPerChunk);
      if (y0 >= o.height) break;
      const int y1 = std::min(o.height, y0 + rowsPerChunk);
      for (std::size_t i = std::size_t(y0) * std::size_t(o.width); i < std::size_t(y1) * std::size_t(o.width); ++i) {
        if (map.owner[i] < 0) continue;
        const BakeTriangle& tri = low[std::size_t(map.owner[i])];
        const glm::dvec3 b(map.bary[i]);
        glm::dvec3 p(0.0), nSum(0.0);
        for (int k = 0; k < 3; ++k) p += b[k] * tri.p[k], nSum += b[k] * tri.n[k];
        const glm::dvec3 n = unitOr(nSum, tri.n[0]);
        const glm::dmat3 a = faultedFrame(interpolatedFrame(tri, b), o.fault);
        const RayHit hit = caster.cast(p, n, o.maxDistance);
        s.rays += 2;
        const bool usable = hit.found && glm::length(hit.normal) > 0;
        glm::dvec3 m(0, 0, 1);
        if (!frameCoordinates(a, usable ? hit.normal : n, m)) {
          map.state[i] = kTexelSingular, ++s.singular;
        } else if (usable) {
          map.state[i] = kTexelHit, ++s.hits, ++(hit.outside ? s.hitsOutside : s.hitsInside);
          map.highNormal[i] = glm::vec3(hit.normal);
          s.maxHitDistance = std::max(s.maxHitDistance, hit.distance);
        } else {
          map.state[i] = kTexelMiss, ++s.misses;
        }
        normals[i] = m;
      }
      const std::size_t done = rowsDone.fetch_add(std::size_t(y1 - y0)) + std::size_t(y1 - y0);
      std::lock_guard<std::mutex> lock(merge);
      const int tenth = int(10 * done / std::size_t(o.height));
      if (o.progress && tenth > reported) {
        reported = tenth;
        o.progress(double(done) / o.height);
      }
    }
    std::lock_guard<std::mutex> lock(merge);
    map.stats.rays += s.rays, map.stats.hits += s.hits, map.stats.hitsOutside += s.hitsOutside;
    map.stats.hitsInside += s.hitsInside, map.stats.misses += s.misses, map.stats.singular += s.singular;
    map.stats.maxHitDistance = std::max(map.stats.maxHitDistance, s.maxHitDistance);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  map.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<std::uint8_t> filled(texels);
  for (std::size_t i = 0; i < texels; ++i) filled[i] = map.state[i] != kTexelEmpty;
  for (std::size_t n : dilateNormals(o.width, o.height, o.dilate, normals, filled)) map.stats.dilated += n;
  map.codes.resize(texels);
  for (std::size_t i = 0; i < texels; ++i) {
    if (map.state[i] == kTexelEmpty && filled[i]) map.state[i] = kTexelDilated;
    if (!filled[i]) ++map.stats.empty;
    map.codes[i] = encodeMapNormal(normals[i], o.maxCode);
  }
  return map;
}

RoundTrip checkRoundTrip(const std::vector<BakeTriangle>& low, const BakedMap& map, const std::vector<glm::u16vec3>& codes, int maxCode) {
  RoundTrip r;
  for (std::size_t i = 0; i < map.state.size(); ++i) {
    if (map.state[i] != kTexelHit) continue;
    ++r.texels;
    const glm::dmat3 a = interpolatedFrame(low[std::size_t(map.owner[i])], glm::dvec3(map.bary[i]));
    const double bound = roundTripAngleBound(frameCondition(a), maxCode);
    if (bound >= M_PI) {
      ++r.unbounded;
      continue;
    }
    const glm::dvec3 shown = a * decodeMapNormal(codes[i], maxCode);
    const glm::dvec3 high(map.highNormal[i]);
    // atan2 of |cross| and dot: exact for small angles (acos of a dot product of vectors
    // rounded to float loses the angle below about 3e-4 rad).
    const double angle = glm::length(shown) > 0 ? std::atan2(glm::length(glm::cross(shown, high)), glm::dot(shown, high)) : M_PI;
    r.maxDeg = std::max(r.maxDeg, angle * 180 / M_PI);
    r.maxBudgetDeg = std::max(r.maxBudgetDeg, bound * 180 / M_PI);
    if (angle > bound) ++r.overBudget;
    if (angle / bound > r.worstOverBudget) {
      r.worstOverBudget = angle / bound;
      r.worstX = int(i % std::size_t(map.width)), r.worstY = int(i / std::size_t(map.width));
    }
  }
  return r;
}

}  // namespace gsb
