// Placement (core/placement.h): the gs vertex stage places a draw's mesh to the bit as
// the CPU does, every path then builds its frames from the placed triangles, so a
// placed scene passes the same equivalence checks as an unplaced one; a mirroring
// placement flips the handedness; the frame check notices a geometry stage that
// forgot the placement; a draw without bump mapping is drawn identically by every path.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <gsbump/core/placement.h>
#include "check/comparison.h"
#include "gpu_fixture.h"

namespace gsb {
namespace {

// Rotated about a skew axis, scaled non-uniformly, translated; mirrored in x if asked.
glm::mat4 skewPlacement(bool mirrored) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -0.2f, 0.1f));
  m = glm::rotate(m, 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  return glm::scale(m, glm::vec3(mirrored ? -1.3f : 1.3f, 0.6f, 0.9f));
}

Scene placed(Scene s, bool mirrored) {
  for (Draw& d : s.draws) d.placement = skewPlacement(mirrored);
  if (mirrored)
    for (Mesh& m : s.meshes) m = reversedWinding(m);
  s.features |= kFeaturePlacement;
  return s;
}

double handednessOf(const CapturedCorner& c) { return glm::dot(glm::cross(c.t, c.b), c.n) < 0 ? -1.0 : 1.0; }

TEST_F(GpuTest, GpuPlacementIsBitEqualToTheCpu) {
  for (const char* name : {"brick-wall", "torus", "instances"}) {
    const Scene s = placed(scene(name), false);
    ASSERT_TRUE(validateScene(s)) << validateScene(s).message;
    auto cap = renderer_->captureFrames(s, Path::kGs);
    ASSERT_TRUE(cap.isOk()) << cap.status().message;
    std::size_t bad = 0, total = 0;
    for (std::size_t d = 0; d < s.draws.size(); ++d) {
      Mesh scratch;
      const Mesh& m = surfaceMesh(s, s.draws[d], scratch);
      ASSERT_EQ(cap.value()[d].size(), m.indices.size());
      for (std::size_t c = 0; c < m.indices.size(); ++c, ++total) bad += cap.value()[d][c].position == m.positions[m.indices[c]] ? 0 : 1;
    }
    EXPECT_EQ(bad, 0u) << name << ": of " << total << " corners";
  }
}

TEST_F(GpuTest, PlacedScenesPassTheEquivalenceChecks) {
  for (bool mirrored : {false, true}) {
    const Scene s = placed(scene("torus"), mirrored);
    auto r = runComparison(*renderer_, s, 96, 96, {});
    ASSERT_TRUE(r.isOk()) << r.status().message;
    for (const char* check : {"frames:gs", "frames:gs-kilgard", "pixels:gs:cpu", "pixels:gs:reference"}) {
      const BudgetCheck* c = findCheck(r.value(), check);
      ASSERT_NE(c, nullptr) << check;
      EXPECT_TRUE(c->pass()) << check << (mirrored ? " (mirrored)" : "");
    }
  }
}

TEST_F(GpuTest, MirroringPlacementFlipsTheHandedness) {
  auto plain = renderer_->captureFrames(placed(scene("brick-wall"), false), Path::kGs);
  auto mirror = renderer_->captureFrames(placed(scene("brick-wall"), true), Path::kGs);
  ASSERT_TRUE(plain.isOk() && mirror.isOk());
  ASSERT_EQ(plain.value()[0].size(), mirror.value()[0].size());
  std::size_t flipped = 0;
  for (std::size_t c = 0; c < plain.value()[0].size(); ++c)
    flipped += handednessOf(plain.value()[0][c]) == -handednessOf(mirror.value()[0][c]) ? 1 : 0;
  EXPECT_EQ(flipped, plain.value()[0].size());
}

// A geometry stage that builds frames from the unplaced mesh, checked against the
// placed reference: the frame check must fail (the placement is not a no-op to it).
TEST_F(GpuTest, ForgottenPlacementIsCaught) {
  const Scene unplacedScene = scene("brick-wall");
  const Scene s = placed(unplacedScene, false);
  auto cap = renderer_->captureFrames(unplacedScene, Path::kGs);
  ASSERT_TRUE(cap.isOk());
  const FrameCheckReport r = checkFrames(surfaceScene(s), FrameConvention::kLengyel, cap.value(), Formulation::kRobust);
  EXPECT_FALSE(r.pass());
  auto good = renderer_->captureFrames(s, Path::kGs);
  ASSERT_TRUE(good.isOk());
  EXPECT_TRUE(checkFrames(surfaceScene(s), FrameConvention::kLengyel, good.value(), Formulation::kRobust).pass());
}

// A draw without bump mapping: every path draws it with the same variant and data, so
// those pixels are equal to the bit across paths, and the checks still pass.
TEST_F(GpuTest, DrawWithoutBumpIsIdenticalOnEveryPath) {
  Scene s = scene("instances");
  ASSERT_GE(s.draws.size(), 2u);
  s.draws[1].bump = false;
  auto cap = renderer_->captureFrames(s, Path::kGs);
  ASSERT_TRUE(cap.isOk());
  EXPECT_TRUE(cap.value()[1].empty());
  EXPECT_FALSE(cap.value()[0].empty());
  auto vis = renderer_->renderVisibility(s, 96, 96);
  ASSERT_TRUE(vis.isOk());
  std::vector<ImageF> images;
  for (Path p : {Path::kGs, Path::kGsKilgard, Path::kCpu, Path::kCpuSmooth, Path::kDerivative}) {
    auto img = renderer_->render(s, p, 96, 96);
    ASSERT_TRUE(img.isOk()) << img.status().message;
    images.push_back(std::move(img.value()));
  }
  std::size_t covered = 0, differing = 0;
  for (std::size_t px = 0; px < vis->texels.size(); ++px) {
    if (int(std::lround(vis->texels[px].w)) != 2) continue;  // draw + 1 of the bump-less draw
    ++covered;
    for (const ImageF& img : images)
      for (int c = 0; c < 4; ++c) differing += img.data[4 * px + std::size_t(c)] == images[0].data[4 * px + std::size_t(c)] ? 0 : 1;
  }
  EXPECT_GT(covered, 100u);
  EXPECT_EQ(differing, 0u);
  auto r = runComparison(*renderer_, s, 96, 96, {});
  ASSERT_TRUE(r.isOk()) << r.status().message;
  for (const char* check : {"frames:gs", "pixels:gs:cpu", "pixels:gs:reference"}) {
    const BudgetCheck* c = findCheck(r.value(), check);
    ASSERT_NE(c, nullptr) << check;
    EXPECT_TRUE(c->pass()) << check;
  }
}

}  // namespace
}  // namespace gsb
