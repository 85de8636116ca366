// Displacement mapping on the CPU: the bilinear height sample, the displaced mesh, the
// scenes' displaced variants and their input errors, and the shadow frustum.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scene/displacement.h"
#include "scene/scene.h"

namespace gsb {
namespace {

std::shared_ptr<const ImageF> twoByTwo() {
  auto h = std::make_shared<ImageF>(2, 2, 1);
  h->at(0, 0, 0) = 0.0f, h->at(1, 0, 0) = 1.0f, h->at(0, 1, 0) = 0.5f, h->at(1, 1, 0) = 0.25f;
  return h;
}

TEST(Displacement, SampleHeightHitsTexelCentresExactly) {
  const auto h = twoByTwo();
  EXPECT_EQ(sampleHeight(*h, {0.25f, 0.25f}), 0.0f);
  EXPECT_EQ(sampleHeight(*h, {0.75f, 0.25f}), 1.0f);
  EXPECT_EQ(sampleHeight(*h, {0.25f, 0.75f}), 0.5f);
  EXPECT_EQ(sampleHeight(*h, {0.75f, 0.75f}), 0.25f);
}

TEST(Displacement, SampleHeightIsBilinearAndRepeats) {
  const auto h = twoByTwo();
  // Halfway between the four centres: their mean.
  EXPECT_FLOAT_EQ(sampleHeight(*h, {0.5f, 0.5f}), (0.0f + 1.0f + 0.5f + 0.25f) / 4.0f);
  // u = 0 is halfway between texel 1 (wrapped from -1) and texel 0 of the bottom row.
  EXPECT_FLOAT_EQ(sampleHeight(*h, {0.0f, 0.25f}), 0.5f);
  // One whole repeat away: the same value, GL_REPEAT.
  EXPECT_EQ(sampleHeight(*h, {1.75f, -0.75f}), sampleHeight(*h, {0.75f, 0.25f}));
}

TEST(Displacement, MovesAlongTheStoredNormal) {
  auto one = std::make_shared<ImageF>(4, 4, 1);
  for (float& v : one->data) v = 1.0f;
  const glm::vec3 p = displacedPosition({1, 2, 3}, {0, 0.6f, 0.8f}, {0.3f, 0.9f}, *one, 0.5f);
  EXPECT_FLOAT_EQ(p.x, 1.0f);
  EXPECT_FLOAT_EQ(p.y, 2.3f);
  EXPECT_FLOAT_EQ(p.z, 3.4f);
}

TEST(Displacement, MeshIsDeindexedWithFaceNormals) {
  auto flat = std::make_shared<ImageF>(8, 8, 1);
  for (float& v : flat->data) v = 0.5f;
  const Mesh base = makeGrid(3, 2, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, [](float a, float b) { return glm::vec2(a, b); });
  const Mesh m = displaceMesh(base, {flat, 0.2f});
  ASSERT_EQ(m.vertexCount(), base.indices.size());
  for (std::size_t c = 0; c < m.indices.size(); ++c) {
    EXPECT_EQ(m.indices[c], c);
    EXPECT_FLOAT_EQ(m.positions[c].z, 0.1f);  // constant height: the plane moves by 0.2 * 0.5
    const glm::vec3 n = glm::normalize(m.normals[c]);
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);  // a flat displaced plane keeps its normal
  }
}

TEST(Displacement, FaceNormalFollowsTheDisplacedSlope) {
  // Height rising along u: the displaced wall tilts, its face normals lean towards -x.
  auto ramp = std::make_shared<ImageF>(64, 1, 1);
  for (int x = 0; x < 64; ++x) ramp->at(x, 0, 0) = float(x) / 63.0f;
  const Mesh base = makeGrid(16, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(0.2f + 0.6f * a, b); });
  const Mesh m = displaceMesh(base, {ramp, 0.3f});
  for (const glm::vec3& n : m.normals) EXPECT_LT(n.x, 0.0f);
}

