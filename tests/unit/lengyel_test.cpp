// Lengyel's per-triangle solve and the per-vertex tangent on hand-computed triangles.
#include <gtest/gtest.h>

#include "core/tangent_frame.h"

namespace gsb {
namespace {

using D3 = glm::dvec3;
using D2 = glm::dvec2;

void expectNear(D3 a, D3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Lengyel, AxisAlignedTriangle) {
  // e1 = (2,0,0) spans s by 1, e2 = (0,3,0) spans t by 1: dP/ds = (2,0,0), dP/dt = (0,3,0).
  const auto d = lengyelTriangle<double>({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0}, {1, 0}, {0, 1});
  EXPECT_EQ(d.det, 1.0);
  expectNear(d.sdir, {2, 0, 0}, 0);
  expectNear(d.tdir, {0, 3, 0}, 0);
  const glm::dvec4 t = lengyelTangent<double>({0, 0, 1}, d.sdir, d.tdir);
  expectNear(D3(t), {1, 0, 0}, 1e-15);
  EXPECT_EQ(t.w, 1.0);
}

TEST(Lengyel, MirroredTriangleHasNegativeHandedness) {
  // s runs against x: dP/ds = (-2,0,0), det = -1; B = w*cross(N,T) must still be +y.
  const auto d = lengyelTriangle<double>({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0}, {-1, 0}, {0, 1});
  EXPECT_EQ(d.det, -1.0);
  expectNear(d.sdir, {-2, 0, 0}, 0);
  const glm::dvec4 t = lengyelTangent<double>({0, 0, 1}, d.sdir, d.tdir);
  EXPECT_EQ(t.w, -1.0);
  const FrameRows<double> f = lengyelFrame<double>({0, 0, 1}, t);
  expectNear(f.t, {-1, 0, 0}, 1e-15);
  expectNear(f.b, {0, 1, 0}, 1e-15);
}

TEST(Lengyel, ShearedTriangleGivesDerivativesNotGradients) {
  // u = x + k*y, v = y: x = u - k*v, so dP/du = (1,0,0) and dP/dv = (-k,1,0).
  const double k = 0.6;
  const auto d = lengyelTriangle<double>({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {k, 1});
  expectNear(d.sdir, {1, 0, 0}, 1e-15);
  expectNear(d.tdir, {-k, 1, 0}, 1e-15);
}

TEST(Lengyel, GramSchmidtRemovesTheNormalComponent) {
  // A tilted vertex normal: T must be unit and orthogonal to it, in the plane of sdir and N.
  const D3 n = glm::normalize(D3(0.3, 0, 1));
  const glm::dvec4 t = lengyelTangent<double>(n, {2, 0, 0}, {0, 3, 0});
  EXPECT_NEAR(glm::length(D3(t)), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(D3(t), n), 0.0, 1e-15);
  EXPECT_NEAR(D3(t).y, 0.0, 1e-15);
  EXPECT_GT(D3(t).x, 0.9);
}

TEST(Lengyel, HandednessBoundaryIsPositive) {
  // dot(cross(N, sdir), tdir) == 0 exactly (tdir = 0): the code tests < 0, so w = +1.
  const glm::dvec4 t = lengyelTangent<double>({0, 0, 1}, {1, 0, 0}, {0, 0, 0});
  EXPECT_EQ(t.w, 1.0);
}

TEST(Lengyel, CornerTangentsFollowIndexOrder) {
  Mesh m = makeGrid(1, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(-a, b); });
  const std::vector<glm::vec4> t = cornerTangents(m);
  ASSERT_EQ(t.size(), m.indices.size());
  for (const glm::vec4& c : t) {
    EXPECT_FLOAT_EQ(c.x, -1.0f);
    EXPECT_EQ(c.w, -1.0f);
  }
}

TEST(Lengyel, SmoothTangentsCancelAcrossAMirrorSeamUnlessSplit) {
  // The classic pitfall: two triangles sharing vertices with opposite handedness. The
  // accumulated dP/ds sum cancels at the shared vertices; here they are split (distinct
  // vertices), so each keeps its own frame. This pins that the accumulation is per vertex.
  Mesh m = makeGrid(1, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(a, b); });
  appendMesh(m, makeGrid(1, 1, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(-a, b); }));
  const std::vector<glm::vec4> t = smoothVertexTangents(m);
  for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(t[v].w, 1.0f);
  for (std::size_t v = 4; v < 8; ++v) EXPECT_EQ(t[v].w, -1.0f);
}

}  // namespace
}  // namespace gsb
