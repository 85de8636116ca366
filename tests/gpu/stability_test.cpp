// The stability battery on the GPU: the robust formulation survives every case with its
// expected fallback, the same on the geometry shader and the CPU, within budget, for gs
// and for gs-kilgard; the naive one fails where arithmetic says it must.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <gsbump/core/tangent_frame.h>
#include "check/stability.h"
#include "gpu_fixture.h"
#include "verify/frame_check.h"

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
  EXPECT_GT(robust, 60);  // gs and gs-kilgard
  const auto kilgard = std::count_if(rows.value().begin(), rows.value().end(), [](const StabilityRow& r) {
    return r.path == Path::kGsKilgard && r.formulation == Formulation::kRobust;
  });
  EXPECT_GT(kilgard, 30);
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
  // Kilgard as published: normalize(D) with D = 0 (det = 0 from a shared corner or
  // deltas that round to 0) and normalize(N) with N = 0.
  for (const char* name : {"uv-shared-corner", "tiled-uv-1e+06", "zero-normal"}) {
    const StabilityRow* r = nullptr;
    for (const StabilityRow& x : rows.value())
      if (x.caseName == name && x.path == Path::kGsKilgard && x.formulation == Formulation::kNaive) r = &x;
    ASSERT_NE(r, nullptr) << name;
    EXPECT_GT(r->nanFramesGs, 0u) << name << " (gs-kilgard)";
    EXPECT_EQ(r->verdict, "nan") << name << " (gs-kilgard)";
  }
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
    // gs-kilgard against its twin: the same triangle step, so the same decisions.
    auto kcap = renderer_->captureFrames(sc, Path::kGsKilgard);
    ASSERT_TRUE(kcap.isOk()) << kcap.status().message;
    const FrameCheckReport kr = checkFrames(sc, FrameConvention::kKilgard, kcap.value());
    EXPECT_EQ(kr.flagMismatches, 0u) << "size " << s << " (gs-kilgard): " << kr.firstFailure;
    EXPECT_EQ(kr.nonFinite, 0u) << "size " << s << " (gs-kilgard)";
  }
  EXPECT_GT(sizes, 100);
}

}  // namespace
}  // namespace gsb

namespace gsb {
namespace {

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Kilgard's twin in double and in float for every corner of a mesh.
struct TwinFlags {
  std::vector<int> d, f;
};
TwinFlags kilgardTwinFlags(const Mesh& m) {
  TwinFlags t;
  for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
    const auto v = [&](int k) { return m.indices[3 * tri + std::size_t(k)]; };
    const RobustTriangle<float> rf = robustTriangle<float>(m.positions[v(0)], m.positions[v(1)], m.positions[v(2)], m.texcoords[v(0)],
                                                           m.texcoords[v(1)], m.texcoords[v(2)]);
    const RobustTriangle<double> rd = robustTriangle<double>(glm::dvec3(m.positions[v(0)]), glm::dvec3(m.positions[v(1)]),
                                                             glm::dvec3(m.positions[v(2)]), glm::dvec2(m.texcoords[v(0)]),
                                                             glm::dvec2(m.texcoords[v(1)]), glm::dvec2(m.texcoords[v(2)]));
    for (int k = 0; k < 3; ++k) {
      t.f.push_back(robustKilgardFrame<float>(m.normals[v(k)], rf).flags);
      t.d.push_back(robustKilgardFrame<double>(glm::dvec3(m.normals[v(k)]), rd).flags);
    }
  }
  return t;
}

TEST_F(GpuTest, GsKilgardTakesItsTwinsDecisionsOnTheBattery) {
  // Corner by corner, the flags gs-kilgard's geometry stage reports equal those of
  // robustKilgardFrame in double and in float, and the case's expectation; the frames are
  // finite and within the frame budget of the fallback taken.
  int cases = 0;
  for (const StabilityCase& c : stabilityBattery()) {
    if (c.rejected || c.upRule) continue;
    ++cases;
    const Scene sc = makeCaseScene(c.name, c.mesh, c.zeroTexelMap);
    auto cap = renderer_->captureFrames(sc, Path::kGsKilgard);
    ASSERT_TRUE(cap.isOk()) << cap.status().message;
    const std::vector<CapturedCorner>& g = cap.value()[0];
    const TwinFlags twin = kilgardTwinFlags(c.mesh);
    ASSERT_EQ(g.size(), twin.d.size()) << c.name;
    for (std::size_t i = 0; i < g.size(); ++i) {
      EXPECT_EQ(g[i].flags, twin.d[i]) << c.name << " corner " << i << ": gpu " << frameFlagNames(g[i].flags) << ", twin "
                                       << frameFlagNames(twin.d[i]);
      EXPECT_EQ(twin.f[i], twin.d[i]) << c.name << " corner " << i;
      EXPECT_EQ(g[i].flags, c.expectedFlags) << c.name << " corner " << i;
      EXPECT_TRUE(finite3(g[i].t) && finite3(g[i].b) && finite3(g[i].n)) << c.name << " corner " << i;
    }
    const FrameCheckReport r = checkFrames(sc, FrameConvention::kKilgard, cap.value());
    EXPECT_TRUE(r.pass()) << c.name << ": " << r.firstFailure;
    EXPECT_LE(r.maxErrorOverBudget, 1.0) << c.name;
  }
  EXPECT_GT(cases, 25);
}

TEST_F(GpuTest, GsKilgardRebuildsARowThatLiesAlongTheNormal) {
  // N 1e-5 rad from dP/ds (from-bitangent) and from dP/dt (from-tangent): the geometry
  // stage takes the twin's fallback and its frame, within budget.
  for (const glm::vec3 n : {glm::vec3(1, 0, 1e-5f), glm::vec3(0, 1, 1e-5f)}) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.texcoords = {{0, 0}, {1, 0}, {0, 1}};
    m.normals.assign(3, glm::normalize(n));
    m.indices = {0, 1, 2};
    const Scene sc = makeCaseScene("row-along-normal", m, false);
    auto cap = renderer_->captureFrames(sc, Path::kGsKilgard);
    ASSERT_TRUE(cap.isOk()) << cap.status().message;
    const int expected = n.x > 0.5f ? kFlagFromBitangent : kFlagFromTangent;
    for (const CapturedCorner& c : cap.value()[0]) EXPECT_EQ(c.flags, expected) << frameFlagNames(c.flags);
    const FrameCheckReport r = checkFrames(sc, FrameConvention::kKilgard, cap.value());
    EXPECT_TRUE(r.pass()) << r.firstFailure;
  }
}

