// compare's verdict on scenes shaped like other tools' files: the demo's live line and
// study judge gs:cpu with the very budget compare computes (pairBudgetFor), on a placed
// scene too; a draw without texcoords is shaded by the reference with the renderer's flat
// frame for every convention (up included, with smooth normals); a conditional pair is
// decided per draw; bit-equal pixels pass where no finite budget exists.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "check/comparison.h"
#include "gpu_fixture.h"

namespace gsb {
namespace {

constexpr int kW = 96, kH = 72;

const PairResult& pairOf(const ComparisonReport& r, Path a, Path b) {
  for (const PairResult& p : r.pairs)
    if (p.a == a && p.b == b) return p;
  throw std::runtime_error("no such pair");
}

// The torus with a placement that rotates, scales non-uniformly and translates.
Scene placedTorus(Scene s) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, -0.1f, 0.05f));
  m = glm::rotate(m, 0.6f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  for (Draw& d : s.draws) d.placement = glm::scale(m, glm::vec3(1.2f, 0.7f, 0.9f));
  s.features |= kFeaturePlacement;
  return s;
}

TEST_F(GpuTest, TheLiveLineAndCompareJudgeGsCpuWithTheSameBudget) {
  for (const Scene& s : {scene("torus"), placedTorus(scene("torus")), scene("instances")}) {
    auto r = runComparison(*renderer_, s, kW, kH);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    auto budget = pairBudgetFor(*renderer_, s, Path::kGs, kW, kH);
    ASSERT_TRUE(budget.isOk()) << budget.status().message;
    EXPECT_EQ(budget->budget, r->checkBudget.at("pixels:gs:cpu")) << s.name << ": the budget is computed once, one way";
    const PairJudgement live = judgePair(r->images.at(Path::kGs), r->images.at(Path::kCpu), budget.value());
    const BudgetCheck* c = findCheck(r.value(), "pixels:gs:cpu");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(live.over, c->pixels.over) << s.name;
    EXPECT_EQ(live.maxOverBudget, c->pixels.maxOverBudget) << s.name;
    EXPECT_EQ(live.over, pairOf(r.value(), Path::kGs, Path::kCpu).judged.over) << s.name << ": the pair and the pixel check agree";
  }
}

// A draw without texcoords and with smooth normals (a coarse torus): every path draws
// it flat, and every reference check, up's included, shades it with that same frame.
TEST_F(GpuTest, TheReferenceShadesABumplessDrawWithTheRenderersFlatFrame) {
  SceneOptions o;
  o.tess = glm::ivec2(16, 8);
  Scene s = scene("torus", o);
  for (Draw& d : s.draws) d.bump = false;
  auto r = runComparison(*renderer_, s, kW, kH);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  for (const char* check : {"pixels:gs:reference", "pixels:gs-kilgard:reference", "pixels:up:reference", "pixels:compute:reference"}) {
    const BudgetCheck* c = findCheck(r.value(), check);
    ASSERT_NE(c, nullptr) << check;
    EXPECT_EQ(c->verdict(), Verdict::kPass) << check << ": max/budget " << c->maxErrorOverBudget();
    EXPECT_GT(c->pixels.covered, 500);
  }
  // Every pair is bit-equal on it, the conditional ones too, whatever their budgets.
  for (const PairResult& p : r->pairs) {
    if (p.reported) continue;
    EXPECT_EQ(p.judged.differing, 0) << pathName(p.a) << ":" << pathName(p.b);
    if (p.expectEqual) {
      EXPECT_EQ(p.verdict(), Verdict::kPass) << pathName(p.a) << ":" << pathName(p.b);
    }
  }
}

// Two draws: the brick wall (orthogonal UVs: Kilgard's frame is Lengyel's) and the
// sheared plane's mesh (31 degrees apart). gs-kilgard:gs is judged on the first, the
// second is named as where the condition fails, and its pixels are left out.
TEST_F(GpuTest, AConditionalPairIsDecidedPerDraw) {
  Scene s = scene("brick-wall");
  const Scene sheared = scene("sheared");
  s.meshes.push_back(sheared.meshes[0]);
  Draw d = s.draws[0];
  d.mesh = 1;
  d.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0.2f, 0.6f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.4f));
  d.name = "the sheared part";
  s.draws.push_back(d);
  ASSERT_TRUE(validateScene(s)) << validateScene(s).message;
  auto r = runComparison(*renderer_, s, kW, kH);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  const PairResult& p = pairOf(r.value(), Path::kGsKilgard, Path::kGs);
  EXPECT_TRUE(p.expectEqual);
  EXPECT_EQ(p.verdict(), Verdict::kPass) << p.judged.why();
  EXPECT_EQ(p.conditionDraws, 2u);
  ASSERT_EQ(p.conditionFails.size(), 1u);
  EXPECT_NE(p.conditionFails[0].find("draw 1 (the sheared part)"), std::string::npos) << p.conditionFails[0];
  EXPECT_GT(p.judged.excluded, 0) << "the sheared part's pixels differ and are left out";
  // With the whole scene decided at once (every draw expected equal), the same pixels fail.
  const PixelBudget whole = pairBudgetOf(shadeReference(surfaceScene(s), FrameConvention::kLengyel,
                                                        renderer_->renderVisibility(surfaceScene(s), kW, kH).value()),
                                         BudgetKind::kEqualFrames);
  EXPECT_EQ(judgePair(r->images.at(Path::kGsKilgard), r->images.at(Path::kGs), whole).verdict(), Verdict::kFail);
}

}  // namespace
}  // namespace gsb
