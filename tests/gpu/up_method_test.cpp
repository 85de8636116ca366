// The `up` method on the GPU: its captured frames equal the C++ twin (core/up_frame.h)
// within dtheta_up, up:cpu-up passes under the gs:cpu budget derivation on every synthetic
// scene, up:gs is reported as a convention difference, and the registry's refusals
// (capture of an attribute method, a naive formulation that does not exist, a debug view
// with no frame) are errors naming the method.
#include <gtest/gtest.h>

#include <gsbump/core/up_frame.h>
#include "check/comparison.h"
#include "gpu_fixture.h"
#include "render/debug_views.h"
#include "verify/stability_battery.h"

namespace gsb {
namespace {

constexpr int kSize = 192;

class UpMethod : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(UpMethod, CapturedFramesEqualTheTwin) {
  const Scene s = scene(GetParam());
  auto cap = renderer_->captureFrames(s, Path::kUp);
  ASSERT_TRUE(cap.isOk()) << cap.status().message;
  const FrameCheckReport r = checkFrames(surfaceScene(s), FrameConvention::kUp, cap.value());
  EXPECT_TRUE(r.pass()) << GetParam() << ": " << r.firstFailure;
  EXPECT_GT(r.corners, 0u);
  EXPECT_EQ(r.flagMismatches, 0u);
  std::printf("%s frames:up max error / budget %.3g\n", GetParam(), r.maxErrorOverBudget);
}

TEST_P(UpMethod, CompareAgreesWithCpuUpAndCallsGsAConventionDifference) {
  const Scene s = scene(GetParam());
  auto r = runComparison(*renderer_, s, kSize, kSize);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  bool twin = false, gs = false;
  for (const PairResult& p : r->pairs) {
    if (p.a != Path::kUp) continue;
    if (p.b == Path::kCpuUp) {
      twin = true;
      EXPECT_TRUE(p.expectEqual);
      EXPECT_EQ(p.verdict(), Verdict::kPass) << GetParam() << ": " << p.judged.why();
      EXPECT_TRUE(std::isfinite(p.judged.largestBudget));
    }
    if (p.b == Path::kGs) {
      gs = true;
      EXPECT_FALSE(p.expectEqual) << "a convention difference by design";
      EXPECT_NE(p.condition.find("+Y"), std::string_view::npos);
    }
  }
  EXPECT_TRUE(twin && gs) << "both pairs of the up row are compared";
  for (const char* name : {"frames:up", "pixels:up:cpu-up"}) {
    const BudgetCheck* c = findCheck(r.value(), name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_TRUE(c->pass()) << GetParam() << " " << name << ": max error/budget " << c->maxErrorOverBudget();
    std::printf("%s %s: max error / budget %.3g\n", GetParam(), name, c->maxErrorOverBudget());
  }
  if (!(s.features & kFeatureShadow)) {
    const BudgetCheck* ref = findCheck(r.value(), "pixels:up:reference");
    ASSERT_NE(ref, nullptr);
    EXPECT_TRUE(ref->pass()) << GetParam() << ": max error/budget " << ref->maxErrorOverBudget();
  }
  EXPECT_TRUE(r->pass());
}

INSTANTIATE_TEST_SUITE_P(AllScenes, UpMethod, ::testing::Values("brick-wall", "two-planes", "torus", "instances", "sheared"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string n = p.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// The battery's parallel case on the GPU: the flagged second-axis fallback, as on the CPU.
TEST_F(GpuTest, UpParallelCaseTakesTheFlaggedFallbackOnTheGpu) {
  for (const StabilityCase& c : stabilityBattery()) {
    if (!c.upRule) continue;
    const Scene s = makeCaseScene(c.name, c.mesh, false);
    auto cap = renderer_->captureFrames(s, Path::kUp);
    ASSERT_TRUE(cap.isOk()) << cap.status().message;
    ASSERT_EQ(cap->at(0).size(), 3u);
    for (const CapturedCorner& k : cap->at(0)) EXPECT_EQ(k.flags, c.expectedFlags) << c.name;
    const FrameCheckReport r = checkFrames(s, FrameConvention::kUp, cap.value());
    EXPECT_TRUE(r.pass()) << c.name << ": " << r.firstFailure;
  }
}

TEST_F(GpuTest, RegistryRefusalsNameTheMethod) {
  const Scene s = scene("brick-wall");
  auto cap = renderer_->captureFrames(s, Path::kCpuUp);
  ASSERT_FALSE(cap.isOk());
  EXPECT_NE(cap.status().message.find("gs, gs-kilgard, up, compute only, not 'cpu-up'"), std::string::npos) << cap.status().message;
  auto naive = renderer_->render(s, Path::kUp, 16, 16, {Fault::kNone, Formulation::kNaive});
  ASSERT_FALSE(naive.isOk());
  EXPECT_NE(naive.status().message.find("'up' has no naive formulation"), std::string::npos) << naive.status().message;
  auto fault = renderer_->render(s, Path::kUp, 16, 16, {Fault::kFlipBitangent, Formulation::kRobust});
  ASSERT_FALSE(fault.isOk());
  EXPECT_NE(fault.status().message.find("not 'up'"), std::string::npos) << fault.status().message;
  DebugViews views;
  auto none = views.render(s, DebugView::kTangentFrames, Path::kCpuSmooth, 16, 16);
  ASSERT_FALSE(none.isOk());
  EXPECT_NE(none.status().message.find("'cpu-smooth' has no per-triangle frame"), std::string::npos) << none.status().message;
}

// The debug views show each method's own frame: up's frame lines are not gs's, and
// cpu-up shows up's (its twin), not gs's.
TEST_F(GpuTest, DebugViewsShowTheMethodsOwnFrame) {
  const Scene s = scene("brick-wall");
  DebugViews views;
  auto gs = views.render(s, DebugView::kTangentFrames, Path::kGs, 64, 64);
  auto up = views.render(s, DebugView::kTangentFrames, Path::kUp, 64, 64);
  auto cpuUp = views.render(s, DebugView::kTangentFrames, Path::kCpuUp, 64, 64);
  ASSERT_TRUE(gs.isOk() && up.isOk() && cpuUp.isOk());
  EXPECT_NE(gs->data, up->data) << "the up frame (T = +Y) is drawn, not gs's (T = dP/ds = +X)";
  EXPECT_EQ(up->data, cpuUp->data);
}

TEST_F(GpuTest, UpVariantIsItsOwnGeometrySetup) {
  static_assert(setupOf(Path::kUp) == Setup::kGeometryFrame && setupOf(Path::kCpuUp) == Setup::kAttribute);
  const VariantKey key = Renderer::variantFor(scene("brick-wall"), Path::kUp);
  const std::vector<std::string> d = geometryDefines(key);
  EXPECT_NE(std::find(d.begin(), d.end(), "GSB_FRAME_UP"), d.end());
  EXPECT_STREQ(geometryEntry(key), "tangent_setup.geom");
  auto p = renderer_->programs().get(key);
  ASSERT_TRUE(p.isOk()) << p.status().message;
  EXPECT_TRUE(p.value()->hasGeometryStage);
}

}  // namespace
}  // namespace gsb
