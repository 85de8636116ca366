// The cpu path's tangents (attributeTangents, core/method_tangents.h) come from the fast
// float32 generator; these tests pin what the rest of the project relies on: the same
// fallback flags and handedness as the double reference (so gs, which the battery checks
// against the reference's flags, reports the same), the same normals bit for bit, and
// tangents within the bound that the error budget adds for the cpu side
// (TriangleBudget::cpuGenerator, docs/equivalence.md). A fault test shows the budget
// check catches a tangent moved past that bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gsbump/core/method_tangents.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>
#include "scene/scene.h"
#include "verify/error_budget.h"
#include "verify/stability_battery.h"

namespace gsb {
namespace {

bool sameBits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

std::vector<std::pair<std::string, Mesh>> meshes() {
  std::vector<std::pair<std::string, Mesh>> out;
  for (StabilityCase& c : stabilityBattery())
    if (!c.rejected) out.emplace_back("battery " + c.name, std::move(c.mesh));
  out.emplace_back("torus", makeTorus(TorusParams{}));
  TorusParams coarse;
  coarse.tessS = 12, coarse.tessT = 6;
  out.emplace_back("torus 12x6", makeTorus(coarse));
  for (const SceneInfo& i : sceneCatalog()) {
    auto s = buildScene(i.name, {});
    if (s.isOk())
      for (std::size_t k = 0; k < s.value().meshes.size(); ++k)
        out.emplace_back(std::string(i.name) + "#" + std::to_string(k), s.value().meshes[k]);
  }
  return out;
}

// Corners whose cpu tangent lies farther from the double reference's than the budget's
// cpu-side term allows (TriangleBudget::cpuGenerator; 0 where the triangle takes a
// fallback, so any difference there counts). Returns how many; `worst` the largest share.
std::size_t overBudget(const Mesh& m, const std::vector<glm::vec4>& cpu, const std::vector<glm::vec4>& ref, double& worst) {
  std::size_t over = 0;
  for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
    const double allowed = triangleBudget(m, tri).cpuGenerator;
    for (std::size_t k = 3 * tri; k < 3 * tri + 3; ++k) {
      const double d = glm::length(glm::dvec3(cpu[k]) - glm::dvec3(ref[k]));
      if (!(d <= allowed) || cpu[k].w != ref[k].w) ++over;
      if (allowed > 0) worst = std::max(worst, d / allowed);
    }
  }
  return over;
}

TEST(MethodTangents, CpuTakesTheReferencesDecisionsAndNormals) {
  for (const auto& [name, m] : meshes()) {
    std::vector<glm::vec3> refNormals;
    std::vector<int> refFlags;
    const std::vector<glm::vec4> ref = cornerTangents(m, Formulation::kRobust, &refNormals, &refFlags);
    auto t = attributeTangents(method(Path::kCpu), m, Formulation::kRobust, nullptr);
    ASSERT_TRUE(t.isOk()) << name;
    ASSERT_TRUE(t->perCorner);
    ASSERT_EQ(t->tangents.size(), ref.size()) << name;
    EXPECT_EQ(t->flags, refFlags) << name << ": the cpu path's fallback flags must be the reference's (and so gs's)";
    // Normals: none where every frame is built around its own vertex normal, else the reference's.
    const bool otherNormal = std::any_of(refFlags.begin(), refFlags.end(),
                                         [](int f) { return (f & (kFlagFaceNormal | kFlagUnperturbed)) != 0; });
    if (!otherNormal) {
      EXPECT_TRUE(t->normals.empty()) << name;
    } else {
      ASSERT_EQ(t->normals.size(), refNormals.size()) << name;
      EXPECT_TRUE(sameBits(t->normals.data(), refNormals.data(), refNormals.size() * sizeof(glm::vec3))) << name;
    }
    std::vector<glm::vec3> all;
    cornerNormalsOf(m, refFlags, all);
    EXPECT_TRUE(sameBits(all.data(), refNormals.data(), refNormals.size() * sizeof(glm::vec3))) << name << ": cornerNormalsOf";
    for (std::size_t k = 0; k < ref.size(); ++k) ASSERT_EQ(t->tangents[k].w, ref[k].w) << name << " corner " << k;
    // The export asks for no normals and gets the same tangents.
    auto skipped = attributeTangents(method(Path::kCpu), m, Formulation::kRobust, nullptr, CornerNormals::kSkipped);
    ASSERT_TRUE(skipped.isOk());
    EXPECT_TRUE(skipped->normals.empty());
    EXPECT_TRUE(sameBits(skipped->tangents.data(), t->tangents.data(), ref.size() * sizeof(glm::vec4))) << name;
  }
}

TEST(MethodTangents, CpuStaysWithinTheBudgetsCpuTerm) {
  double worst = 0;
  for (const auto& [name, m] : meshes()) {
    const std::vector<glm::vec4> ref = cornerTangents(m, Formulation::kRobust);
    auto t = attributeTangents(method(Path::kCpu), m, Formulation::kRobust, nullptr);
    ASSERT_TRUE(t.isOk());
    EXPECT_EQ(overBudget(m, t->tangents, ref, worst), 0u) << name;
  }
  std::printf("cpu path against the double reference: largest |dT| / cpuGenerator = %.3g\n", worst);
}

TEST(MethodTangents, ATangentMovedPastTheCpuTermIsCaught) {
  // The fault: one corner's tangent turned about its normal by twice the budget's cpu term.
  const Mesh m = makeTorus(TorusParams{});
  const std::vector<glm::vec4> ref = cornerTangents(m, Formulation::kRobust);
  auto t = attributeTangents(method(Path::kCpu), m, Formulation::kRobust, nullptr);
  ASSERT_TRUE(t.isOk());
  double worst = 0;
  ASSERT_EQ(overBudget(m, t->tangents, ref, worst), 0u);
  const std::size_t tri = 777, k = 3 * tri + 1;
  const double turn = 2.0 * triangleBudget(m, tri).cpuGenerator;
  ASSERT_GT(turn, 0.0);
  const glm::dvec3 n = glm::normalize(glm::dvec3(m.normals[m.indices[k]])), x(t->tangents[k]);
  const glm::dvec3 turned = x * std::cos(turn) + glm::cross(n, x) * std::sin(turn);
  t->tangents[k] = glm::vec4(glm::vec3(turned), t->tangents[k].w);
  EXPECT_EQ(overBudget(m, t->tangents, ref, worst), 1u) << "the check must see the one corner moved past the bound";
}

TEST(MethodTangents, TheCpuTermIsZeroWhereTheReferenceCodeRuns) {
  // A triangle with a fallback corner is the reference's own code on the cpu path: the
  // budget adds nothing there. The battery's Lengyel fallbacks show it.
  int checked = 0;
  for (const StabilityCase& c : stabilityBattery()) {
    if (c.rejected) continue;
    std::vector<int> flags;
    cornerTangents(c.mesh, Formulation::kRobust, nullptr, &flags);
    for (std::size_t tri = 0; tri < c.mesh.triangleCount(); ++tri) {
      if ((flags[3 * tri] | flags[3 * tri + 1] | flags[3 * tri + 2]) == 0) continue;
      EXPECT_EQ(triangleBudget(c.mesh, tri).cpuGenerator, 0.0) << c.name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  // And on a well-conditioned triangle it is the fast generator's bound, not zero.
  const Mesh torus = makeTorus(TorusParams{});
  EXPECT_GT(triangleBudget(torus, 0).cpuGenerator, 0.0);
  EXPECT_EQ(triangleBudget(torus, 0, FrameConvention::kUp).cpuGenerator, 0.0) << "cpu-up keeps the double generator";
}

}  // namespace
}  // namespace gsb
