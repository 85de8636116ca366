// Lengyel's per-triangle solve and the per-vertex tangent on hand-computed triangles.
#include <gtest/gtest.h>

#include <cmath>

#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>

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

// A mirror seam: a strip of two unit quads sharing the edge x = 0, y in [0, 1], with
// u = 1 - |x|, v = y. The right half's UV island is the left one's reflected across the
// seam edge (u = 1 on both sides of it), as a mirrored model is laid out: one texture
// region serves both halves. dP/du = +x on the left and -x on the right, dP/dv = +y on
// both, N = +z; so w = +1 left of the seam and -1 right of it. Both quads are cut along
// mirrored diagonals, so each seam vertex has as many triangles on either side.
//   vertices 0 (-1,0) 1 (-1,1) 2 (0,0) 3 (0,1) 4 (1,0) 5 (1,1); with `split`, the right
//   half uses its own copies 6 (0,0) and 7 (0,1) of the seam vertices.
Mesh mirrorSeam(bool split) {
  Mesh m;
  m.positions = {{-1, 0, 0}, {-1, 1, 0}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}};
  m.texcoords = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {0, 0}, {0, 1}};
  const std::uint32_t s0 = split ? 6 : 2, s1 = split ? 7 : 3;
  if (split) {
    m.positions.insert(m.positions.end(), {{0, 0, 0}, {0, 1, 0}});
    m.texcoords.insert(m.texcoords.end(), {{1, 0}, {1, 1}});
  }
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
  m.indices = {0,  2, 1, 2,  3, 1,    // left: diagonal 2-1 (counter-clockwise from +z)
               s0, 4, 5, s0, 5, s1};  // right: diagonal s0-5, the mirror image of 2-1
  return m;
}

bool rightOfSeam(std::size_t tri) { return tri >= 2; }

TEST(Lengyel, SmoothTangentsCancelAcrossAMirrorSeamUnlessSplit) {
  // Per corner (no sums): each side keeps its own frame, T along that side's dP/du,
  // B = w cross(N, T) = +y on both, and the handedness flips across the seam, also
  // between corners at the same seam vertex.
  const Mesh welded = mirrorSeam(false);
  const std::vector<glm::vec4> corners = cornerTangents(welded);
  ASSERT_EQ(corners.size(), 12u);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const bool right = rightOfSeam(k / 3);
    const glm::vec4 expected = right ? glm::vec4(-1, 0, 0, -1) : glm::vec4(1, 0, 0, 1);
    EXPECT_EQ(corners[k], expected) << "corner " << k;
    const FrameRows<double> f = lengyelFrame<double>({0, 0, 1}, glm::dvec4(corners[k]));
    expectNear(f.t, {right ? -1.0 : 1.0, 0, 0}, 0);
    expectNear(f.b, {0, 1, 0}, 0);
    // The frame is right when the surface's own dP/du and dP/dv land on tangent-space
    // +x and +y on both halves: a bump in the texture then tilts the same way (mirrored)
    // on either side.
    expectNear(toTangentSpace(f, D3(right ? -1 : 1, 0, 0)), {1, 0, 0}, 0);
    expectNear(toTangentSpace(f, D3(0, 1, 0)), {0, 1, 0}, 0);
  }
  // Seam vertex 2 is a corner of triangles 0, 1 (left) and 2, 3 (right).
  EXPECT_EQ(corners[3 * 0 + 1].w, 1.0f);
  EXPECT_EQ(corners[3 * 2 + 0].w, -1.0f);
  EXPECT_EQ(welded.indices[3 * 0 + 1], welded.indices[3 * 2 + 0]);

  // Welded: at the seam vertices dP/du sums to exactly zero (two triangles of +x and two
  // of -x at vertex 2, one of each at vertex 3): the classic code's normalize(0) is NaN,
  // the robust one falls back to the frame from dP/dv (flagged). Off the seam each vertex
  // keeps its side's tangent.
  for (std::uint32_t v : {2u, 3u}) {
    D3 sum(0);
    for (std::size_t t = 0; t < welded.triangleCount(); ++t)
      for (int c = 0; c < 3; ++c)
        if (welded.indices[3 * t + std::size_t(c)] == v) {
          const CornerD a = cornerOf(welded, t, 0), b = cornerOf(welded, t, 1), cc = cornerOf(welded, t, 2);
          sum += lengyelTriangle<double>(a.p, b.p, cc.p, a.uv, b.uv, cc.uv).sdir;
        }
    EXPECT_EQ(sum, D3(0)) << "vertex " << v << ": the sum of dP/du cancels";
  }
  std::vector<int> flags;
  const std::vector<glm::vec4> weldedSmooth = smoothVertexTangents(welded, &flags);
  for (std::size_t v : {2u, 3u}) EXPECT_EQ(flags[v], kFlagFromBitangent) << "vertex " << v << ": " << frameFlagNames(flags[v]);
  for (std::size_t v : {0u, 1u}) EXPECT_EQ(weldedSmooth[v], glm::vec4(1, 0, 0, 1)) << "vertex " << v;
  for (std::size_t v : {4u, 5u}) EXPECT_EQ(weldedSmooth[v], glm::vec4(-1, 0, 0, -1)) << "vertex " << v;

  // Split (the seam vertices duplicated, one copy per island): nothing cancels, every
  // vertex gets its side's frame, unflagged.
  const std::vector<glm::vec4> t = smoothVertexTangents(mirrorSeam(true), &flags);
  ASSERT_EQ(t.size(), 8u);
  for (std::size_t v : {0u, 1u, 2u, 3u}) {
    EXPECT_EQ(t[v].w, 1.0f) << "vertex " << v;
    EXPECT_EQ(glm::vec3(t[v]), glm::vec3(1, 0, 0)) << "vertex " << v;
  }
  for (std::size_t v : {4u, 5u, 6u, 7u}) {
    EXPECT_EQ(t[v].w, -1.0f) << "vertex " << v;
    EXPECT_EQ(glm::vec3(t[v]), glm::vec3(-1, 0, 0)) << "vertex " << v;
  }
  for (std::size_t v = 0; v < 8; ++v) EXPECT_EQ(flags[v], kFlagNone) << "vertex " << v;
}