Mesh clampedUvGrid() {
  // A texture that stops half way: u clamped at 0.5, so the right half of the grid is one
  // large UV-degenerate region (Kilgard's D = 0 there).
  return makeGrid(16, 16, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, [](float a, float b) { return glm::vec2(std::min(a, 0.5f), b); });
}

TEST_F(GpuTest, NaiveKilgardIsStillNonFiniteWhereRobustIsNeeded) {
  // The fault-style check of the robust formulation: Kilgard as published (the naive
  // variant, --formulation naive) still emits non-finite frames on a large UV-degenerate
  // region and on all-equal texcoords, and the frame check fails it there ("non-finite
  // frame"); the robust default passes the same check on the same meshes.
  const Mesh clamped = clampedUvGrid();
  const Mesh allEqual = makeGrid(8, 8, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, [](float, float) { return glm::vec2(0.3f, 0.6f); });
  for (const Mesh* m : {&clamped, &allEqual}) {
    const Scene sc = makeCaseScene("degenerate-region", *m, false);
    auto naive = renderer_->captureFrames(sc, Path::kGsKilgard, {Fault::kNone, Formulation::kNaive});
    ASSERT_TRUE(naive.isOk()) << naive.status().message;
    std::size_t nonFinite = 0;
    for (const CapturedCorner& c : naive.value()[0]) nonFinite += finite3(c.t) && finite3(c.b) ? 0 : 1;
    EXPECT_GT(nonFinite, m->indices.size() / 3) << "the naive variant was expected to be non-finite here";
    const FrameCheckReport bad = checkFrames(sc, FrameConvention::kKilgard, naive.value(), Formulation::kRobust);
    EXPECT_FALSE(bad.pass());
    EXPECT_NE(bad.firstFailure.find("non-finite frame"), std::string::npos) << bad.firstFailure;

    auto robust = renderer_->captureFrames(sc, Path::kGsKilgard);
    ASSERT_TRUE(robust.isOk()) << robust.status().message;
    const FrameCheckReport good = checkFrames(sc, FrameConvention::kKilgard, robust.value());
    EXPECT_TRUE(good.pass()) << good.firstFailure;
    EXPECT_EQ(good.nonFinite, 0u);
    EXPECT_EQ(good.fallbackCorners.count(kFlagUvDegenerate | kFlagBasisFromNormal), 1u);
    auto img = renderer_->render(sc, Path::kGsKilgard, 64, 64);
    ASSERT_TRUE(img.isOk()) << img.status().message;
    for (float x : img.value().data) ASSERT_TRUE(std::isfinite(x));
  }
}

}  // namespace
}  // namespace gsb
