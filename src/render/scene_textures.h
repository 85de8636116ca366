// gsbump render: the textures a pass samples: every material's normal map and base colour,
// the displacement height map, the normalisation cube map, and light 0's shadow map (with
// the framebuffer its depth pass draws into).
#pragma once

#include <memory>
#include <vector>

#include <gsbump/core/image.h>
#include <gsbump/core/shared_defs.h>
#include "render/gl.h"
#include "scene/scene.h"

namespace gsb {

class GpuTexture {
 public:
  explicit GpuTexture(const ImageRGBA8& img);
  ~GpuTexture() { glDeleteTextures(1, &id_); }
  // One-channel float (the displacement height map): exact texelFetch, no filtering.
  explicit GpuTexture(const ImageF& h);
  GpuTexture(const GpuTexture&) = delete;
  GpuTexture& operator=(const GpuTexture&) = delete;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

// The displacement height map: one R32F level, read with texelFetch only
// (shaders/lib/displace.glsl weights the four texels itself), bound to unit kUnitHeightMap.
class HeightTexture {
 public:
  explicit HeightTexture(const ImageF& h) : texture_(h) {}
  void bind() const { glBindTextureUnit(kUnitHeightMap, texture_.id()); }

 private:
  GpuTexture texture_;
};

// Light 0's shadow map: a depth texture compared in the fragment stage (sampler2DShadow,
// GL_LINEAR: 2x2 percentage-closer filtering), clamped to a border of depth 1 (lit).
class ShadowMap {
 public:
  static constexpr int kSize = 2048;
  ShadowMap();
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;
  bool complete() const { return glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE; }
  GLuint fbo() const { return fbo_; }
  void bind() const { glBindTextureUnit(kUnitShadowMap, depth_); }

 private:
  GLuint depth_ = 0, fbo_ = 0;
};

// Textures of every material, uploaded once per pass.
struct SceneTextures {
  std::vector<std::unique_ptr<GpuTexture>> normalMaps, baseColors;
  std::unique_ptr<HeightTexture> height;  // only for a vertex stage that displaces
  GLuint cube = 0;
  SceneTextures(const Scene& scene, bool displaceOnGpu);
  ~SceneTextures();
  SceneTextures(const SceneTextures&) = delete;
  SceneTextures& operator=(const SceneTextures&) = delete;
  void bind(int material) const;
};

}  // namespace gsb
