// A GL 4.5 core context on the backend named by GSBUMP_TEST_BACKEND (egl or osmesa),
// with KHR_debug output on: every test ends by asserting that GL reported no error and
// no high-severity message.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "platform/context.h"
#include "render/renderer.h"

namespace gsb {

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  static Backend backend();
  Scene scene(const std::string& name, SceneOptions o = {});

  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace gsb