// ------------------------------------------------------------ cpu-smooth, robust

// The classic per-vertex Lengyel code the robust smoothVertexTangents must equal to the
// bit where it is well defined.
std::vector<glm::vec4> classicSmooth(const Mesh& mesh) {
  std::vector<glm::dvec3> tan1(mesh.vertexCount(), glm::dvec3(0)), tan2(mesh.vertexCount(), glm::dvec3(0));
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const CornerD a = cornerOf(mesh, tri, 0), b = cornerOf(mesh, tri, 1), c = cornerOf(mesh, tri, 2);
    const TriangleDerivatives<double> d = lengyelTriangle<double>(a.p, b.p, c.p, a.uv, b.uv, c.uv);
    for (int k = 0; k < 3; ++k) {
      tan1[mesh.indices[3 * tri + std::size_t(k)]] += d.sdir;
      tan2[mesh.indices[3 * tri + std::size_t(k)]] += d.tdir;
    }
  }
  std::vector<glm::vec4> out(mesh.vertexCount());
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
    out[v] = glm::vec4(lengyelTangent<double>(glm::normalize(glm::dvec3(mesh.normals[v])), tan1[v], tan2[v]));
  return out;
}

bool finite4(glm::vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

TEST(SmoothRobust, EqualsClassicLengyelOnGoodInput) {
  TorusParams p;
  p.tessS = 48, p.tessT = 24;
  const Mesh m = makeTorus(p);
  std::vector<int> flags;
  const std::vector<glm::vec4> t = smoothVertexTangents(m, &flags);
  const std::vector<glm::vec4> classic = classicSmooth(m);
  for (std::size_t v = 0; v < t.size(); ++v) {
    ASSERT_EQ(flags[v], kFlagNone) << "vertex " << v;
    ASSERT_EQ(t[v], classic[v]) << "vertex " << v;
  }
}

TEST(SmoothRobust, VertexWithOnlyUvDegenerateTrianglesTakesTheFlaggedBasis) {
  // u clamped at 0.5: the vertices right of the clamp see only det = 0 triangles, where
  // the classic code sums 1/0 into NaN. They get the Duff et al. basis vector around N,
  // flagged uv-degenerate + basis-from-normal; the column on the clamp still has good
  // triangles on its left and keeps Lengyel's tangent; nothing is NaN or zero.
  const Mesh m = makeGrid(4, 4, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(std::min(a, 0.5f), b); });
  std::vector<int> flags;
  std::vector<glm::vec3> normals;
  const std::vector<glm::vec4> t = smoothVertexTangents(m, &flags, &normals);
  const std::vector<glm::vec4> classic = classicSmooth(m);
  int fallbacks = 0;
  for (std::size_t v = 0; v < t.size(); ++v) {
    const float a = m.positions[v].x;
    ASSERT_TRUE(finite4(t[v])) << "vertex " << v;
    EXPECT_NEAR(glm::length(glm::vec3(t[v])), 1.0f, 1e-6f) << "vertex " << v;
    EXPECT_NEAR(glm::dot(glm::vec3(t[v]), normals[v]), 0.0f, 1e-6f) << "vertex " << v;
    EXPECT_EQ(normals[v], glm::vec3(0, 0, 1));
    EXPECT_TRUE(std::abs(t[v].w) == 1.0f);
    if (a > 0.5f) {
      ++fallbacks;
      EXPECT_EQ(flags[v], kFlagUvDegenerate | kFlagBasisFromNormal) << "vertex " << v << ": " << frameFlagNames(flags[v]);
      glm::dvec3 b1, b2;
      duffBasis<double>({0, 0, 1}, b1, b2);
      EXPECT_EQ(glm::vec3(t[v]), glm::vec3(b1));
      EXPECT_EQ(t[v].w, 1.0f);
      EXPECT_FALSE(finite4(classic[v])) << "the classic code is NaN here";
    } else {
      EXPECT_EQ(flags[v], kFlagNone) << "vertex " << v;
      EXPECT_NEAR(t[v].x, 1.0f, 1e-6f) << "vertex " << v;
    }
  }
  EXPECT_EQ(fallbacks, 10);
}

