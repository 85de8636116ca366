// Mesh validation names the offending vertex and attribute.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh.h"

namespace gsb {
namespace {

Mesh quad() { return makeGrid(1, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(a, b); }); }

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
  }
}

}  // namespace
}  // namespace gsb
