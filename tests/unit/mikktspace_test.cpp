// core/mikktspace.h beyond the agreement with the reference (tests/mikktspace): welding
// by attributes, the handedness split, the default frame and non-finite input; the same
// output bit for bit for every thread count and through MeshViews of other layouts, and
// the view entry point's precondition errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gsbump/core/mesh.h>
#include <gsbump/core/mesh_view.h>
#include <gsbump/core/mikktspace.h>
#include <gsbump/core/torus.h>
#include "core/mikktspace_fault.h"

namespace gsb {
namespace {

Mesh mirroredStrip() {
  // Two quads sharing the column x = 1; u mirrored about it, so the shared vertices
  // carry two frames of opposite handedness.
  return makeGrid(2, 1, glm::vec3(0), glm::vec3(2, 0, 0), glm::vec3(0, 1, 0),
                  [](float a, float b) { return glm::vec2(std::fabs(2 * a - 1), b); });
}

Mesh deindexed(const Mesh& m) {
  Mesh d;
  for (std::uint32_t i : m.indices) {
    d.indices.push_back(std::uint32_t(d.positions.size()));
    d.positions.push_back(m.positions[i]), d.normals.push_back(m.normals[i]), d.texcoords.push_back(m.texcoords[i]);
  }
  return d;
}

TEST(Mikktspace, WeldingIsByAttributesNotByIndex) {
  const Mesh m = mirroredStrip();
  const std::vector<glm::vec4> a = mikkTangents(m), b = mikkTangents(deindexed(m));
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec4)), 0);
}

TEST(Mikktspace, MirrorSeamSplitsTheVertexByHandedness) {
  const Mesh m = mirroredStrip();
  const std::vector<glm::vec4> t = mikkTangents(m);
  for (std::size_t c = 0; c < t.size(); ++c) {
    const float u = m.positions[m.indices[c]].x;
    const bool left = c < 6;  // the first quad's two triangles: u = 1 - x, mirrored
    EXPECT_EQ(t[c].w, left ? -1.0f : 1.0f) << c;
    // dP/ds points along -x on the mirrored left chart and +x on the right one.
    EXPECT_NEAR(t[c].x, left ? -1.0f : 1.0f, 1e-6f) << "corner " << c << " at x = " << u;
  }
}

TEST(Mikktspace, UvDegenerateMeshGetsTheDefaultFrameAndNonFiniteInputNoCrash) {
  Mesh m = mirroredStrip();
  for (glm::vec2& uv : m.texcoords) uv = glm::vec2(0.5f);
  std::vector<std::uint8_t> flags;
  const std::vector<glm::vec4> t = mikkTangents(m, &flags);
  for (std::size_t c = 0; c < t.size(); ++c) {
    EXPECT_EQ(t[c], glm::vec4(1, 0, 0, -1)) << c;
    EXPECT_EQ(flags[c] & kMikkDefault, kMikkDefault) << c;
  }
  m = mirroredStrip();
  m.positions[1].x = std::numeric_limits<float>::quiet_NaN();
  m.normals[2] = glm::vec3(0.0f);
  m.texcoords[3].y = std::numeric_limits<float>::infinity();
  MikkWorkspace w;
  std::vector<glm::vec4> out(m.indices.size());
  const MikkStats st = mikkTangents(m, out, w);
  EXPECT_GT(st.weldedVertices, m.vertexCount() - 1);  // the NaN vertex's corners are not welded
  for (const glm::vec4& v : out) EXPECT_TRUE(std::fabs(v.w) == 1.0f);
}

// Everything one call returns, for bit-for-bit comparison.
struct MikkRun {
  std::vector<glm::vec4> out;
  std::vector<std::uint8_t> flags;
  std::vector<MikkExtras> extras;
  std::vector<std::uint32_t> weld;
  MikkStats st;
};

MikkRun runMesh(const Mesh& m, bool withExtras, unsigned threads, MikkFault fault = MikkFault::kNone) {
  MikkRun r;
  const std::size_t c = m.indices.size();
  r.out.resize(c), r.flags.resize(c), r.extras.resize(withExtras ? c : 0), r.weld.resize(withExtras ? c : 0);
  MikkWorkspace w;
  r.st = mikkTangentsWithFault(m, r.out, w, r.flags, r.extras, r.weld, fault, threads);
  return r;
}

