// The stability battery on the GPU: the robust formulation survives every case with its
// expected fallback, the same on the geometry shader and the CPU, within budget; the
// naive one fails where arithmetic says it must.
#include <gtest/gtest.h>

#include "app/stability.h"
#include "core/frame_check.h"
#include "core/tangent_frame.h"
#include "gpu_fixture.h"

namespace gsb {
namespace {

TEST_F(GpuTest, RobustFormulationSurvivesTheBattery) {
  auto rows = runStability(*renderer_);
  ASSERT_TRUE(rows.isOk()) << rows.status().message;
  int robust = 0;
  for (const StabilityRow& r : rows.value()) {
    if (r.formulation != Formulation::kRobust) continue;
    ++robust;
    EXPECT_TRUE(r.pass) << r.caseName << ": " << r.verdict << " " << r.note;
    EXPECT_EQ(r.nanFramesGs + r.nanFramesCpu + r.nanPixelsGs + r.nanPixelsCpu, 0u) << r.caseName;
    if (r.verdict == "rejected") continue;
    EXPECT_EQ(r.cpuFlags, r.expectedFlags) << r.caseName;
    if (r.gsFlags >= 0) {
      EXPECT_EQ(r.gsFlags, r.expectedFlags) << r.caseName;
    }
    EXPECT_LE(r.maxErrorOverBudget, 1.0) << r.caseName;
  }
  EXPECT_GT(robust, 30);
}

TEST_F(GpuTest, NaiveFormulationFailsWhereArithmeticSaysItMust) {
  auto rows = runStability(*renderer_);
  ASSERT_TRUE(rows.isOk()) << rows.status().message;
  const auto naive = [&](const std::string& name) -> const StabilityRow* {
    for (const StabilityRow& r : rows.value())
      if (r.caseName == name && r.formulation == Formulation::kNaive) return &r;
    return nullptr;
  };
  // 1/det with det = 0, and normalize(0): non-finite in any IEEE arithmetic.
  for (const char* name : {"uv-shared-corner", "uv-collinear", "uv-near-zero-1e-09", "tiled-uv-1e+06", "zero-normal"}) {
    const StabilityRow* r = naive(name);
    ASSERT_NE(r, nullptr) << name;
    EXPECT_GT(r->nanFramesGs, 0u) << name;
    EXPECT_EQ(r->verdict, "nan") << name;
  }
  // |dP/ds|^2 = 4e38 overflows float32: the naive tangent collapses to zero.
  const StabilityRow* huge = naive("huge-1e+18");
  ASSERT_NE(huge, nullptr);
  EXPECT_NE(huge->verdict, "ok");
}

}  // namespace
}  // namespace gsb

namespace gsb {
namespace {

TEST_F(GpuTest, FrameCaptureReportsWhichTrianglesTookWhichFallback) {
  for (const StabilityCase& c : stabilityBattery()) {
    if (c.name != "zero-normal") continue;
    const Scene s = makeCaseScene(c.name, c.mesh, false);
    auto cap = renderer_->captureFrames(s, Path::kGs);
    ASSERT_TRUE(cap.isOk()) << cap.status().message;
    const FrameCheckReport r = checkFrames(s, FrameConvention::kLengyel, cap.value());
    EXPECT_TRUE(r.pass()) << r.firstFailure;
    ASSERT_EQ(r.fallbackCorners.size(), 1u);
    EXPECT_EQ(r.fallbackCorners.begin()->first, kFlagFaceNormal);
    EXPECT_EQ(r.fallbackCorners.begin()->second, 3u);
    ASSERT_EQ(r.fallbackTriangles.size(), 1u);
    EXPECT_EQ(r.fallbackTriangles[0].triangle, 0u);
    return;
  }
  FAIL() << "case zero-normal not in the battery";
}

}  // namespace
}  // namespace gsb

namespace gsb {
namespace {

TEST_F(GpuTest, RobustDecisionsAgreeAcrossSixtyOrdersOfMagnitude) {
  // The same triangle scaled from 1e-30 to 1e30 in steps of 3.7x: the geometry shader
  // (float, possibly flushing denormals) and the cpu path (double) must take the same
  // fallback at every size, through both the scaled and the scale-free code paths.
  int sizes = 0;
  for (double s = 1e-30; s < 1e30; s *= 3.7, ++sizes) {
    Mesh m;
    m.positions = {{0, 0, 0}, {float(s * 0.866), float(s * 0.5), 0}, {float(-s * 0.5), float(s * 0.866), 0}};
    m.texcoords = {{0, 0}, {1, 0}, {0, 1}};
    m.normals.assign(3, glm::vec3(0, 0, 1));
    m.indices = {0, 1, 2};
    const Scene sc = makeCaseScene("scaled", m, false);
    auto cap = renderer_->captureFrames(sc, Path::kGs);
    ASSERT_TRUE(cap.isOk()) << cap.status().message;
    std::vector<int> flags;
    cornerTangents(m, Formulation::kRobust, nullptr, &flags);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(cap.value()[0][std::size_t(c)].flags, flags[std::size_t(c)])
          << "size " << s << ": gpu " << frameFlagNames(cap.value()[0][std::size_t(c)].flags) << ", cpu "
          << frameFlagNames(flags[std::size_t(c)]);
  }
  EXPECT_GT(sizes, 100);
}

}  // namespace
}  // namespace gsb