TEST(SmoothRobust, CancellingSumsFallBackInsteadOfAZeroTangent) {
  // Two triangles on a shared edge, the second one's u mirrored: at the shared vertices
  // dP/ds sums to the zero vector (classic: normalize(0), NaN). dP/dt still adds up, so
  // the frame is built from it (from-bitangent, w = +1); the unshared vertices keep their
  // own triangle's tangent.
  Mesh m;
  m.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};
  m.texcoords = {{0, 0}, {0, 1}, {1, 0}, {1, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.indices = {0, 2, 1, 0, 1, 3};
  std::vector<int> flags;
  const std::vector<glm::vec4> t = smoothVertexTangents(m, &flags);
  const std::vector<glm::vec4> classic = classicSmooth(m);
  for (std::size_t v : {0u, 1u}) {
    EXPECT_EQ(flags[v], kFlagFromBitangent) << "vertex " << v << ": " << frameFlagNames(flags[v]);
    EXPECT_NEAR(glm::length(glm::vec3(t[v]) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f) << "T = w B x N with B = +y";
    EXPECT_EQ(t[v].w, 1.0f);
    EXPECT_FALSE(finite4(classic[v]));
  }
  EXPECT_EQ(flags[2], kFlagNone);
  EXPECT_EQ(t[2], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(flags[3], kFlagNone);
  EXPECT_EQ(t[3], glm::vec4(-1, 0, 0, -1));
  // Both sums cancelling (u and v mirrored): nothing usable, the basis around N.
  Mesh both;
  both.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  both.texcoords = {{0, 0}, {1, 0}, {0, 1}, {1, 0}, {0, 1}};
  both.normals.assign(5, glm::vec3(0, 0, 1));
  both.indices = {0, 1, 2, 0, 3, 4};  // the second is the first rotated by 180 degrees: dP/ds, dP/dt negated
  const std::vector<glm::vec4> tb = smoothVertexTangents(both, &flags);
  EXPECT_EQ(flags[0], kFlagBasisFromNormal) << frameFlagNames(flags[0]);
  EXPECT_NEAR(glm::length(glm::vec3(tb[0])), 1.0f, 1e-6f);
  EXPECT_NEAR(tb[0].z, 0.0f, 1e-6f);
}

TEST(SmoothRobust, ZeroVertexNormalUsesTheIncidentFaces) {
  Mesh m = makeGrid(2, 2, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(a, b); });
  m.normals[4] = glm::vec3(0);  // the centre vertex
  std::vector<int> flags;
  std::vector<glm::vec3> normals;
  const std::vector<glm::vec4> t = smoothVertexTangents(m, &flags, &normals);
  EXPECT_EQ(flags[4], kFlagFaceNormal);
  EXPECT_EQ(normals[4], glm::vec3(0, 0, 1));
  EXPECT_NEAR(t[4].x, 1.0f, 1e-6f);
  EXPECT_EQ(t[4].w, 1.0f);
  // No normal and no face (every incident triangle of zero area): unperturbed.
  Mesh line;
  line.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  line.texcoords = {{0, 0}, {1, 0}, {0, 1}};
  line.normals.assign(3, glm::vec3(0));
  line.indices = {0, 1, 2};
  const std::vector<glm::vec4> tl = smoothVertexTangents(line, &flags, &normals);
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(flags[v], kFlagUnperturbed);
    EXPECT_EQ(tl[v], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(normals[v], glm::vec3(0, 0, 1));
  }
}

TEST(SmoothRobust, ListedVerticesAreBitIdenticalToTheWholeMesh) {
  // smoothVertexTangentsOf (the fast generator's fallback) on a subset: the same bits and
  // flags as smoothVertexTangents, fallbacks included.
  Mesh m = makeGrid(6, 6, {0, 0, 0}, {1, 0, 0}, {0, 0.7f, 0.7f}, [](float a, float b) { return glm::vec2(std::min(a, 0.5f), b * b); });
  m.normals[9] = glm::vec3(0);
  std::vector<int> flags;
  const std::vector<glm::vec4> all = smoothVertexTangents(m, &flags);
  std::vector<std::uint32_t> some;
  for (std::uint32_t v = 0; v < m.vertexCount(); v += 3) some.push_back(v);
  std::vector<std::uint32_t> scratch(m.vertexCount());
  std::vector<glm::vec4> out(m.vertexCount(), glm::vec4(-7));
  std::vector<int> f(m.vertexCount(), -1);
  smoothVertexTangentsOf(m, some, scratch.data(), out.data(), f.data());
  for (std::uint32_t v : some) {
    EXPECT_EQ(out[v], all[v]) << "vertex " << v;
    EXPECT_EQ(f[v], flags[v]) << "vertex " << v;
  }
  EXPECT_EQ(out[1], glm::vec4(-7)) << "unlisted vertices are left alone";
}

}  // namespace
}  // namespace gsb