void expectSame(const MikkRun& a, const MikkRun& b, const char* what) {
  ASSERT_EQ(a.out.size(), b.out.size()) << what;
  EXPECT_TRUE(a.out.empty() || std::memcmp(a.out.data(), b.out.data(), a.out.size() * sizeof(glm::vec4)) == 0) << what;
  EXPECT_EQ(a.flags, b.flags) << what;
  ASSERT_EQ(a.extras.size(), b.extras.size()) << what;
  EXPECT_TRUE(a.extras.empty() || std::memcmp(a.extras.data(), b.extras.data(), a.extras.size() * sizeof(MikkExtras)) == 0) << what;
  EXPECT_EQ(a.weld, b.weld) << what;
  EXPECT_EQ(a.st.weldedVertices, b.st.weldedVertices) << what;
  EXPECT_EQ(a.st.groups, b.st.groups) << what;
  EXPECT_EQ(a.st.degenerateTriangles, b.st.degenerateTriangles) << what;
  EXPECT_EQ(a.st.defaultCorners, b.st.defaultCorners) << what;
  EXPECT_EQ(a.st.pairwiseGroups, b.st.pairwiseGroups) << what;
}

// A grid of 2 * 160 * 160 triangles (large enough that 8 threads each get a range of both
// parallel steps) with every kind of trouble: u mirrored in bands, UV-collapsed patches,
// index-collapsed, doubled and reversed triangles, unwelded duplicates, perturbed normals
// and one NaN vertex.
Mesh troubledGrid() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  Mesh m = makeGrid(160, 160, glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), [](float a, float b) {
    if (a > 0.3f && a < 0.35f && b > 0.5f && b < 0.6f) return glm::vec2(0.25f);  // UV-degenerate patch
    const float band = std::floor(a * 8.0f);
    return glm::vec2(std::fmod(band, 2.0f) == 0.0f ? a : -a, b);  // mirrored bands
  });
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    m.positions[v].z = 0.1f * std::sin(9.0f * m.positions[v].x) * std::cos(7.0f * m.positions[v].y);
    if (u01(rng) < 0.3f) m.normals[v] = glm::normalize(m.normals[v] + glm::vec3(0.3f * u01(rng), 0.2f * u01(rng), 0.0f));
  }
  const std::size_t tris = m.triangleCount();
  for (std::size_t f = 0; f < tris; ++f) {
    const float r = u01(rng);
    if (r < 0.05f) {
      const std::uint32_t v = m.indices[3 * f];
      m.positions.push_back(m.positions[v]), m.normals.push_back(m.normals[v]), m.texcoords.push_back(m.texcoords[v]);
      m.indices[3 * f] = std::uint32_t(m.positions.size() - 1);
    } else if (r < 0.07f) {
      m.indices[3 * f + 1] = m.indices[3 * f];
    } else if (r < 0.09f) {
      m.indices.insert(m.indices.end(), {m.indices[3 * f], m.indices[3 * f + 2], m.indices[3 * f + 1]});
    }
  }
  m.positions[12345].y = std::numeric_limits<float>::quiet_NaN();
  return m;
}

Mesh torus(int tessS, int tessT) {
  TorusParams p;
  p.tessS = tessS, p.tessT = tessT;
  return makeTorus(p);
}

TEST(Mikktspace, EveryThreadCountGivesTheSameOutputBitForBit) {
  const Mesh meshes[] = {torus(320, 160), troubledGrid()};
  for (const Mesh& m : meshes)
    for (bool withExtras : {false, true})
      for (MikkFault fault : {MikkFault::kNone, MikkFault::kNoHandednessSplit}) {
        const MikkRun one = runMesh(m, withExtras, 1, fault);
        EXPECT_GT(one.st.groups, 0u);
        for (unsigned threads : {2u, 3u, 8u, 0u}) {
          SCOPED_TRACE(testing::Message() << m.triangleCount() << " triangles, extras " << withExtras << ", threads " << threads);
          expectSame(one, runMesh(m, withExtras, threads, fault), "threads");
        }
      }
}

