// Scenes: every one builds, and each one has the property it exists to show.
#include <gtest/gtest.h>

#include <gsbump/core/tangent_frame.h>
#include "scene/scene.h"

namespace gsb {
namespace {

Scene build(const std::string& name, SceneOptions o = {}) {
  auto s = buildScene(name, o);
  EXPECT_TRUE(s.isOk()) << s.status().message;
  return s.isOk() ? s.value() : Scene{};
}

TEST(Scenes, EveryCatalogSceneBuildsAndValidates) {
  for (const SceneInfo& i : sceneCatalog()) {
    const Scene s = build(i.name);
    EXPECT_EQ(s.name, i.name);
    EXPECT_TRUE(validateScene(s).isOk());
    EXPECT_FALSE(s.draws.empty());
  }
}

TEST(Scenes, UnknownSceneListsTheKnownOnes) {
  auto s = buildScene("nope", {});
  ASSERT_FALSE(s.isOk());
  EXPECT_EQ(s.status().code, ErrorCode::kUsage);
  EXPECT_NE(s.status().message.find("unknown scene 'nope' (known: brick-wall"), std::string::npos);
}

TEST(Scenes, TwoPlanesFloorFrameRotatesTheLightIntoTextureSpace) {
  // The floor (normal +Y) must map the light above it to +z in tangent space, as the
  // wall (normal +Z) does: the normal map expects +z out of the surface.
  const Scene s = build("two-planes");
  const Mesh& m = s.meshes[0];
  const std::vector<glm::vec4> t = cornerTangents(m);
  bool sawFloor = false;
  for (std::size_t c = 0; c < m.indices.size(); ++c) {
    const glm::vec3 n = m.normals[m.indices[c]];
    if (n.y < 0.99f) continue;
    sawFloor = true;
    const FrameRows<double> f = lengyelFrame<double>(glm::dvec3(n), glm::dvec4(t[c]));
    const glm::dvec3 l = toTangentSpace(f, glm::dvec3(s.lights[0].position) - glm::dvec3(m.positions[m.indices[c]]));
    EXPECT_GT(l.z, 0.0);
    EXPECT_NEAR(f.t.x, 1.0, 1e-7);   // u runs along +x
    EXPECT_NEAR(f.b.z, -1.0, 1e-7);  // v runs along -z
  }
  EXPECT_TRUE(sawFloor);
}

TEST(Scenes, ShearedIsMirroredOnOneHalfAndShearedEverywhere) {
  const Scene s = build("sheared");
  const Mesh& m = s.meshes[0];
  const std::vector<glm::vec4> t = cornerTangents(m);
  int neg = 0, pos = 0;
  for (const glm::vec4& c : t) (c.w < 0 ? neg : pos)++;
  EXPECT_EQ(neg, pos);
  // One half: exactly the triangles right of x = 0 are mirrored (w = -1).
  for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
    float cx = 0;
    for (int k = 0; k < 3; ++k) cx += m.positions[m.indices[3 * tri + std::size_t(k)]].x;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(t[3 * tri + std::size_t(k)].w, cx > 0 ? -1.0f : 1.0f) << "triangle " << tri;
  }
  const ConventionDifference d = kilgardVersusLengyel(m);
  EXPECT_GT(d.meanTangentDeg, 30.9);  // every corner: atan(0.6) = 30.96 degrees
  EXPECT_LT(d.maxTangentDeg, 31.0);
}

TEST(Scenes, TorusUsesTheMirroredChart) {
  const Scene s = build("torus");
  ASSERT_TRUE(s.torus.has_value());
  for (const glm::vec4& c : cornerTangents(s.meshes[0])) ASSERT_EQ(c.w, -1.0f);
}

TEST(Scenes, FeatureBitsSayWhatTheSceneNeeds) {
  EXPECT_TRUE(build("brick-wall").features & kFeatureSpecular);
  EXPECT_FALSE(build("instances").features & kFeatureSpecular);
  EXPECT_FALSE(build("torus").features & kFeatureBaseTexture);
  EXPECT_EQ(lightCountOf(build("torus").features), 2);
  EXPECT_EQ(lightCountOf(build("brick-wall").features), 1);
}

TEST(Scenes, InstancesDrawOneMeshWithTwoMaterials) {
  const Scene s = build("instances");
  ASSERT_EQ(s.draws.size(), 2u);
  EXPECT_EQ(s.draws[0].mesh, s.draws[1].mesh);
  EXPECT_NE(s.materials[std::size_t(s.draws[0].material)].normalMap, s.materials[std::size_t(s.draws[1].material)].normalMap);
}

TEST(Scenes, TessellationIsCheckedAndApplied) {
  SceneOptions o;
  o.tess = glm::ivec2(10, 6);
  EXPECT_EQ(build("torus", o).meshes[0].triangleCount(), 2u * 10u * 6u);
  o.tess = glm::ivec2(0, 6);
  EXPECT_EQ(buildScene("torus", o).status().code, ErrorCode::kUsage);
  o.tess = glm::ivec2(2, 2);
  EXPECT_EQ(buildScene("instances", o).status().code, ErrorCode::kUsage);
}

TEST(Scenes, AnalyticPathOnlyWhereTheSceneHasAFrame) {
  EXPECT_TRUE(pathAvailable(build("torus"), Path::kAnalytic).isOk());
  EXPECT_EQ(pathAvailable(build("brick-wall"), Path::kAnalytic).code, ErrorCode::kUsage);
}

TEST(Scenes, NonRigidModelMatrixIsRefused) {
  Scene s = build("instances");
  s.draws[0].model[0][0] *= 2.0f;  // non-uniform scale would break the object-space lighting
  EXPECT_EQ(validateScene(s).code, ErrorCode::kInvalidInput);
}

}  // namespace
}  // namespace gsb