TEST(Displacement, ScenesHaveDisplacedVariants) {
  for (const char* name : {"brick-wall", "two-planes", "torus"}) {
    SceneOptions o;
    o.displace = 0.02f;
    o.tess = glm::ivec2(8, 8);
    auto s = buildScene(name, o);
    ASSERT_TRUE(s.isOk()) << s.status().message;
    EXPECT_TRUE(s->features & kFeatureDisplace);
    EXPECT_FALSE(s->features & kFeatureNormalMap) << "the height map is geometry now; the normal map only with --detail-bump";
    EXPECT_FALSE(s->features & kFeatureShadow);
    EXPECT_EQ(s->name, std::string(name) + "-displaced");
    o.detailBump = true;
    o.shadows = true;
    auto d = buildScene(name, o);
    ASSERT_TRUE(d.isOk());
    EXPECT_TRUE(d->features & kFeatureNormalMap);
    EXPECT_TRUE(d->features & kFeatureShadow);
    const Scene surf = surfaceScene(d.value());
    EXPECT_FALSE(surf.displacement);
    EXPECT_FALSE(surf.features & kFeatureDisplace);
    EXPECT_EQ(surf.meshes[0].vertexCount(), d->meshes[0].indices.size());
  }
}

TEST(Displacement, BadInputIsAUsageError) {
  const auto expectUsage = [](const std::string& scene, SceneOptions o, const std::string& needle) {
    auto s = buildScene(scene, o);
    ASSERT_FALSE(s.isOk()) << scene;
    EXPECT_EQ(s.status().code, ErrorCode::kUsage);
    EXPECT_EQ(s.status().exitCode(), 2);
    EXPECT_NE(s.status().message.find(needle), std::string::npos) << s.status().message;
  };
  SceneOptions o;
  o.displace = std::numeric_limits<float>::quiet_NaN();
  expectUsage("brick-wall", o, "finite");
  o.displace = std::numeric_limits<float>::infinity();
  expectUsage("torus", o, "finite");
  o.displace = 0.1f;
  expectUsage("instances", o, "no displaced variant");
  expectUsage("sheared", o, "no displaced variant");
  o.tess = glm::ivec2(4096, 4096);  // 33.5M triangles
  expectUsage("brick-wall", o, "limit of 4194304");
  o.tess = glm::ivec2(1449, 1449);  // two-planes: 4 * 1449^2 = 8.4M
  expectUsage("two-planes", o, "limit");
  SceneOptions d;
  d.detailBump = true;
  expectUsage("brick-wall", d, "--detail-bump needs --displace");
}

TEST(Displacement, TriangleLimitIsInclusive) {
  SceneOptions o;
  o.displace = 0.01f;
  o.tess = glm::ivec2(2048, 1024);  // exactly 2^22 triangles: allowed
  EXPECT_EQ(2u * 2048u * 1024u, kMaxDisplacedTriangles);
  const Result<Scene> atLimit = buildScene("brick-wall", o);
  ASSERT_TRUE(atLimit.isOk()) << atLimit.status().message;
  EXPECT_EQ(atLimit->meshes[0].triangleCount(), kMaxDisplacedTriangles);
  o.tess = glm::ivec2(2048, 1025);
  const Result<Scene> over = buildScene("brick-wall", o);
  EXPECT_FALSE(over.isOk());
  EXPECT_NE(over.status().message.find("more than the limit of 4194304"), std::string::npos) << over.status().message;
}

// Every scene's light lies outside its geometry's bounds in the light's view, so the
// frustum must hold every vertex (clip |x|, |y|, |z| <= w).
TEST(Shadow, FrustumHoldsEveryVertex) {
  for (const char* name : {"brick-wall", "two-planes", "torus", "instances", "sheared"}) {
    SceneOptions o;
    o.shadows = true;
    auto s = buildScene(name, o);
    ASSERT_TRUE(s.isOk());
    const glm::mat4 vp = shadowViewProjection(s.value());
    for (const Draw& d : s->draws)
      for (const glm::vec3& p : s->meshes[std::size_t(d.mesh)].positions) {
        const glm::vec4 c = vp * d.model * glm::vec4(p, 1.0f);
        ASSERT_GT(c.w, 0.0f) << name;
        for (int k = 0; k < 3; ++k) {
          EXPECT_LE(std::abs(c[k] / c.w), 1.0f) << name << " axis " << k;
        }
      }
  }
}

}  // namespace
}  // namespace gsb
