// The geometry stage's interface variants (render/program_cache.h GsStageBits) change only
// how the values travel between the stages: every variant captures the frames of the plain
// gs program and draws its pixels, bit for bit, on every scene and feature that reaches a
// geometry stage (shadow coordinate, displacement, placement). The comparison is shown to
// see a difference (an injected fault), and the bits are refused where no geometry stage runs.
#include <gtest/gtest.h>

#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "gpu_fixture.h"

namespace gsb {
namespace {

// Floats of the two captures (every field the geometry stage writes) that are not the same bits.
std::size_t capturedDifferences(const std::vector<std::vector<CapturedCorner>>& a, const std::vector<std::vector<CapturedCorner>>& b,
                                int lights) {
  if (a.size() != b.size()) return SIZE_MAX;
  std::size_t differ = 0;
  const auto cmp = [&](const glm::vec3& x, const glm::vec3& y) {
    for (int c = 0; c < 3; ++c) differ += std::memcmp(&x[c], &y[c], sizeof(float)) != 0;
  };
  for (std::size_t d = 0; d < a.size(); ++d) {
    if (a[d].size() != b[d].size()) return SIZE_MAX;
    for (std::size_t i = 0; i < a[d].size(); ++i) {
      const CapturedCorner &x = a[d][i], &y = b[d][i];
      cmp(x.t, y.t), cmp(x.b, y.b), cmp(x.n, y.n), cmp(x.viewTs, y.viewTs), cmp(x.position, y.position);
      for (int k = 0; k < lights; ++k) cmp(x.lightTs[std::size_t(k)], y.lightTs[std::size_t(k)]);
      differ += x.flags != y.flags;
    }
  }
  return differ;
}

std::size_t pixelDifferences(const ImageF& a, const ImageF& b) {
  if (a.data.size() != b.data.size()) return SIZE_MAX;
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.data.size(); ++k) differ += std::memcmp(&a.data[k], &b.data[k], sizeof(float)) != 0;
  return differ;
}

struct Case {
  std::string label;
  Scene scene;
};

class GsStageVariants : public GpuTest {
 protected:
  std::vector<Case> cases() {
    std::vector<Case> c;
    for (const SceneInfo& info : sceneCatalog()) c.push_back({info.name, scene(info.name)});
    SceneOptions shadowed;
    shadowed.shadows = true;
    c.push_back({"two-planes --shadows", scene("two-planes", shadowed)});
    SceneOptions displaced;
    displaced.displace = 0.05f;
    c.push_back({"torus --displace", scene("torus", displaced)});
    Scene placed = scene("instances");
    for (Draw& d : placed.draws)
      d.placement = glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(1, 2, 0.5f)), glm::vec3(1.3f, 0.6f, 0.9f));
    placed.features |= kFeaturePlacement;
    c.push_back({"instances placed", std::move(placed)});
    return c;
  }
};

TEST_F(GsStageVariants, EveryVariantCapturesAndDrawsWhatGsDoes) {
  const std::vector<Case> all = cases();
  int compared = 0;
  for (const Case& c : all)
    for (Path path : {Path::kGs, Path::kGsKilgard, Path::kUp}) {
      auto plainFrames = renderer_->captureFrames(c.scene, path);
      auto plainImage = renderer_->render(c.scene, path, 64, 64);
      ASSERT_TRUE(plainFrames.isOk() && plainImage.isOk()) << c.label << " " << pathName(path);
      // Every combination on gs; the three together on the other geometry-stage methods.
      for (std::uint32_t bits = 1; bits <= kGsStageAll; ++bits) {
        if (path != Path::kGs && bits != kGsStageAll) continue;
        SetupOptions o;
        o.gsStage = bits;
        auto frames = renderer_->captureFrames(c.scene, path, o);
        auto image = renderer_->render(c.scene, path, 64, 64, o);
        ASSERT_TRUE(frames.isOk()) << frames.status().message;
        ASSERT_TRUE(image.isOk()) << image.status().message;
        const std::string what = c.label + " " + std::string(pathName(path)) + " " + gsStageName(bits);
        EXPECT_EQ(capturedDifferences(plainFrames.value(), frames.value(), int(c.scene.lights.size())), 0u) << what;
        EXPECT_EQ(pixelDifferences(plainImage.value(), image.value()), 0u) << what;
        ++compared;
      }
    }
  EXPECT_EQ(compared, int(all.size()) * (7 + 2));
}

// Control: the same comparisons see a known bug (B = -B) in the packed program.
TEST_F(GsStageVariants, TheComparisonSeesAFault) {
  const Scene s = scene("torus");
  auto plainFrames = renderer_->captureFrames(s, Path::kGs);
  auto plainImage = renderer_->render(s, Path::kGs, 64, 64);
  SetupOptions o;
  o.gsStage = kGsStageAll;
  o.fault = Fault::kFlipBitangent;
  auto frames = renderer_->captureFrames(s, Path::kGs, o);
  auto image = renderer_->render(s, Path::kGs, 64, 64, o);
  ASSERT_TRUE(plainFrames.isOk() && plainImage.isOk() && frames.isOk() && image.isOk());
  EXPECT_GT(capturedDifferences(plainFrames.value(), frames.value(), int(s.lights.size())), 0u);
  EXPECT_GT(pixelDifferences(plainImage.value(), image.value()), 0u);
}

TEST_F(GsStageVariants, RefusedWithoutAGeometryStage) {
  const Scene s = scene("torus");
  SetupOptions o;
  o.gsStage = kGsPackedOutputs;
  for (Path p : {Path::kCpu, Path::kCpuSmooth, Path::kDerivative, Path::kCompute}) {
    auto r = renderer_->render(s, p, 16, 16, o);
    ASSERT_FALSE(r.isOk()) << pathName(p);
    EXPECT_EQ(r.status().code, ErrorCode::kUsage);
    EXPECT_NE(r.status().message.find("geometry-stage"), std::string::npos) << r.status().message;
  }
  o.gsStage = kGsStageAll + 1;  // a bit no variant has
  EXPECT_FALSE(renderer_->render(s, Path::kGs, 16, 16, o).isOk());
  // The program cache refuses the bits on a setup without a geometry stage, too.
  VariantKey key{Setup::kAttribute, s.features};
  key.gsStage = kGsPackedOutputs;
  EXPECT_FALSE(renderer_->programs().get(key).isOk());
}

}  // namespace
}  // namespace gsb