namespace gsb {
namespace {

// A draw without texcoords shades with its normals alone, but through interpolated
// tangent-space vectors: a triangle whose corner tangents turn apart shrinks them and
// shades brighter. Across n.z = 0 near n = +-x, Duff's basis per vertex turns by nearly 180
// degrees; flatFrame's one reference per triangle keeps the three tangents together:
// t_i = normalize(b - (b.n_i) n_i) with b.n_0 = 0, so t_0.t_i = sqrt(1 - (b.n_i)^2) >=
// sqrt(1 - |n_i - n_0|^2).
TEST(FlatFrame, ATrianglesThreeCornersTurnTogetherAcrossZeroZ) {
  const glm::dvec3 normals[3] = {glm::normalize(glm::dvec3(1, 0.2, 0.02)), glm::normalize(glm::dvec3(1, 0.2, -0.02)),
                                 glm::normalize(glm::dvec3(1, 0.25, 0.0))};
  glm::dvec3 perVertex[3], flat[3];
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 b2;
    duffBasis<double>(normals[i], perVertex[i], b2);
    const FlatCorner<double> f = flatFrame<double>(normals[i], normals[0]);
    flat[i] = glm::dvec3(f.tangent);
    EXPECT_NEAR(glm::dot(flat[i], normals[i]), 0.0, 1e-15);
    EXPECT_NEAR(glm::length(flat[i]), 1.0, 1e-15);
    EXPECT_EQ(f.tangent.w, 1.0);
  }
  EXPECT_LT(glm::dot(perVertex[0], perVertex[1]), -0.9);  // what the per-vertex rule did
  for (int i = 1; i < 3; ++i) {
    const double d = glm::length(normals[i] - normals[0]);
    EXPECT_GE(glm::dot(flat[0], flat[i]), std::sqrt(1 - d * d) - 1e-15);
  }
  // The light vector in the interpolated frame keeps its length at the centroid.
  const glm::dvec3 light = glm::normalize(glm::dvec3(0.2, 0.5, 0.8));
  glm::dvec3 ts(0.0);
  for (int i = 0; i < 3; ++i) {
    const FlatCorner<double> f = flatFrame<double>(normals[i], normals[0]);
    ts += toTangentSpace(lengyelFrame<double>(f.normal, f.tangent), light) / 3.0;
  }
  EXPECT_GT(glm::length(ts), 0.999);
  // A corner whose normal is the reference's Duff vector falls back to its own basis.
  glm::dvec3 b1, b2;
  duffBasis<double>(glm::dvec3(0, 0, 1), b1, b2);
  const FlatCorner<double> along = flatFrame<double>(b1, glm::dvec3(0, 0, 1));
  EXPECT_NEAR(glm::dot(glm::dvec3(along.tangent), b1), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(glm::dvec3(along.tangent)), 1.0, 1e-15);
}

}  // namespace
}  // namespace gsb
