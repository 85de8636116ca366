// The demo's debug views (src/render/debug_views.h) on a headless EGL context, and its
// state handlers without any context: each view shows what it claims to show.
#include <gtest/gtest.h>

#include <cmath>

#include <gsbump/core/tangent_frame.h>
#include "app/demo.h"
#include "platform/context.h"
#include "platform/glfw_window.h"
#include "render/debug_views.h"
#include "render/renderer.h"
#include "verify/reference_shading.h"
#include "verify/stability_battery.h"

namespace gsb {
namespace {

constexpr int kSize = 96;

class DebugViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto ctx = createContext({Backend::kEgl, true});
    ASSERT_TRUE(ctx.isOk()) << ctx.status().message;
    context_ = std::move(ctx.value());
    auto r = Renderer::create(context_->getProcAddress(), true);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    renderer_ = std::move(r.value());
  }
  void TearDown() override {
    if (renderer_) {
      Status st = renderer_->debugLog().take("test");
      EXPECT_TRUE(st.isOk()) << st.message;
    }
  }
  Scene scene(const std::string& name) {
    auto s = buildScene(name, {});
    EXPECT_TRUE(s.isOk()) << s.status().message;
    return s.value();
  }
  ImageF view(const Scene& s, DebugView v, Path p = Path::kGs) {
    auto img = views_.render(s, v, p, kSize, kSize);
    EXPECT_TRUE(img.isOk()) << img.status().message;
    return img.isOk() ? img.value() : ImageF(kSize, kSize, 4);
  }
  static bool background(const ImageF& img, std::size_t p) {
    return img.data[4 * p] == kClearColor.r && img.data[4 * p + 1] == kClearColor.g && img.data[4 * p + 2] == kClearColor.b;
  }

  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
  DebugViews views_;
};

TEST_F(DebugViewTest, HandednessIsRedOnTheMirroredTorusAndGreenOnTheWall) {
  // The torus chart (-6s, 2t) is mirrored: w = -1 on every triangle; brick-wall is not.
  for (const auto& [name, mirrored] : {std::pair{"torus", true}, std::pair{"brick-wall", false}}) {
    const ImageF img = view(scene(name), DebugView::kHandedness);
    std::size_t covered = 0, red = 0;
    for (std::size_t p = 0; p < std::size_t(kSize) * kSize; ++p) {
      if (background(img, p)) continue;
      ++covered;
      red += img.data[4 * p] > img.data[4 * p + 1];
    }
    EXPECT_GT(covered, 1000u) << name;
    EXPECT_EQ(red, mirrored ? covered : 0u) << name;
  }
}

TEST_F(DebugViewTest, NormalMapViewOfTheWallPointsAlongItsNormal) {
  // The wall's normal is +z: the perturbed normal stays near it (blue channel > 0.75,
  // i.e. n.z > 0.5) and the brick bevels tilt it in x and y somewhere.
  const ImageF img = view(scene("brick-wall"), DebugView::kNormalMap);
  std::size_t covered = 0, mostlyZ = 0, tilted = 0;
  for (std::size_t p = 0; p < std::size_t(kSize) * kSize; ++p) {
    if (background(img, p)) continue;
    ++covered;
    mostlyZ += img.data[4 * p + 2] > 0.75f;
    tilted += std::abs(img.data[4 * p] - 0.5f) > 0.1f || std::abs(img.data[4 * p + 1] - 0.5f) > 0.1f;
  }
  EXPECT_GT(covered, 1000u);
  EXPECT_EQ(mostlyZ, covered);
  EXPECT_GT(tilted, 0u);
}

TEST_F(DebugViewTest, KilgardsFrameShowsInTheNormalMapViewOnShearedUvs) {
  // 31 degrees between the conventions on the sheared plane; none on the wall. Flat
  // texels (n = +z) give N in both frames, so only the brick bevels can differ.
  const auto differing = [&](const std::string& name) {
    const Scene s = scene(name);
    const ImageF a = view(s, DebugView::kNormalMap, Path::kGs), b = view(s, DebugView::kNormalMap, Path::kGsKilgard);
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.data.size(); ++i) n += std::abs(a.data[i] - b.data[i]) > 0.02f;
    return n;
  };
  EXPECT_GT(differing("sheared"), 300u);
  EXPECT_EQ(differing("brick-wall"), 0u);
}

