#include "verify/stability_battery.h"

#include <cmath>

#include <gsbump/core/tangent_frame.h>

namespace gsb {
namespace {

// One triangle (or more) from intended double data; normals default to the face normal.
StabilityCase make(std::string name, std::string what, std::vector<glm::dvec3> p, std::vector<glm::dvec2> uv, int expected,
                   std::vector<glm::dvec3> n = {}) {
  StabilityCase c;
  c.name = std::move(name);
  c.what = std::move(what);
  c.intendedPositions = p;
  c.intendedTexcoords = uv;
  c.expectedFlags = expected;
  for (std::size_t i = 0; i < p.size(); ++i) {
    c.mesh.positions.push_back(glm::vec3(p[i]));
    c.mesh.texcoords.push_back(glm::vec2(uv[i]));
  }
  for (std::uint32_t i = 0; i + 2 < std::uint32_t(p.size()) + 0; i += 3) c.mesh.indices.insert(c.mesh.indices.end(), {i, i + 1, i + 2});
  if (n.empty()) {
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) {
      glm::dvec3 f = glm::cross(p[i + 1] - p[i], p[i + 2] - p[i]);
      const double len = glm::length(f);
      f = len > 0 ? f / len : glm::dvec3(0, 0, 1);
      n.insert(n.end(), {f, f, f});
    }
  }
  for (const glm::dvec3& v : n) c.mesh.normals.push_back(glm::vec3(v));
  return c;
}

// A right triangle of legs `size` in the XY plane at `offset`, rotated by 30 degrees so
// that rounding its corners to float changes its shape; texcoords (0,0),(k,0),(0,k) + uvOffset.
StabilityCase square(std::string name, std::string what, double size, glm::dvec3 offset, double k, glm::dvec2 uvOffset, int expected) {
  const glm::dvec3 a(std::sqrt(3.0) / 2, 0.5, 0), b(-0.5, std::sqrt(3.0) / 2, 0);
  return make(std::move(name), std::move(what), {offset, offset + size * a, offset + size * b},
              {uvOffset, uvOffset + glm::dvec2(k, 0), uvOffset + glm::dvec2(0, k)}, expected);
}

const glm::dvec3 kP0(0, 0, 0), kP1(1, 0, 0), kP2(0, 1, 0);

}  // namespace

