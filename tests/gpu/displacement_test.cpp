// Displacement mapping and shadows on the GPU: the vertex stage displaces to the bit
// what the CPU displaces, the displaced scenes pass the equivalence checks, a fault in
// the GPU displacement is caught, shadows appear only where the geometry can cast
// them, and no scene pays for a feature it did not ask for.
#include <gtest/gtest.h>

#include "check/comparison.h"
#include "gpu_fixture.h"
#include "scene/displacement.h"

namespace gsb {
namespace {

SceneOptions displaced(float amount, glm::ivec2 tess, bool shadows = false) {
  SceneOptions o;
  o.displace = amount;
  o.tess = tess;
  o.shadows = shadows;
  return o;
}

std::size_t mismatchedCorners(const std::vector<std::vector<CapturedCorner>>& cap, const Scene& s) {
  std::size_t bad = 0;
  for (std::size_t d = 0; d < cap.size(); ++d) {
    const Mesh m = displaceMesh(s.meshes[std::size_t(s.draws[d].mesh)], *s.displacement);
    EXPECT_EQ(cap[d].size(), m.vertexCount());
    for (std::size_t c = 0; c < cap[d].size() && c < m.vertexCount(); ++c) bad += cap[d][c].position == m.positions[c] ? 0 : 1;
  }
  return bad;
}

TEST_F(GpuTest, GpuDisplacementIsBitEqualToTheCpu) {
  for (const char* name : {"brick-wall", "two-planes", "torus"}) {
    const Scene s = scene(name, displaced(0.07f, {37, 23}));
    for (Path p : {Path::kGs, Path::kGsKilgard}) {
      auto cap = renderer_->captureFrames(s, p);
      ASSERT_TRUE(cap.isOk()) << cap.status().message;
      EXPECT_EQ(mismatchedCorners(cap.value(), s), 0u) << name << " " << pathName(p);
    }
  }
}

TEST_F(GpuTest, DisplacementFaultIsCaught) {
  // An irregular tessellation: on a 32x32 grid every vertex sits on a texel edge, where
  // the flat brick faces hide a half-texel shift.
  const Scene s = scene("brick-wall", displaced(0.05f, {37, 23}));
  auto cap = renderer_->captureFrames(s, Path::kGs, {Fault::kDisplaceNoHalfTexel});
  ASSERT_TRUE(cap.isOk()) << cap.status().message;
  EXPECT_GT(mismatchedCorners(cap.value(), s), s.meshes[0].indices.size() / 10);
  ComparisonOptions o;
  o.fault = Fault::kDisplaceNoHalfTexel;
  auto r = runComparison(*renderer_, s, 96, 96, o);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  const BudgetCheck* pos = findCheck(r.value(), "positions:gs");
  ASSERT_NE(pos, nullptr);
  EXPECT_FALSE(pos->pass());
  EXPECT_FALSE(r->pass());
}

TEST_F(GpuTest, DisplacedScenesPassTheEquivalenceChecks) {
  for (const char* name : {"brick-wall", "two-planes", "torus"}) {
    const Scene s = scene(name, displaced(0.05f, std::string(name) == "torus" ? glm::ivec2(96, 48) : glm::ivec2(48, 48)));
    auto r = runComparison(*renderer_, s, 128, 128);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    for (const char* check : {"positions:gs", "frames:gs", "pixels:gs:cpu", "pixels:gs:reference", "frames:gs-kilgard"}) {
      const BudgetCheck* c = findCheck(r.value(), check);
      ASSERT_NE(c, nullptr) << name << " " << check;
      EXPECT_TRUE(c->pass()) << name << " " << check << " max/budget " << c->maxErrorOverBudget();
    }
    // Not vacuous: the displaced surface is not the flat one.
    const Scene flat = scene(name, [&] {
      SceneOptions o;
      o.tess = displaced(0, {48, 48}).tess;
      return o;
    }());
    auto img = renderer_->render(s, Path::kGs, 128, 128), base = renderer_->render(flat, Path::kGs, 128, 128);
    ASSERT_TRUE(img.isOk() && base.isOk());
    EXPECT_GT(compareImages(img.value(), base.value(), 0.01).pixelsOverTolerance, 100);
  }
}

TEST_F(GpuTest, DisplacedScenesWithShadowsKeepGsEqualToCpu) {
  const Scene s = scene("brick-wall", displaced(0.05f, {64, 64}, true));
  auto r = runComparison(*renderer_, s, 128, 128);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  const BudgetCheck* c = findCheck(r.value(), "pixels:gs:cpu");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->pass()) << c->maxErrorOverBudget();
  EXPECT_EQ(findCheck(r.value(), "pixels:gs:reference"), nullptr);
  EXPECT_EQ(findCheck(r.value(), "pixels:up:reference"), nullptr);
  // One reference check per captured method (gs, gs-kilgard, up, compute), each said, not silently dropped.
  EXPECT_EQ(r->skippedChecks.size(), 4u);
}

// Pixels darker with the shadow map than without it, among those the surface covers.
std::int64_t shadowedPixels(Renderer& r, const std::string& name, SceneOptions o, Path p) {
  o.shadows = false;
  const Scene plain = buildScene(name, o).value();
  o.shadows = true;
  const Scene lit = buildScene(name, o).value();
  auto a = r.render(plain, p, 192, 192), b = r.render(lit, p, 192, 192);
  EXPECT_TRUE(a.isOk() && b.isOk());
  return compareImages(a.value(), b.value(), 0.01).pixelsOverTolerance;
}

TEST_F(GpuTest, BumpMappedSurfaceCastsNoShadowDisplacedOneDoes) {
  // The lecture's point: bump-mapped normals do not change the geometry, so the flat
  // wall cannot shadow itself; the displaced wall's bricks shadow the mortar.
  for (Path p : {Path::kGs, Path::kCpu}) {
    SceneOptions bump;
    bump.tess = glm::ivec2(64, 64);
    const Scene plain = scene("brick-wall", bump);
    bump.shadows = true;
    const Scene lit = scene("brick-wall", bump);
    auto a = renderer_->render(plain, p, 192, 192), b = renderer_->render(lit, p, 192, 192);
    ASSERT_TRUE(a.isOk() && b.isOk());
    EXPECT_EQ(compareImages(a.value(), b.value(), 0.0).pixelsOverTolerance, 0) << "a lit plane must not shadow itself (acne)";
    // At least 1% of the image (the wall covers about 60% of it; 1.7% measured).
    EXPECT_GT(shadowedPixels(*renderer_, "brick-wall", displaced(0.05f, {64, 64}), p), 192 * 192 / 100) << pathName(p);
  }
}

TEST_F(GpuTest, ScenesCompileOnlyWhatTheyAskFor) {
  const auto program = [&](const Scene& s, Path p) {
    auto prog = renderer_->programs().get(Renderer::variantFor(s, p));
    EXPECT_TRUE(prog.isOk());
    return prog.value();
  };
  const Scene plain = scene("brick-wall"), disp = scene("brick-wall", displaced(0.05f, {16, 16}));
  // No height-map sampling, no shadow lookup, in a scene that asks for neither.
  for (Path p : {Path::kGs, Path::kCpu}) {
    EXPECT_EQ(program(plain, p)->uniform("u_heightMap"), -1);
    EXPECT_EQ(program(plain, p)->uniform("u_shadowMap"), -1);
  }
  // The gs vertex stage displaces; the cpu path's does not (the CPU displaced its mesh).
  EXPECT_GE(program(disp, Path::kGs)->uniform("u_heightMap"), 0);
  EXPECT_EQ(program(disp, Path::kCpu)->uniform("u_heightMap"), -1);
  for (const std::string& d : vertexDefines(Renderer::variantFor(disp, Path::kCpu))) EXPECT_NE(d, "GSB_DISPLACE");
  // No shadow pass is compiled until a scene with shadows is drawn.
  ASSERT_TRUE(renderer_->render(disp, Path::kGs, 32, 32).isOk());
  ASSERT_TRUE(renderer_->render(plain, Path::kCpu, 32, 32).isOk());
  EXPECT_FALSE(renderer_->programs().has({Setup::kShadowDepth, kFeatureDisplace}));
  EXPECT_FALSE(renderer_->programs().has({Setup::kShadowDepth, 0}));
  const Scene shadowed = scene("brick-wall", displaced(0.05f, {16, 16}, true));
  ASSERT_TRUE(renderer_->render(shadowed, Path::kGs, 32, 32).isOk());
  EXPECT_TRUE(renderer_->programs().has({Setup::kShadowDepth, kFeatureDisplace}));
  EXPECT_GE(program(shadowed, Path::kGs)->uniform("u_shadowMap"), 0);
}

TEST_F(GpuTest, PathsThatCannotDisplaceSaySo) {
  const Scene s = scene("torus", displaced(0.05f, {32, 16}));
  for (Path p : {Path::kAnalytic, Path::kDerivative}) {
    auto img = renderer_->render(s, p, 32, 32);
    ASSERT_FALSE(img.isOk());
    EXPECT_EQ(img.status().code, ErrorCode::kUsage);
    EXPECT_NE(img.status().message.find("displaced"), std::string::npos);
  }
}

}  // namespace
}  // namespace gsb
