// GL errors and high-severity debug messages are caught, not ignored.
#include <gtest/gtest.h>

#include "gpu_fixture.h"

namespace gsb {
namespace {

TEST_F(GpuTest, InjectedGlErrorIsReported) {
  glBindTexture(GL_TEXTURE_2D, 0xdeadbeef);  // not a texture name: GL_INVALID_OPERATION
  const Status st = renderer_->debugLog().take("injected fault");
  EXPECT_EQ(st.code, ErrorCode::kGlError);
  EXPECT_NE(st.message.find("GL_INVALID_OPERATION"), std::string::npos) << st.message;
  EXPECT_TRUE(renderer_->debugLog().take("after").isOk()) << "take() must clear what it reported";
}

TEST_F(GpuTest, ContextIsOpenGL45Core) {
  GLint major = 0, minor = 0, mask = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(renderer_->info().renderer.empty());
}

TEST_F(GpuTest, OversizedTargetIsAUsageError) {
  auto img = renderer_->render(scene("brick-wall"), Path::kGs, 1 << 20, 4);
  ASSERT_FALSE(img.isOk());
  EXPECT_EQ(img.status().code, ErrorCode::kUsage);
}

TEST_F(GpuTest, RenderIsDeterministic) {
  const Scene s = scene("torus");
  auto a = renderer_->render(s, Path::kGs, 64, 64), b = renderer_->render(s, Path::kGs, 64, 64);
  ASSERT_TRUE(a.isOk() && b.isOk());
  EXPECT_EQ(a->data, b->data);
}

}  // namespace
}  // namespace gsb
