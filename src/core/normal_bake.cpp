#include <gsbump/core/normal_bake.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace gsb {
namespace {

// cross(b - a, p - a), always computed with the endpoints in one canonical order and negated
// when they come the other way, so the two triangles sharing an edge get exactly opposite
// values at a point on it and the top-left rule gives the point to exactly one of them.
double edgeFunction(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  const bool swap = b.x < a.x || (b.x == a.x && b.y < a.y);
  if (swap) std::swap(a, b);
  const double e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  return swap ? -e : e;
}

// Top-left rule for a counter-clockwise triangle (y up): a point on edge a -> b belongs to
// the triangle when the edge is a left edge (going down) or a top edge (horizontal, going left).
bool ownsEdge(glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = b - a;
  return d.y < 0 || (d.y == 0 && d.x < 0);
}

int wrapIndex(long long i, int n) { return int(((i % n) + n) % n); }

}  // namespace

glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double len = glm::length(v);
  return len > 0 && std::isfinite(len) ? v / len : fallback;
}

bool forEachCoveredTexel(const glm::dvec2 uv[3], int width, int height, int maxTiles,
                         const std::function<void(int x, int y, const glm::dvec3& bary)>& texel) {
  // Texel space: texel (x, y)'s centre is the integer point (x, y).
  glm::dvec2 v[3];
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(uv[i].x) || !std::isfinite(uv[i].y)) return false;
    v[i] = {uv[i].x * width - 0.5, uv[i].y * height - 0.5};
  }
  const double lo[2] = {std::min({v[0].x, v[1].x, v[2].x}), std::min({v[0].y, v[1].y, v[2].y})};
  const double hi[2] = {std::max({v[0].x, v[1].x, v[2].x}), std::max({v[0].y, v[1].y, v[2].y})};
  if (!(hi[0] - lo[0] <= double(maxTiles) * width && hi[1] - lo[1] <= double(maxTiles) * height)) return false;
  int order[3] = {0, 1, 2};
  double area = edgeFunction(v[0], v[1], v[2]);
  if (area == 0) return true;
  if (area < 0) std::swap(order[1], order[2]), area = -area;
  const glm::dvec2 a = v[order[0]], b = v[order[1]], c = v[order[2]];
  const bool own[3] = {ownsEdge(b, c), ownsEdge(c, a), ownsEdge(a, b)};
  for (long long y = (long long)std::ceil(lo[1]); double(y) <= hi[1]; ++y)
    for (long long x = (long long)std::ceil(lo[0]); double(x) <= hi[0]; ++x) {
      const glm::dvec2 p{double(x), double(y)};
      const double e[3] = {edgeFunction(b, c, p), edgeFunction(c, a, p), edgeFunction(a, b, p)};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) inside = e[k] > 0 || (e[k] == 0 && own[k]);
      if (!inside) continue;
      glm::dvec3 bary;
      bary[order[0]] = e[0] / area, bary[order[1]] = e[1] / area, bary[order[2]] = e[2] / area;
      texel(wrapIndex(x, width), wrapIndex(y, height), bary);
    }
  return true;
}

glm::dmat3 interpolatedFrame(const BakeTriangle& tri, const glm::dvec3& bary) {
  glm::dvec3 t(0.0), b(0.0), n(0.0);
  for (int i = 0; i < 3; ++i) {
    t += bary[i] * tri.rows[i].t;
    b += bary[i] * tri.rows[i].b;
    n += bary[i] * tri.rows[i].n;
  }
  return glm::dmat3(t, b, n);
}

bool frameCoordinates(const glm::dmat3& a, const glm::dvec3& n, glm::dvec3& m) {
  const double det = glm::determinant(a);
  const double scale = glm::length(a[0]) * glm::length(a[1]) * glm::length(a[2]);
  if (!(std::abs(det) > 1e-12 * scale)) return false;
  const glm::dvec3 x = glm::inverse(a) * n;
  const double len = glm::length(x);
  if (!(len > 0) || !std::isfinite(len)) return false;
  m = x / len;
  return true;
}

glm::u16vec3 encodeMapNormal(const glm::dvec3& m, int maxCode) {
  glm::u16vec3 c;
  for (int i = 0; i < 3; ++i) c[i] = std::uint16_t(std::clamp(std::lround((m[i] * 0.5 + 0.5) * maxCode), 0L, long(maxCode)));
  return c;
}

glm::dvec3 decodeMapNormal(const glm::u16vec3& rgb, int maxCode) { return glm::dvec3(rgb) / double(maxCode) * 2.0 - 1.0; }

double frameCondition(const glm::dmat3& a) {
  // The eigenvalues of the symmetric S = A^T A in closed form (trigonometric solution of its
  // characteristic cubic); the singular values of A are their square roots.
  const glm::dmat3 m = glm::transpose(a) * a;
  const double p1 = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
  const double q = (m[0][0] + m[1][1] + m[2][2]) / 3;
  double lo = 0, hi = 0;
  if (p1 == 0) {
    lo = std::min({m[0][0], m[1][1], m[2][2]}), hi = std::max({m[0][0], m[1][1], m[2][2]});
  } else {
    const double p2 = (m[0][0] - q) * (m[0][0] - q) + (m[1][1] - q) * (m[1][1] - q) + (m[2][2] - q) * (m[2][2] - q) + 2 * p1;
    const double p = std::sqrt(p2 / 6);
    const glm::dmat3 b = (1 / p) * (m - q * glm::dmat3(1.0));
    const double r = std::clamp(glm::determinant(b) / 2, -1.0, 1.0);
    const double phi = std::acos(r) / 3;
    hi = q + 2 * p * std::cos(phi);
    lo = q + 2 * p * std::cos(phi + 2 * M_PI / 3);
  }
  if (!(lo > 0) || !std::isfinite(hi)) return INFINITY;
  return std::sqrt(hi / lo);
}

double roundTripAngleBound(double kappa, int maxCode) {
  const double s = kappa * (std::sqrt(3.0) / maxCode + 4 * std::ldexp(1.0, -24));
  return s < 1 ? std::asin(s) : M_PI;
}

std::vector<std::size_t> dilateNormals(int width, int height, int passes, std::vector<glm::dvec3>& normals,
                                       std::vector<std::uint8_t>& filled) {
  std::vector<std::size_t> perPass;
  std::vector<std::size_t> fresh;
  for (int pass = 0; pass < passes; ++pass) {
    fresh.clear();
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
        if (filled[i]) continue;
        glm::dvec3 sum(0.0);
        int count = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
            const std::size_t j = std::size_t(ny) * std::size_t(width) + std::size_t(nx);
            if (filled[j] == 1) sum += normals[j], ++count;
          }
        if (count == 0) continue;
        const double len = glm::length(sum);
        normals[i] = len > 0 ? sum / len : glm::dvec3(0, 0, 1);
        fresh.push_back(i);
      }
    if (fresh.empty()) break;
    for (std::size_t i : fresh) filled[i] = 1;
    perPass.push_back(fresh.size());
  }
  return perPass;
}

}  // namespace gsb
