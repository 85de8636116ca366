// The seeded random sweep of independent triangles shared by the GPU tests that compare
// frames corner by corner (twin_test.cpp: the C++ twins against the geometry stage;
// compute_method_test.cpp: the compute stage against the geometry stage).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>

namespace gsb {

// Uniform in [0, 1) from the generator's bits alone (std:: distributions differ between
// standard libraries; this sweep is the same everywhere).
inline double unit(std::mt19937_64& r) { return double(r() >> 11) * 0x1p-53; }
inline double signedUnit(std::mt19937_64& r) { return 2 * unit(r) - 1; }
inline double decades(std::mt19937_64& r, int lo, int hi) { return std::pow(10.0, lo + (hi - lo) * unit(r)); }
inline glm::dvec3 randomVec(std::mt19937_64& r) { return {signedUnit(r), signedUnit(r), signedUnit(r)}; }

// `count` independent triangles: positions at scales 1e-12..1e12 (a quarter far from
// the origin), texcoords at scales 1e-6..1e6 (a quarter offset by up to 1e5, tiled),
// normals of length 1e-20..1e20 (some zero, some along the face normal), and an eighth
// each of nearly collinear positions and of nearly collinear texcoords.
inline Mesh randomSweep(std::uint64_t seed, std::size_t count) {
  std::mt19937_64 r(seed);
  Mesh m;
  for (std::size_t i = 0; i < count; ++i) {
    const double s = decades(r, -12, 12);
    const glm::dvec3 offset = unit(r) < 0.25 ? randomVec(r) * s * decades(r, 0, 6) : glm::dvec3(0);
    glm::dvec3 p[3] = {offset + s * randomVec(r), offset + s * randomVec(r), offset + s * randomVec(r)};
    if (unit(r) < 0.125) p[2] = p[0] + unit(r) * (p[1] - p[0]) + s * decades(r, -9, -3) * randomVec(r);
    const double us = decades(r, -6, 6);
    const glm::dvec2 uoff = unit(r) < 0.25 ? glm::dvec2(signedUnit(r), signedUnit(r)) * decades(r, 0, 5) : glm::dvec2(0);
    glm::dvec2 uv[3];
    for (glm::dvec2& w : uv) w = uoff + us * glm::dvec2(signedUnit(r), signedUnit(r));
    if (unit(r) < 0.125) uv[2] = uv[0] + unit(r) * (uv[1] - uv[0]) + us * decades(r, -9, -4) * glm::dvec2(signedUnit(r), signedUnit(r));
    const glm::dvec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
    for (int c = 0; c < 3; ++c) {
      const double kind = unit(r);
      glm::dvec3 n = randomVec(r) * decades(r, -20, 20);
      if (kind < 0.05) n = glm::dvec3(0);
      else if (kind < 0.25 && glm::length(face) > 0) n = glm::normalize(face) + 1e-3 * randomVec(r);
      m.positions.push_back(glm::vec3(p[c]));
      m.normals.push_back(glm::vec3(n));
      m.texcoords.push_back(glm::vec2(uv[c]));
      m.indices.push_back(std::uint32_t(m.positions.size() - 1));
    }
  }
  return m;
}

constexpr std::uint64_t kSweepSeed = 20070125;  // fixed: the same triangles on every run
constexpr std::size_t kSweepTriangles = 20000;

}  // namespace gsb
