// gs vs cpu on every scene within the derived budget; gs-kilgard vs gs equal on
// orthogonal UVs and measurably different on sheared ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "check/comparison.h"
#include "gpu_fixture.h"

namespace gsb {
namespace {

constexpr int kSize = 256;

const PairResult& pair(const ComparisonReport& r, Path a, Path b) {
  for (const PairResult& p : r.pairs)
    if (p.a == a && p.b == b) return p;
  throw std::runtime_error("pair not compared");
}

// Share of pixels that are not the clear colour: a render of nothing would pass any
// equivalence check, so each scene must actually cover the image.
double coverage(const ImageF& img) {
  std::size_t lit = 0, n = std::size_t(img.width) * img.height;
  for (std::size_t p = 0; p < n; ++p) lit += std::abs(img.data[p * 4] - 0.02f) > 1e-3f ? 1 : 0;
  return double(lit) / double(n);
}

class Equivalence : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(Equivalence, GsMatchesCpuWithinTheFloat32Budget) {
  const Scene s = scene(GetParam());
  auto r = runComparison(*renderer_, s, kSize, kSize);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  EXPECT_GT(coverage(r->images.at(Path::kGs)), 0.2);
  const PairResult& p = pair(r.value(), Path::kGs, Path::kCpu);
  EXPECT_TRUE(p.expectEqual);
  EXPECT_EQ(p.diff.nonFinite, 0);
  EXPECT_EQ(p.verdict(), Verdict::kPass);
  EXPECT_EQ(p.judged.over, 0) << GetParam() << ": max " << p.diff.maxOverall() << ", largest budget " << p.judged.largestBudget;
  std::printf("%s gs:cpu max %.3g, %.2f%% of its pixel's budget at most\n", GetParam(), p.diff.maxOverall(),
              100.0 * p.judged.maxOverBudget);
}

TEST_P(Equivalence, FramesAndPixelsStayWithinTheirBudgets) {
  const Scene s = scene(GetParam());
  auto r = runComparison(*renderer_, s, kSize, kSize);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  for (const char* name : {"frames:gs", "frames:gs-kilgard", "pixels:gs:cpu", "pixels:gs:reference", "pixels:gs-kilgard:reference"}) {
    const BudgetCheck* c = findCheck(r.value(), name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_TRUE(c->pass()) << GetParam() << " " << name << ": max error/budget " << c->maxErrorOverBudget()
                           << (c->isFrames ? "; " + c->frames.firstFailure : "");
    std::printf("%s %s: max error / budget %.3g\n", GetParam(), name, c->maxErrorOverBudget());
  }
  const BudgetCheck* frames = findCheck(r.value(), "frames:gs");
  EXPECT_EQ(
      frames->frames.corners, 3 * [&] {
        std::size_t t = 0;
        for (const Draw& d : s.draws) t += s.meshes[std::size_t(d.mesh)].triangleCount();
        return t;
      }());
  EXPECT_GT(findCheck(r.value(), "pixels:gs:reference")->pixels.covered, std::size_t(kSize * kSize / 5));
}

TEST_F(GpuTest, BudgetsAreNotVacuous) {
  // On the torus every float operation rounds: the measured error must use the share of
  // each budget that docs/equivalence.md (sec. 7, "What was measured", the torus row at
  // 256x256) reports, or the budget has grown looser than the one documented. Each figure
  // is printed to three significant digits, so the measured ratio must be at least the
  // figure less half its last digit.
  struct Documented {
    const char* check;
    double ratio, halfLastDigit;
  };
  auto r = runComparison(*renderer_, scene("torus"), kSize, kSize);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  for (const Documented& d :
       {Documented{"frames:gs", 0.176, 5e-4}, Documented{"pixels:gs:cpu", 0.0419, 5e-5}, Documented{"pixels:gs:reference", 0.136, 5e-4}}) {
    const BudgetCheck* c = findCheck(r.value(), d.check);
    ASSERT_NE(c, nullptr) << d.check;
    std::printf("torus %s: max error / budget %.6g (docs/equivalence.md: %.3g)\n", d.check, c->maxErrorOverBudget(), d.ratio);
    EXPECT_GE(c->maxErrorOverBudget(), d.ratio - d.halfLastDigit) << d.check << ": the budget is looser than documented";
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, Equivalence, ::testing::Values("brick-wall", "two-planes", "torus", "instances", "sheared"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string n = p.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST_F(GpuTest, KilgardEqualsGsWhereUvsAreOrthogonal) {
  for (const char* name : {"brick-wall", "two-planes", "instances"}) {
    auto r = runComparison(*renderer_, scene(name), kSize, kSize);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    const PairResult& p = pair(r.value(), Path::kGsKilgard, Path::kGs);
    EXPECT_TRUE(p.expectEqual) << name << ": the CPU frames say the conventions agree here";
    EXPECT_EQ(p.verdict(), Verdict::kPass) << name;
    EXPECT_STREQ(p.budgetName, "equal frames") << name;
  }
}

TEST_F(GpuTest, KilgardDiffersMeasurablyOnShearedUvs) {
  auto r = runComparison(*renderer_, scene("sheared"), kSize, kSize);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  EXPECT_NEAR(r->convention.meanTangentDeg, 30.96, 0.01);
  const PairResult& p = pair(r.value(), Path::kGsKilgard, Path::kGs);
  EXPECT_FALSE(p.expectEqual);
  // Not a rounding effect: a large share of pixels, and a mean far above the budget.
  EXPECT_GT(double(p.diff.pixelsOverTolerance), 0.2 * kSize * kSize);
  EXPECT_GT(p.diff.meanAbs[0], 10 * p.diff.tolerance);
}

TEST_F(GpuTest, GsEqualsCpuWhereTheStagesInterpolateDifferently) {
  // At 384x384 llvmpipe interpolates the geometry stage's texcoords and the vertex
  // stage's about 1e-6 apart on the sheared plane, and a few pixels then filter the
  // normal map with a neighbouring quantised weight (a jump of up to 6e-3). The pair
  // budget allows that jump only where a weight lies that close to a rounding boundary.
  auto r = runComparison(*renderer_, scene("sheared"), 384, 384);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  const PairResult& p = pair(r.value(), Path::kGs, Path::kCpu);
  EXPECT_GT(p.diff.maxAbs[0], 1e-3) << "the case this test is about did not occur";
  EXPECT_TRUE(p.pass()) << p.judged.why();
  const BudgetCheck* c = findCheck(r.value(), "pixels:gs:cpu");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->pass()) << c->maxErrorOverBudget();
  // The allowance is local: where no weight is near a rounding boundary the pixel keeps
  // the float32 budget of sec. 3 (44% of the covered pixels here, docs/equivalence.md).
  const std::vector<double>& budget = r->checkBudget.at("pixels:gs:cpu");
  const std::size_t tight = std::size_t(
      std::count_if(budget.begin(), budget.end(), [&](double b) { return b > 0 && b <= 10 * p.diff.tolerance; }));
  EXPECT_GT(double(tight), 0.25 * double(c->pixels.covered));
}

TEST_F(GpuTest, CoarseSmoothMeshIsJudgedByThePerPixelBudget) {
  // On a 24x12 torus the corner normals of a triangle are 15 to 30 degrees apart and the
  // whole-image bound of sceneBudget is unbounded (lengthRatio); gs:cpu must then be
  // judged per pixel, not failed for want of a whole-image tolerance.
  SceneOptions o;
  o.tess = glm::ivec2(24, 12);
  const Scene s = scene("torus", o);
  ASSERT_FALSE(std::isfinite(sceneBudget(s).channelTolerance)) << "the case this test is about did not occur";
  auto r = runComparison(*renderer_, s, kSize, kSize);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  const PairResult& p = pair(r.value(), Path::kGs, Path::kCpu);
  EXPECT_TRUE(std::isfinite(p.judged.largestBudget));
  EXPECT_EQ(p.verdict(), Verdict::kPass) << p.judged.why();
  EXPECT_TRUE(r->pass());
}

TEST_F(GpuTest, AnalyticFrameIsCloseToPerTriangleFramesOnAFineTorus) {
  // The discretisation error shrinks with tessellation: analytic vs cpu at 256x128
  // differs less than at 32x16.
  double mean[2];
  const glm::ivec2 tess[2] = {{32, 16}, {256, 128}};
  for (int i = 0; i < 2; ++i) {
    SceneOptions o;
    o.tess = tess[i];
    auto r = runComparison(*renderer_, scene("torus", o), kSize, kSize);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    mean[i] = pair(r.value(), Path::kAnalytic, Path::kCpu).diff.meanAbs[0];
  }
  EXPECT_LT(mean[1], 0.5 * mean[0]);
}

}  // namespace
}  // namespace gsb
