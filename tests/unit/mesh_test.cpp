// Mesh validation names the offending vertex and attribute.
#include <gtest/gtest.h>

#include <cmath>

#include <gsbump/core/mesh.h>
#include <gsbump/core/tangent_frame.h>

namespace gsb {
namespace {

Mesh quad() {
  return makeGrid(1, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(a, b); });
}

TEST(Mesh, GridIsValid) { EXPECT_TRUE(validateMesh(quad(), "q").isOk()); }

TEST(Mesh, NaNTexcoordIsNamed) {
  Mesh m = quad();
  m.texcoords[2].y = NAN;
  const Status st = validateMesh(m, "q");
  EXPECT_EQ(st.code, ErrorCode::kNonFinite);
  EXPECT_EQ(st.message, "mesh 'q': vertex 2 texcoord is NaN");
  EXPECT_EQ(st.exitCode(), 2);
}

TEST(Mesh, InfPositionIsNamed) {
  Mesh m = quad();
  m.positions[1].x = INFINITY;
  EXPECT_EQ(validateMesh(m, "q").message, "mesh 'q': vertex 1 position is Inf");
}

TEST(Mesh, IndexOutOfRange) {
  Mesh m = quad();
  m.indices[4] = 99;
  const Status st = validateMesh(m, "q");
  EXPECT_EQ(st.code, ErrorCode::kInvalidInput);
  EXPECT_NE(st.message.find("index 4 = 99 is out of range"), std::string::npos) << st.message;
}

TEST(Mesh, MissingTexcoordsAreRefused) {
  Mesh m = quad();
  m.texcoords.clear();
  EXPECT_NE(validateMesh(m, "q").message.find("no texture coordinates"), std::string::npos);
}

TEST(Mesh, BoxFacesAreOrthogonalAndRightHanded) {
  const Mesh b = makeBox({1, 1, 1}, 1);
  EXPECT_EQ(b.triangleCount(), 12u);
  ASSERT_TRUE(validateMesh(b, "box").isOk());
  for (std::size_t t = 0; t < b.triangleCount(); ++t) {
    const glm::vec3 p0 = b.positions[b.indices[3 * t]], p1 = b.positions[b.indices[3 * t + 1]], p2 = b.positions[b.indices[3 * t + 2]];
    const glm::vec3 n = b.normals[b.indices[3 * t]];
    EXPECT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), n), 0.0f) << "face winding must match the outward normal";
    EXPECT_GT(glm::dot(p0, n), 0.0f) << "normal must point outward";
    // Orthogonal: each face's dP/du, dP/dv and N are mutually perpendicular (exactly: the
    // box is axis-aligned with half-extent 1), and N is one of the six axis directions.
    const TriangleDerivatives<double> d = lengyelTriangle<double>(glm::dvec3(p0), glm::dvec3(p1), glm::dvec3(p2),
                                                                  glm::dvec2(b.texcoords[b.indices[3 * t]]),
                                                                  glm::dvec2(b.texcoords[b.indices[3 * t + 1]]),
                                                                  glm::dvec2(b.texcoords[b.indices[3 * t + 2]]));
    const glm::dvec3 nd(n);
    EXPECT_EQ(glm::dot(d.sdir, d.tdir), 0.0) << "triangle " << t;
    EXPECT_EQ(glm::dot(d.sdir, nd), 0.0) << "triangle " << t;
    EXPECT_EQ(glm::dot(d.tdir, nd), 0.0) << "triangle " << t;
    EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << "triangle " << t << ": not an axis direction";
    // Right-handed: (dP/du, dP/dv, N) has a positive triple product, so no face is a
    // mirrored chart and every corner tangent has w = +1.
    EXPECT_GT(glm::dot(glm::cross(d.sdir, d.tdir), nd), 0.0) << "triangle " << t;
  }
  for (const glm::vec4& c : cornerTangents(b)) EXPECT_EQ(c.w, 1.0f);
  // The six faces point six different ways.
  int axes = 0;
  for (std::size_t t = 0; t < b.triangleCount(); t += 2) {
    const glm::vec3 n = b.normals[b.indices[3 * t]];
    axes |= 1 << (n.x > 0.5f ? 0 : n.x < -0.5f ? 1 : n.y > 0.5f ? 2 : n.y < -0.5f ? 3 : n.z > 0.5f ? 4 : 5);
  }
  EXPECT_EQ(axes, 63);
}

}  // namespace
}  // namespace gsb
