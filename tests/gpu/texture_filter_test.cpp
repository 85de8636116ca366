// The texture-filtering error model of src/verify/texture_sampling.h, measured on the
// driver: an RGBA8 texture of random texels sampled with GL_LINEAR at random texcoords
// in a fragment shader, written to RGBA32F, against sampleLinearRepeat in double. Every
// sample must lie within the model's bound; and the worst sample must use the share of
// the bound documented in docs/equivalence.md (so a model that grew to hide a bug would
// fail too).
#include <gtest/gtest.h>

#include <random>

#include "gpu_fixture.h"
#include "verify/texture_sampling.h"

namespace gsb {
namespace {

GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  EXPECT_EQ(ok, GL_TRUE);
  return s;
}

TEST_F(GpuTest, Rgba8FilteringStaysWithinTheModelledError) {
  constexpr int kTex = 16, kSide = 128;  // 128x128 samples, one per pixel
  std::mt19937 rng(12345);
  ImageRGBA8 tex(kTex, kTex);
  for (auto& b : tex.data) b = std::uint8_t(rng() & 255u);
  std::vector<glm::vec2> uvs(kSide * kSide);
  std::uniform_real_distribution<float> U(-1.0f, 2.0f);
  for (auto& uv : uvs) uv = {U(rng), U(rng)};

  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, 1, GL_RGBA8, kTex, kTex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(t, 0, 0, 0, kTex, kTex, GL_RGBA, GL_UNSIGNED_BYTE, tex.data.data());
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glTextureParameteri(t, p, GL_LINEAR);
  for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T}) glTextureParameteri(t, p, GL_REPEAT);
  // The texcoords come from a RGBA32F texture fetched exactly, so no interpolation error.
  GLuint uvTex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &uvTex);
  glTextureStorage2D(uvTex, 1, GL_RG32F, kSide, kSide);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(uvTex, 0, 0, 0, kSide, kSide, GL_RG, GL_FLOAT, uvs.data());

  const GLuint vs = compile(GL_VERTEX_SHADER,
                            "#version 450 core\nvoid main() { vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);"
                            " gl_Position = vec4(p, 0, 1); }\n");
  const GLuint fs = compile(GL_FRAGMENT_SHADER,
                            "#version 450 core\nlayout(binding=0) uniform sampler2D tex; layout(binding=1) uniform sampler2D uvs;\n"
                            "out vec4 color; void main() { vec2 uv = texelFetch(uvs, ivec2(gl_FragCoord.xy), 0).xy;\n"
                            " color = textureLod(tex, uv, 0.0); }\n");
  const GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  GLuint fbo = 0, rb = 0, vao = 0;
  glCreateFramebuffers(1, &fbo);
  glCreateRenderbuffers(1, &rb);
  glNamedRenderbufferStorage(rb, GL_RGBA32F, kSide, kSide);
  glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  glCreateVertexArrays(1, &vao);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, kSide, kSide);
  glUseProgram(prog);
  glBindTextureUnit(0, t);
  glBindTextureUnit(1, uvTex);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  std::vector<float> out(std::size_t(kSide) * kSide * 4);
  glReadPixels(0, 0, kSide, kSide, GL_RGBA, GL_FLOAT, out.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &rb);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(prog);
  glDeleteShader(vs);
  glDeleteShader(fs);
  glDeleteTextures(1, &t);
  glDeleteTextures(1, &uvTex);

  double worstRatio = 0, worstAbs = 0;
  for (std::size_t i = 0; i < uvs.size(); ++i) {
    const TexelSample s = sampleLinearRepeat(tex, glm::dvec2(uvs[i]));
    for (int c = 0; c < 4; ++c) {
      const double e = std::abs(double(out[4 * i + std::size_t(c)]) - s.value[c]);
      worstAbs = std::max(worstAbs, e);
      worstRatio = std::max(worstRatio, e / s.error[c]);
    }
  }
  RecordProperty("worst_abs", std::to_string(worstAbs));
  RecordProperty("worst_ratio", std::to_string(worstRatio));
  EXPECT_LE(worstRatio, 1.0) << "largest |GL - model| " << worstAbs;
  // Not vacuous: the worst sample uses the share of its bound that docs/equivalence.md
  // (sec. 6, the filtered value) reports for these texels and texcoords, 0.905 (three
  // digits, so at least 0.905 less half the last digit); a model that grew looser would
  // lower it.
  std::printf("largest |GL - model| %.3g, largest error / bound %.6g (docs/equivalence.md: 0.905)\n", worstAbs, worstRatio);
  EXPECT_GE(worstRatio, 0.905 - 5e-4) << "largest |GL - model| " << worstAbs << ": the model is looser than documented";
}

}  // namespace
}  // namespace gsb
