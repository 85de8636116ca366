#include "bake_pairs.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace gsb::bakepairs {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A surface over (a, b) in [0, 1]^2 with its undisplaced point and unit normal.
struct Surface {
  std::function<glm::dvec3(double, double)> point;
  std::function<glm::dvec3(double, double)> normal;
  std::function<double(double, double)> height;  // displacement along the normal
};

glm::dvec3 displaced(const Surface& s, double a, double b) { return s.point(a, b) + s.height(a, b) * s.normal(a, b); }

// The displaced surface's unit normal by central differences, oriented like the base normal.
glm::dvec3 displacedNormal(const Surface& s, double a, double b) {
  const double h = 1e-5;
  const glm::dvec3 da = displaced(s, a + h, b) - displaced(s, a - h, b), db = displaced(s, a, b + h) - displaced(s, a, b - h);
  glm::dvec3 n = glm::cross(da, db);
  const double len = glm::length(n);
  if (!(len > 1e-20)) return s.normal(a, b);
  n /= len;
  return glm::dot(n, s.normal(a, b)) < 0 ? -n : n;
}

// A (cellsA x cellsB) grid over [a0, a1] x [b0, b1] of the surface, texcoords uv(a, b);
// `high` displaces it. Triangles wound so that their geometric normal follows the base normal.
Mesh grid(const Surface& s, int cellsA, int cellsB, double a0, double a1, double b0, double b1,
          const std::function<glm::dvec2(double, double)>& uv, bool high) {
  Mesh m;
  for (int j = 0; j <= cellsB; ++j)
    for (int i = 0; i <= cellsA; ++i) {
      const double a = a0 + (a1 - a0) * i / cellsA, b = b0 + (b1 - b0) * j / cellsB;
      m.positions.push_back(glm::vec3(high ? displaced(s, a, b) : s.point(a, b)));
      m.normals.push_back(glm::vec3(high ? displacedNormal(s, a, b) : s.normal(a, b)));
      m.texcoords.push_back(glm::vec2(uv(a, b)));
    }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (cellsA + 1) + i); };
  const double am = (a0 + a1) / 2, bm = (b0 + b1) / 2, e = 1e-3;
  const bool flip = glm::dot(glm::cross(s.point(am + e, bm) - s.point(am, bm), s.point(am, bm + e) - s.point(am, bm)), s.normal(am, bm)) <
                    0;
  for (int j = 0; j < cellsB; ++j)
    for (int i = 0; i < cellsA; ++i) {
      std::uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      if (flip) std::swap(q[1], q[3]);
      m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    }
  return m;
}

Surface torus() {
  const double R = 1.0, r = 0.4;
  Surface s;
  s.point = [=](double a, double b) {
    const double u = 2 * kPi * a, v = 2 * kPi * b;
    return glm::dvec3((R + r * std::cos(v)) * std::cos(u), r * std::sin(v), (R + r * std::cos(v)) * std::sin(u));
  };
  s.normal = [=](double a, double b) {
    const double u = 2 * kPi * a, v = 2 * kPi * b;
    return glm::dvec3(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u));
  };
  s.height = [](double a, double b) { return 0.025 * std::sin(2 * kPi * 16 * a) * std::sin(2 * kPi * 6 * b); };
  return s;
}

// a: longitude, b: latitude from the south pole (0) to the north pole (1).
Surface sphere() {
  Surface s;
  s.normal = [](double a, double b) {
    const double lon = 2 * kPi * a, lat = kPi * (b - 0.5);
    return glm::dvec3(std::cos(lat) * std::cos(lon), std::sin(lat), -std::cos(lat) * std::sin(lon));
  };
  s.point = s.normal;
  s.height = [](double a, double b) {
    const double lat = kPi * (b - 0.5);
    return 0.03 * std::cos(lat) * std::sin(2 * kPi * 12 * a) * std::sin(kPi * 8 * b);
  };
  return s;
}

// The torus with a pattern symmetric about the plane z = 0 (a <-> 1 - a), for two mirrored
// UV islands.
Surface symmetricTorus() {
  Surface s = torus();
  s.height = [](double a, double b) { return 0.025 * std::cos(2 * kPi * 8 * a) * std::sin(2 * kPi * 4 * b + 0.4); };
  return s;
}