// The caller's own layouts: one interleaved buffer (position, normal, texcoord, a pad
// float: stride 36) with 16-bit indices, and a triangle list without indices; each gives
// what the Mesh gives (the triangle list: what the de-indexed Mesh gives).
TEST(Mikktspace, MeshViewsOfOtherLayoutsGiveTheMeshOutput) {
  const Mesh m = torus(64, 32);
  ASSERT_LT(m.vertexCount(), 65536u);
  std::vector<float> inter;
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    const glm::vec3 p = m.positions[v], n = m.normals[v];
    const glm::vec2 t = m.texcoords[v];
    inter.insert(inter.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y, 0.0f});
  }
  std::vector<std::uint16_t> idx16(m.indices.begin(), m.indices.end());
  MeshView view;
  view.positions = inter.data(), view.normals = inter.data() + 3, view.texcoords = inter.data() + 6;
  view.positionStride = view.normalStride = view.texcoordStride = 9 * sizeof(float);
  view.vertexCount = m.vertexCount();
  view.indices = idx16.data(), view.indexType = IndexType::kUint16, view.indexCount = idx16.size();
  for (bool withExtras : {false, true})
    for (unsigned threads : {1u, 2u}) {
      const MikkRun want = runMesh(m, withExtras, threads);
      MikkRun got;
      const std::size_t c = m.indices.size();
      got.out.resize(c), got.flags.resize(c), got.extras.resize(withExtras ? c : 0), got.weld.resize(withExtras ? c : 0);
      MikkWorkspace w;
      Result<MikkStats> r = mikkTangents(view, got.out, w, got.flags, got.extras, got.weld, threads);
      ASSERT_TRUE(r.isOk()) << r.status().message;
      got.st = r.value();
      expectSame(want, got, "interleaved, 16-bit indices");
    }
  const Mesh list = deindexed(m);
  MeshView flat;
  flat.positions = list.positions.data(), flat.normals = list.normals.data(), flat.texcoords = list.texcoords.data();
  flat.vertexCount = list.vertexCount();
  const MikkRun want = runMesh(list, true, 1);
  MikkRun got;
  got.out.resize(want.out.size()), got.flags.resize(want.out.size()), got.extras.resize(want.out.size()), got.weld.resize(want.out.size());
  MikkWorkspace w;
  Result<MikkStats> r = mikkTangents(flat, got.out, w, got.flags, got.extras, got.weld);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  got.st = r.value();
  expectSame(want, got, "triangle list");
}

TEST(Mikktspace, MeshViewEntryNamesTheFirstFailedPrecondition) {
  const Mesh m = mirroredStrip();
  const MeshView view = viewOf(m);
  MikkWorkspace w;
  std::vector<glm::vec4> out(m.indices.size());
  std::vector<std::uint8_t> flags(m.indices.size());
  std::vector<glm::vec4> shortOut(m.indices.size() - 1, glm::vec4(7.0f));
  Result<MikkStats> r = mikkTangents(view, shortOut, w);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().code, ErrorCode::kInvalidInput);
  EXPECT_EQ(r.status().message, "mikkTangents: out has 11 entries, not 12 (3 per triangle)");
  EXPECT_EQ(shortOut[0], glm::vec4(7.0f));  // nothing written
  std::vector<std::uint8_t> shortFlags(3);
  r = mikkTangents(view, out, w, shortFlags);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().message, "mikkTangents: flags has 3 entries, not 12 (3 per triangle)");
  std::vector<MikkExtras> extras(13);
  r = mikkTangents(view, out, w, flags, extras);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().message, "mikkTangents: extras has 13 entries, not 12 (3 per triangle)");
  std::vector<std::uint32_t> weld(1);
  r = mikkTangents(view, out, w, flags, {}, weld);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().message, "mikkTangents: weld has 1 entries, not 12 (3 per triangle)");
  MeshView noNormals = view;
  noNormals.normals = nullptr;
  r = mikkTangents(noNormals, out, w);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().message, "mesh view: normals is null");
  MeshView badIndex = view;
  std::vector<std::uint32_t> idx = m.indices;
  idx[4] = 99;
  badIndex.indices = idx.data();
  r = mikkTangents(badIndex, out, w);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().message, "mesh view: index 4 is 99, not below vertexCount 6");
  r = mikkTangents(view, out, w, flags);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  EXPECT_EQ(r.value().groups, mikkTangents(m, out, w, flags).groups);
}

}  // namespace
}  // namespace gsb