TEST_F(DebugViewTest, FrameLinesAreRedGreenAndBlue) {
  const ImageF img = view(scene("torus"), DebugView::kTangentFrames);
  std::size_t red = 0, green = 0, blue = 0;
  for (std::size_t p = 0; p < std::size_t(kSize) * kSize; ++p) {
    const float r = img.data[4 * p], g = img.data[4 * p + 1], b = img.data[4 * p + 2];
    red += r == 1.0f && g == 0.0f && b == 0.0f;
    green += r == 0.0f && g == 1.0f && b == 0.0f;
    blue += r == 0.0f && b == 1.0f;
  }
  EXPECT_GT(red, 20u);
  EXPECT_GT(green, 20u);
  EXPECT_GT(blue, 20u);
}

TEST_F(DebugViewTest, FallbackMaskMarksTheTrianglesThatTookAFallback) {
  // A battery case whose every corner takes a flagged fallback, against the torus (none).
  const std::vector<StabilityCase> battery = stabilityBattery();
  const StabilityCase* flagged = nullptr;
  for (const StabilityCase& c : battery)
    if (!c.rejected && !c.upRule && !c.zeroTexelMap && (c.expectedFlags & kFlagUvDegenerate)) {
      flagged = &c;
      break;
    }
  ASSERT_NE(flagged, nullptr);
  const Scene caseScene = makeCaseScene(flagged->name, flagged->mesh, false);
  const ImageF mask = view(caseScene, DebugView::kFallbackMask);
  auto shaded = renderer_->render(caseScene, Path::kGs, kSize, kSize);
  ASSERT_TRUE(shaded.isOk()) << shaded.status().message;
  const FallbackOverlay o = fallbackOverlay(shaded.value(), mask);
  EXPECT_GT(o.flaggedPixels, 100u) << flagged->name;
  EXPECT_EQ(o.nonFinitePixels, 0u) << flagged->name;

  const Scene torus = scene("torus");
  auto torusShaded = renderer_->render(torus, Path::kGs, kSize, kSize);
  ASSERT_TRUE(torusShaded.isOk());
  EXPECT_EQ(fallbackOverlay(torusShaded.value(), view(torus, DebugView::kFallbackMask)).flaggedPixels, 0u);
}

TEST(FallbackOverlay, NonFinitePixelsTurnMagenta) {
  ImageF shaded(2, 1, 4), mask(2, 1, 4);
  shaded.data = {0.5f, 0.5f, 0.5f, 1.0f, std::nanf(""), 0.0f, 0.0f, 1.0f};
  const FallbackOverlay o = fallbackOverlay(shaded, mask);
  EXPECT_EQ(o.nonFinitePixels, 1u);
  EXPECT_EQ(o.flaggedPixels, 0u);
  EXPECT_EQ(o.image.data[4], 1.0f);
  EXPECT_EQ(o.image.data[5], 0.0f);
  EXPECT_EQ(o.image.data[6], 1.0f);
}

// ------------------------------------------------------------------ handlers, no context

DemoState stateFor(const std::string& name) {
  DemoState s;
  s.scene = name;
  auto built = buildDemoScene(s, {});
  EXPECT_TRUE(built.isOk());
  syncWithScene(s, built.value());
  return s;
}

TEST(DemoControls, TheDefaultOrbitIsTheSceneCamera) {
  for (const SceneInfo& i : sceneCatalog()) {
    const DemoState s = stateFor(i.name);
    const Camera c = orbitCamera(s.baseCamera, defaultOrbit(s.baseCamera));
    EXPECT_LT(glm::length(c.eye - s.baseCamera.eye), 1e-5f * glm::length(s.baseCamera.eye - s.baseCamera.target)) << i.name;
  }
}