// Face f of the cube-sphere at (a, b) in [0, 1]^2: the unit sphere point of the cube face point.
glm::dvec3 cubeFacePoint(int f, double a, double b) {
  const double x = 2 * a - 1, y = 2 * b - 1;
  static const glm::dvec3 axes[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  const glm::dvec3 p = axes[f][0] + x * axes[f][1] + y * axes[f][2];
  return p / glm::length(p);
}

Surface cubeFace(int f) {
  Surface s;
  s.point = [f](double a, double b) { return cubeFacePoint(f, a, b); };
  s.normal = s.point;
  s.height = [f](double a, double b) {
    const glm::dvec3 d = cubeFacePoint(f, a, b);  // a pattern of the direction: seamless across faces
    return 0.03 * std::sin(9 * d.x) * std::sin(9 * d.y) * std::sin(9 * d.z + 0.5);
  };
  return s;
}

Mesh cube(int cells, bool high) {
  Mesh all;
  for (int f = 0; f < 6; ++f) {
    const double ox = (f % 3) / 3.0, oy = (f / 3) / 2.0;  // a 3x2 atlas, each island inset by 1/32 of its cell
    const auto uv = [=](double a, double b) {
      return glm::dvec2(ox + (1.0 / 3) * (1.0 / 32 + a * 30.0 / 32), oy + 0.5 * (1.0 / 32 + b * 30.0 / 32));
    };
    appendMesh(all, grid(cubeFace(f), cells, cells, 0, 1, 0, 1, uv, high));
  }
  return all;
}

// The symmetric torus's half a in [0, 0.5] in the island u in [0.02, 0.48], and the half
// a in [0.5, 1] mirrored into u in [0.52, 0.98] (u runs against a there): opposite
// handedness, one seam along each cut.
Mesh mirrored(int cellsA, int cellsB, bool high) {
  const Surface s = symmetricTorus();
  Mesh m = grid(
      s, cellsA, cellsB, 0, 0.5, 0, 1, [](double a, double b) { return glm::dvec2(0.02 + 0.92 * a, b); }, high);
  appendMesh(m, grid(
                    s, cellsA, cellsB, 0.5, 1, 0, 1, [](double a, double b) { return glm::dvec2(0.52 + 0.92 * (1 - a), b); }, high));
  return m;
}

}  // namespace

std::vector<Pair> makePairs() {
  std::vector<Pair> p;
  const auto plain = [](double a, double b) { return glm::dvec2(a, b); };
  p.push_back({"torus", grid(torus(), 24, 12, 0, 1, 0, 1, plain, false), grid(torus(), 256, 128, 0, 1, 0, 1, plain, true)});
  // The sphere without its polar caps (the grid's pole rows would be triangles of zero area).
  const auto band = [](double a, double b) { return glm::dvec2(a, (b - 0.05) / 0.9); };
  p.push_back({"sphere", grid(sphere(), 24, 12, 0, 1, 0.05, 0.95, band, false), grid(sphere(), 256, 128, 0, 1, 0.05, 0.95, band, true)});
  p.push_back({"mirrored", mirrored(12, 12, false), mirrored(128, 128, true)});
  p.push_back({"cube", cube(4, false), cube(48, true)});
  return p;
}

Mesh denseTorusHigh() {
  return grid(
      torus(), 320, 160, 0, 1, 0, 1, [](double a, double b) { return glm::dvec2(a, b); }, true);
}

std::string objText(const Mesh& m, const std::string& comment) {
  std::string s = "# " + comment + "\no mesh\n";
  char line[160];
  for (const glm::vec3& v : m.positions) std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x, v.y, v.z), s += line;
  for (const glm::vec2& t : m.texcoords) std::snprintf(line, sizeof line, "vt %.9g %.9g\n", t.x, t.y), s += line;
  for (const glm::vec3& n : m.normals) std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z), s += line;
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    s += "f";
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = m.indices[3 * t + std::size_t(k)] + 1;
      std::snprintf(line, sizeof line, " %u/%u/%u", i, i, i);
      s += line;
    }
    s += "\n";
  }
  return s;
}

}  // namespace gsb::bakepairs
