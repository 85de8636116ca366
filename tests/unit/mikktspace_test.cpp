// core/mikktspace.h beyond the agreement with the reference (tests/mikktspace): welding
// by attributes, the handedness split, the default frame and non-finite input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <gsbump/core/mesh.h>
#include <gsbump/core/mikktspace.h>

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

}  // namespace
}  // namespace gsb
