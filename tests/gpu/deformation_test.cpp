// Deformation (core/deformation.h, lib/deform.glsl): the gs vertex stage and the compute
// setup morph and skin a draw's mesh to the bit as the CPU does, so every path builds
// its frames from the same deformed triangles and the equivalence checks hold at every
// pose; a vertex stage that leaves the normal unskinned, or ignores a morph weight, is
// caught by them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "check/comparison.h"
#include "gpu_fixture.h"

namespace gsb {
namespace {

// The torus bent about a hinge: joint 0 fixed, joint 1 turning by `degrees` about +Z
// through (0, 0.2, 0); each vertex's weight on joint 1 rises linearly with y across the
// hinge, a second influence set carries a small third joint, and two morph targets
// swell the surface along its normal (with normal deltas) and shift it in x (positions only).
Scene deformedTorus(const Scene& base, double degrees, float swell, float shift) {
  Scene s = base;
  const Mesh& m = s.meshes[0];
  auto d = std::make_shared<Deformer>();
  d->influences.resize(2);
  d->targets.resize(2);
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    const glm::vec3 p = m.positions[v];
    const float w1 = std::clamp((p.y + 0.3f) / 0.6f, 0.0f, 1.0f);
    d->influences[0].joints.emplace_back(0, 1, 0, 0);
    d->influences[0].weights.emplace_back(0.9f * (1 - w1), 0.9f * w1, 0, 0);
    d->influences[1].joints.emplace_back(2, 0, 0, 0);
    d->influences[1].weights.emplace_back(0.1f, 0, 0, 0);
    d->targets[0].positions.push_back(m.normals[v] * (0.1f * std::sin(3 * p.x)));
    d->targets[0].normals.push_back(glm::vec3(0.05f * std::cos(3 * p.x), 0, 0));
    d->targets[1].positions.emplace_back(0.2f, 0, 0);
  }
  s.deformers = {d};
  const double r = degrees * 3.14159265358979323846 / 180.0;
  glm::dmat4 hinge(1.0);
  hinge[0] = {std::cos(r), std::sin(r), 0, 0};
  hinge[1] = {-std::sin(r), std::cos(r), 0, 0};
  const glm::dmat4 toHinge = glm::dmat4(1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0.2, 0, 1.0);
  const glm::dmat4 fromHinge = glm::inverse(toHinge);
  glm::dmat4 small(1.0);
  small[3] = {0.05, -0.02, 0.03, 1};
  auto pose = std::make_shared<DrawPose>();
  jointMatricesOf({glm::dmat4(1.0), toHinge * hinge * fromHinge, small}, {glm::dmat4(1.0), glm::dmat4(1.0), glm::dmat4(1.0)}, *pose);
  pose->weights = {swell, shift};
  for (Draw& dr : s.draws) dr.pose = pose;
  s.features |= kFeatureDeform;
  return s;
}

TEST_F(GpuTest, GpuDeformationIsBitEqualToTheCpu) {
  const Scene base = scene("torus");
  for (double deg : {0.0, 35.0, 90.0}) {
    const Scene s = deformedTorus(base, deg, 0.7f, 0.3f);
    ASSERT_TRUE(validateScene(s)) << validateScene(s).message;
    for (Path path : {Path::kGs, Path::kCompute}) {
      auto cap = renderer_->captureFrames(s, path);
      ASSERT_TRUE(cap.isOk()) << cap.status().message;
      Mesh scratch;
      const Mesh& m = surfaceMesh(s, s.draws[0], scratch);
      ASSERT_EQ(cap.value()[0].size(), m.indices.size());
      std::size_t bad = 0, moved = 0;
      for (std::size_t c = 0; c < m.indices.size(); ++c) {
        bad += cap.value()[0][c].position == m.positions[m.indices[c]] ? 0 : 1;
        moved += m.positions[m.indices[c]] == base.meshes[0].positions[m.indices[c]] ? 0 : 1;
      }
      std::printf("deformation %s at %.0f degrees: %zu corners, %zu positions differ from the CPU's, %zu moved\n",
                  std::string(method(path).name).c_str(), deg, m.indices.size(), bad, moved);
      EXPECT_EQ(bad, 0u) << method(path).name << " at " << deg << " degrees, of " << m.indices.size() << " corners";
      EXPECT_GT(moved, m.indices.size() / 2) << "the deformation moves the mesh";
    }
  }
}

TEST_F(GpuTest, DeformedScenesPassTheEquivalenceChecks) {
  const Scene base = scene("torus");
  for (double deg : {0.0, 60.0, 120.0}) {
    const Scene s = deformedTorus(base, deg, 1.0f, 0.5f);
    auto r = runComparison(*renderer_, s, 96, 96, {});
    ASSERT_TRUE(r.isOk()) << r.status().message;
    for (const char* check : {"frames:gs", "frames:compute", "pixels:gs:cpu", "pixels:gs:reference", "pixels:compute:cpu"}) {
      const BudgetCheck* c = findCheck(r.value(), check);
      ASSERT_NE(c, nullptr) << check;
      EXPECT_TRUE(c->pass()) << check << " at " << deg << " degrees";
    }
  }
}

// The faults a skinning vertex stage is known for: each must fail the checks.
TEST_F(GpuTest, UnskinnedNormalAndIgnoredMorphWeightAreCaught) {
  const Scene base = scene("torus");
  for (Fault f : {Fault::kNormalUnskinned, Fault::kMorphWeightIgnored}) {
    const Scene s = deformedTorus(base, 90.0, 1.0f, 0.5f);
    ComparisonOptions o;
    o.fault = f;
    auto r = runComparison(*renderer_, s, 96, 96, o);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    const BudgetCheck* gsCpu = findCheck(r.value(), "pixels:gs:cpu");
    ASSERT_NE(gsCpu, nullptr);
    EXPECT_FALSE(gsCpu->pass()) << faultName(f);
    EXPECT_FALSE(r.value().pass()) << faultName(f);
  }
}

}  // namespace
}  // namespace gsb