TEST(DemoControls, EveryBoundKeyChangesTheState) {
  // Keys as the window delivers them; each one must leave a different state behind.
  const int keys[] = {'H',      'T', 'S', 'P',        'C',          'B', ']', '[', 'V', '3', kKeyLeft, kKeyRight, kKeyUp,
                      kKeyDown, '=', '-', kKeyPageUp, kKeyPageDown, 'J', 'L', 'I', 'K', 'U', 'O',      'Q'};
  for (int key : keys) {
    DemoState s = stateFor("torus");
    const DemoState before = s;
    ASSERT_TRUE(demoKey(s, key, 0)) << key;
    const bool changed = s.help != before.help || s.overlay != before.overlay || s.quit != before.quit || s.scene != before.scene ||
                         s.path != before.path || s.diffPath != before.diffPath || s.bump != before.bump || s.strength != before.strength ||
                         s.view != before.view || s.view3d.orbit.has_value() || s.view3d.light.has_value();
    EXPECT_TRUE(changed) << "key " << key;
  }
  DemoState s;
  EXPECT_FALSE(demoKey(s, 'Y', 0));
}

TEST(DemoControls, SceneKeyCyclesThroughTheMeshFileWhenGiven) {
  DemoState s;
  s.scene = "sheared";  // the catalogue's last scene
  ASSERT_TRUE(demoKey(s, 'S', 0));
  EXPECT_EQ(s.scene, "brick-wall") << "without --mesh the cycle wraps to the first scene";
  s.scene = "sheared";
  s.hasMesh = true;
  ASSERT_TRUE(demoKey(s, 'S', 0));
  EXPECT_EQ(s.scene, "mesh");
  ASSERT_TRUE(demoKey(s, 'S', 0));
  EXPECT_EQ(s.scene, "brick-wall");
  ASSERT_TRUE(demoKey(s, 'S', kModShift));
  EXPECT_EQ(s.scene, "mesh");
}

TEST(DemoControls, ResetReturnsToTheSceneView) {
  DemoState s = stateFor("sheared");
  demoDrag(s, 30, 10, kButtonLeft, 0);
  demoDrag(s, 5, 5, kButtonLeft, kModControl);
  ASSERT_TRUE(s.view3d.orbit && s.view3d.light);
  demoKey(s, 'R', 0);
  EXPECT_FALSE(s.view3d.orbit || s.view3d.light);
}

TEST(DemoControls, PitchAndZoomStayInRange) {
  DemoState s = stateFor("torus");
  for (int i = 0; i < 40; ++i) demoKey(s, kKeyUp, 0), demoScroll(s, 5);
  EXPECT_LE(s.view3d.orbit->pitchDeg, kMaxPitchDeg);
  EXPECT_GE(s.view3d.orbit->distance, 0.2f * glm::length(s.baseCamera.eye - s.baseCamera.target) * 0.999f);
}

TEST(DemoScript, TokensParseOrNameTheBadOne) {
  auto ok = parseScript("S shift+P ] left drag:3,-4 ctrl+drag:1,1 rdrag:2,2 scroll:-1.5");
  ASSERT_TRUE(ok.isOk()) << ok.status().message;
  ASSERT_EQ(ok->size(), 8u);
  EXPECT_EQ(ok.value()[1].mods, int(kModShift));
  EXPECT_EQ(ok.value()[4].kind, ScriptStep::kDrag);
  EXPECT_EQ(ok.value()[4].dy, -4.0);
  EXPECT_EQ(ok.value()[6].button, int(kButtonRight));
  EXPECT_EQ(ok.value()[7].dy, -1.5);
  for (const char* bad : {"drag:1", "scroll:x", "Y", "zz", ""}) {
    auto r = parseScript(bad);
    EXPECT_FALSE(r.isOk()) << bad;
    EXPECT_EQ(r.status().code, ErrorCode::kUsage) << bad;
  }
}

}  // namespace
}  // namespace gsb
