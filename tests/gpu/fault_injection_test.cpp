// Known bugs injected into the gs geometry shader must fail every check that can see
// them, with a message that says what went wrong. A check that cannot fail proves nothing.
#include <gtest/gtest.h>

#include <gsbump/core/tangent_frame.h>
#include "check/comparison.h"
#include "gpu_fixture.h"

namespace gsb {
namespace {

struct FaultCase {
  Fault fault;
  const char* scene;
  const char* why;            // why this scene exposes the fault
  bool referenceSees = true;  // whether the fault is larger than the reference check's texture-precision term
  glm::ivec2 tess{0, 0};      // 0: the scene's default
};

class FaultInjection : public GpuTest, public ::testing::WithParamInterface<FaultCase> {};

TEST_P(FaultInjection, FrameCheckAndImageChecksFail) {
  const FaultCase fc = GetParam();
  ComparisonOptions o;
  o.fault = fc.fault;
  SceneOptions so;
  if (fc.tess.x > 0) so.tess = fc.tess;
  auto r = runComparison(*renderer_, scene(fc.scene, so), 128, 128, o);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  const BudgetCheck* frames = findCheck(r.value(), "frames:gs");
  const BudgetCheck* pixels = findCheck(r.value(), "pixels:gs:cpu");
  const BudgetCheck* reference = findCheck(r.value(), "pixels:gs:reference");
  ASSERT_TRUE(frames && pixels && reference);
  EXPECT_FALSE(frames->pass()) << faultName(fc.fault) << " on " << fc.scene << " (" << fc.why << ")";
  EXPECT_GT(frames->frames.cornersOverBudget, 0u);
  EXPECT_FALSE(frames->frames.firstFailure.empty());
  EXPECT_NE(frames->frames.firstFailure.find("triangle"), std::string::npos) << frames->frames.firstFailure;
  EXPECT_FALSE(pixels->pass()) << faultName(fc.fault) << ": gs vs cpu image check missed it";
  // The reference image carries 8-bit texture filtering precision (half an LSB of the
  // normal map, docs/equivalence.md sec. 6), so a frame error of a few degrees that
  // only tilts T out of the tangent plane can hide under it; frames and gs:cpu see it.
  EXPECT_EQ(reference->pass(), !fc.referenceSees)
      << faultName(fc.fault) << ": gs vs reference image check, max error/budget " << reference->maxErrorOverBudget();
  EXPECT_FALSE(r->pass());
  // The untouched gs-kilgard side must still pass: the checks blame the faulty path only.
  EXPECT_TRUE(findCheck(r.value(), "frames:gs-kilgard")->pass());
  const std::string where = fc.tess.x > 0 ? std::string(fc.scene) + " " + std::to_string(fc.tess.x) + "x" + std::to_string(fc.tess.y)
                                          : std::string(fc.scene);
  std::printf("%s on %s: first failure: %s; %zu/%zu corners and %zu/%zu pixels over budget\n", faultName(fc.fault), where.c_str(),
              frames->frames.firstFailure.c_str(), frames->frames.cornersOverBudget, frames->frames.corners, pixels->pixels.over,
              pixels->pixels.covered);
}

INSTANTIATE_TEST_SUITE_P(
    KnownBugs, FaultInjection,
    ::testing::Values(FaultCase{Fault::kFlipBitangent, "torus", "B = -B flips the handedness"},
                      FaultCase{Fault::kFlipBitangent, "two-planes", "the light's v component changes sign"},
                      FaultCase{Fault::kNoGramSchmidt, "torus", "smooth normals: dP/ds is 2.8 degrees off the tangent plane", false},
                      FaultCase{Fault::kNoGramSchmidt, "torus", "coarse facets: dP/ds is 11 degrees off the tangent plane", true, {16, 8}},
                      FaultCase{Fault::kSwapTexcoords, "torus", "the solve sees a different UV map"},
                      FaultCase{Fault::kSwapTexcoords, "sheared", "the solve sees a different UV map"},
                      FaultCase{Fault::kNoNormalize, "torus", "|dP/du| = 2 pi (M + N cos Q) / 6 is not 1"}),
    [](const ::testing::TestParamInfo<FaultCase>& p) {
      std::string n = std::string(faultName(p.param.fault)) + "_" + p.param.scene;
      if (p.param.tess.x > 0) {
        n += '_';
        n += std::to_string(p.param.tess.x);
        n += 'x';
        n += std::to_string(p.param.tess.y);
      }
      for (char& c : n) c = c == '-' ? '_' : c;
      return n;
    });

TEST_F(GpuTest, WithoutAFaultEveryCheckPasses) {
  auto r = runComparison(*renderer_, scene("torus"), 128, 128);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  for (const BudgetCheck& c : r->checks) EXPECT_TRUE(c.pass()) << c.name;
}

TEST_F(GpuTest, NoNormalizeIsInvisibleWhereTheTangentIsAlreadyUnit) {
  // In Lengyel's text as written (naive formulation) T starts as dP/du, and on
  // brick-wall |dP/du| = 1 exactly (2 units of wall per 2 texture repeats), so a missing
  // normalisation changes nothing: the checks rightly pass. A check can only see a fault
  // that changes its input. (The robust formulation carries dP/du at an arbitrary scale,
  // so there the same bug shows everywhere.)
  const Scene s = scene("brick-wall");
  for (const Mesh& m : s.meshes)
    for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
      const CornerD a = cornerOf(m, tri, 0), b = cornerOf(m, tri, 1), c = cornerOf(m, tri, 2);
      EXPECT_EQ(glm::length(lengyelTriangle<double>(a.p, b.p, c.p, a.uv, b.uv, c.uv).sdir), 1.0)
          << "triangle " << tri << ": the case this test is about (|dP/du| = 1) did not occur";
    }
  ComparisonOptions o;
  o.fault = Fault::kNoNormalize;
  o.formulation = Formulation::kNaive;
  auto r = runComparison(*renderer_, s, 64, 64, o);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  EXPECT_TRUE(findCheck(r.value(), "frames:gs")->pass());
}

}  // namespace
}  // namespace gsb
