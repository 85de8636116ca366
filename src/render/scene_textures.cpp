// gsbump render: the textures a pass samples (render/scene_textures.h).
#include "render/scene_textures.h"

#include <cstddef>

namespace gsb {

GpuTexture::GpuTexture(const ImageRGBA8& img) {
  glCreateTextures(GL_TEXTURE_2D, 1, &id_);
  glTextureStorage2D(id_, 1, GL_RGBA8, img.width, img.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(id_, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.data.data());
  // Bilinear, no mipmaps, repeat: the sampling rules the CPU reference reproduces.
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

GpuTexture::GpuTexture(const ImageF& h) {
  glCreateTextures(GL_TEXTURE_2D, 1, &id_);
  glTextureStorage2D(id_, 1, GL_R32F, h.width, h.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(id_, 0, 0, 0, h.width, h.height, GL_RED, GL_FLOAT, h.data.data());
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

ShadowMap::ShadowMap() {
  glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
  glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, kSize, kSize);
  glTextureParameteri(depth_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(depth_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(depth_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTextureParameteri(depth_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTextureParameterfv(depth_, GL_TEXTURE_BORDER_COLOR, border);
  glTextureParameteri(depth_, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTextureParameteri(depth_, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glCreateFramebuffers(1, &fbo_);
  glNamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
  glNamedFramebufferDrawBuffer(fbo_, GL_NONE);
  glNamedFramebufferReadBuffer(fbo_, GL_NONE);
}

ShadowMap::~ShadowMap() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &depth_);
}

SceneTextures::SceneTextures(const Scene& scene, bool displaceOnGpu) {
  if (displaceOnGpu && scene.displacement) height = std::make_unique<HeightTexture>(*scene.displacement->height);
  for (const Material& m : scene.materials) {
    normalMaps.push_back((scene.features & kFeatureNormalMap) ? std::make_unique<GpuTexture>(*m.normalMap) : nullptr);
    baseColors.push_back((scene.features & kFeatureBaseTexture) ? std::make_unique<GpuTexture>(*m.baseColor) : nullptr);
  }
  if ((scene.features & kFeatureCubeNormalize) && scene.normalizeCube) {
    const std::vector<ImageRGBA8>& faces = *scene.normalizeCube;
    glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
    glTextureStorage2D(cube, 1, GL_RGBA8, faces[0].width, faces[0].height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 6; ++f)
      glTextureSubImage3D(cube, 0, 0, 0, f, faces[0].width, faces[0].height, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                          faces[std::size_t(f)].data.data());
    glTextureParameteri(cube, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(cube, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(cube, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(cube, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
}

SceneTextures::~SceneTextures() {
  if (cube) glDeleteTextures(1, &cube);
}

void SceneTextures::bind(int material) const {
  if (normalMaps[std::size_t(material)]) glBindTextureUnit(kUnitNormalMap, normalMaps[std::size_t(material)]->id());
  if (baseColors[std::size_t(material)]) glBindTextureUnit(kUnitBaseColor, baseColors[std::size_t(material)]->id());
  if (cube) glBindTextureUnit(kUnitNormalizeCube, cube);
  if (height) height->bind();
}

}  // namespace gsb