std::vector<StabilityCase> stabilityBattery() {
  constexpr int kBasis = kFlagBasisFromNormal;
  std::vector<StabilityCase> b;
  // --- UV determinant exactly zero and near zero
  b.push_back(make("uv-shared-corner", "two corners share a texcoord: det = 0", {kP0, kP1, kP2}, {{0, 0}, {0, 0}, {0, 1}},
                   kFlagUvDegenerate | kBasis));
  b.push_back(make("uv-collinear", "the three texcoords lie on a line: det = 0", {kP0, kP1, kP2}, {{0, 0}, {0.5, 0.5}, {1, 1}},
                   kFlagUvDegenerate | kBasis));
  for (double rel : {1e-4, 1e-5, 1e-6, 1e-9}) {
    // (1,1) and (1,1+rel): det = rel against products of size 1.
    char n[64];
    std::snprintf(n, sizeof n, "uv-near-zero-%.0e", rel);
    b.push_back(make(n, "det relative to its terms: below 2^-18 = 3.8e-6 it is a fallback", {kP0, kP1, kP2}, {{0, 0}, {1, 1}, {1, 1 + rel}},
                     rel > kDegenerateEps ? 0 : (kFlagUvDegenerate | kBasis)));
  }
  // --- zero-area and needle triangles
  b.push_back(make("zero-area", "collinear positions", {kP0, {1, 0, 0}, {2, 0, 0}}, {{0, 0}, {1, 0}, {0, 1}}, kFlagAreaDegenerate | kBasis,
                   {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
  for (double aspect : {1e3, 1e5, 1e7}) {
    char n[64];
    std::snprintf(n, sizeof n, "needle-%.0e", aspect);
    b.push_back(make(n, "aspect ratio: its sine-of-angle below 2^-18 is a fallback", {kP0, {1, 0, 0}, {0.5, 1.0 / aspect, 0}},
                     {{0, 0}, {1, 0}, {0.5, 1}}, 1.0 / aspect > kDegenerateEps ? 0 : (kFlagAreaDegenerate | kBasis),
                     {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
  }
  // --- normals against the face
  {
    const glm::dvec3 bevel = glm::normalize(glm::dvec3(0.5, 0, 1));
    b.push_back(
        make("bevel", "vertex normals tilted 27 degrees (a bevel)", {kP0, kP1, kP2}, {{0, 0}, {1, 0}, {0, 1}}, 0, {bevel, bevel, bevel}));
    const glm::dvec3 along = glm::normalize(glm::dvec3(1, 0, 1e-5));
    b.push_back(make("normal-along-tangent", "vertex normal 1e-5 rad from dP/ds: Gram-Schmidt collapses", {kP0, kP1, kP2},
                     {{0, 0}, {1, 0}, {0, 1}}, kFlagFromBitangent, {along, along, along}));
    b.push_back(make("normal-opposite-face", "vertex normal = -face normal", {kP0, kP1, kP2}, {{0, 0}, {1, 0}, {0, 1}}, 0,
                     {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}}));
  }
  // --- mirroring and winding
  b.push_back(make("mirrored-uv", "u runs against x: handedness -1", {kP0, kP1, kP2}, {{0, 0}, {-1, 0}, {0, 1}}, 0));
  b.push_back(make("mirror-seam", "two triangles meeting on an edge with opposite handedness", {kP0, kP1, kP2, kP1, {1, 1, 0}, kP2},
                   {{0, 0}, {1, 0}, {0, 1}, {1, 0}, {0, 1}, {1, 1}}, 0));
  b.push_back(make("flipped-winding", "clockwise triangle with a +Z vertex normal", {kP0, kP2, kP1}, {{0, 0}, {0, 1}, {1, 0}}, 0,
                   {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
  // --- far from the origin: float positions round the triangle
  for (double off : {1e3, 1e5, 1e7}) {
    char n[64];
    std::snprintf(n, sizeof n, "far-%.0e", off);
    // ulp(1e7) = 1 > 0.05: all three corners round to one point.
    b.push_back(square(n, "0.05-sized triangle at this offset (float32 spacing 6e-5, 8e-3, 1)", 0.05, glm::dvec3(off, off, off), 1.0,
                       {0, 0}, off >= 1e7 ? (kFlagAreaDegenerate | kBasis) : 0));
  }
  // --- tiny and huge scale
  for (double s : {1e-6, 1e-10, 1e-12, 1e-20}) {
    char n[64];
    std::snprintf(n, sizeof n, "tiny-%.0e", s);
    b.push_back(square(n, "squared lengths reach the denormal range (1e-20)", s, {0, 0, 0}, 1.0, {0, 0}, 0));
  }
  for (double s : {1e6, 1e12, 1e18}) {
    char n[64];
    std::snprintf(n, sizeof n, "huge-%.0e", s);
    b.push_back(square(n, "|dP/ds| = 20 * size: its square overflows float32 at 1e18", s, {0, 0, 0}, 0.05, {0, 0}, 0));
  }
  // --- heavily tiled texcoords
  for (double u : {1e3, 1e6}) {
    char n[64];
    std::snprintf(n, sizeof n, "tiled-uv-%.0e", u);
    // ulp(1e6) = 0.0625 > 0.02: the texcoord deltas round to 0.
    b.push_back(square(n, "texcoord deltas of 0.02 near u = v = this value", 1.0, {0, 0, 0}, 0.02, {u, u},
                       u >= 1e6 ? (kFlagUvDegenerate | kBasis) : 0));
  }
  // --- the lecture's 'tangent = up' with N parallel to up
  {
    StabilityCase c = make("tangent-up-parallel", "'tangent = up' rule (up, cpu-up) with N = up", {kP0, {0, 0, 1}, {1, 0, 0}},
                           {{0, 0}, {1, 0}, {0, 1}}, kFlagUpParallel, {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}});
    c.upRule = true;
    b.push_back(std::move(c));
  }
  // --- normal map and normals
  {
    StabilityCase c = make("zero-normal-texel", "normal map whose bilinear filtering meets the zero vector", {kP0, kP1, kP2},
                           {{0, 0}, {1, 0}, {0, 1}}, 0);
    c.zeroTexelMap = true;
    b.push_back(std::move(c));
  }
  b.push_back(make("long-normal", "vertex normal of length 100", {kP0, kP1, kP2}, {{0, 0}, {1, 0}, {0, 1}}, 0,
                   {{0, 0, 100}, {0, 0, 100}, {0, 0, 100}}));
  b.push_back(make("short-normal", "vertex normal of length 1e-30", {kP0, kP1, kP2}, {{0, 0}, {1, 0}, {0, 1}}, 0,
                   {{0, 0, 1e-30}, {0, 0, 1e-30}, {0, 0, 1e-30}}));
  b.push_back(make("zero-normal", "vertex normal (0,0,0): the face normal stands in", {kP0, kP1, kP2}, {{0, 0}, {1, 0}, {0, 1}},
                   kFlagFaceNormal, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}));
  b.push_back(make("zero-normal-zero-area", "no vertex normal and no face: unperturbed", {kP0, {1, 0, 0}, {2, 0, 0}},
                   {{0, 0}, {1, 0}, {0, 1}}, kFlagAreaDegenerate | kFlagUnperturbed, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}));
  // --- non-finite input: refused on load, never rendered
  const auto rejected = [&](std::string name, std::string what, int attr) {
    StabilityCase c = make(std::move(name), std::move(what), {kP0, kP1, kP2}, {{0, 0}, {1, 0}, {0, 1}}, 0);
    if (attr == 0) c.mesh.positions[1].y = NAN;
    if (attr == 1) c.mesh.normals[2].x = INFINITY;
    if (attr == 2) c.mesh.texcoords[0].x = -INFINITY;
    c.rejected = true;
    c.expectedError = ErrorCode::kNonFinite;
    b.push_back(std::move(c));
  };
  rejected("nan-position", "vertex 1 position is NaN", 0);
  rejected("inf-normal", "vertex 2 normal is Inf", 1);
  rejected("inf-texcoord", "vertex 0 texcoord is -Inf", 2);
  return b;
}

}  // namespace gsb
