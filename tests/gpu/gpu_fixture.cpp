#include "gpu_fixture.h"

#include <cstdlib>

namespace gsb {

Backend GpuTest::backend() {
  const char* b = std::getenv("GSBUMP_TEST_BACKEND");
  return b && std::string(b) == "osmesa" ? Backend::kOsmesa : Backend::kEgl;
}

void GpuTest::SetUp() {
  auto ctx = createContext({backend(), true});
  ASSERT_TRUE(ctx.isOk()) << ctx.status().message;
  context_ = std::move(ctx.value());
  auto r = Renderer::create(context_->getProcAddress(), true);
  ASSERT_TRUE(r.isOk()) << r.status().message;
  renderer_ = std::move(r.value());
}

void GpuTest::TearDown() {
  if (renderer_) {
    const Status st = renderer_->debugLog().take("test");
    EXPECT_TRUE(st.isOk()) << st.message;
  }
  renderer_.reset();
  context_.reset();
}

Scene GpuTest::scene(const std::string& name, SceneOptions o) {
  auto s = buildScene(name, o);
  EXPECT_TRUE(s.isOk()) << s.status().message;
  return s.isOk() ? std::move(s.value()) : Scene{};
}

}  // namespace gsb
