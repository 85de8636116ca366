// Shader variants: only the code a scene needs, no geometry stage on attribute paths,
// every variant compiles and links, and failures name the file and the features.
#include <gtest/gtest.h>

#include "gpu_fixture.h"
#include "render/shader_library.h"

namespace gsb {
namespace {

int attachedOfType(GLuint program, GLenum type) {
  GLuint shaders[8];
  GLsizei n = 0;
  glGetAttachedShaders(program, 8, &n, shaders);
  int count = 0;
  for (GLsizei i = 0; i < n; ++i) {
    GLint t = 0;
    glGetShaderiv(shaders[i], GL_SHADER_TYPE, &t);
    count += GLenum(t) == type ? 1 : 0;
  }
  return count;
}

const Program& programFor(Renderer& r, const Scene& s, Path p) {
  auto prog = r.programs().get(Renderer::variantFor(s, p));
  if (!prog.isOk()) throw std::runtime_error(prog.status().message);
  return *prog.value();
}

TEST_F(GpuTest, SceneWithoutSpecularCompilesNoSpecularCode) {
  const Scene diffuse = scene("instances"), shiny = scene("brick-wall");
  ASSERT_FALSE(diffuse.features & kFeatureSpecular);
  const Program& d = programFor(*renderer_, diffuse, Path::kGs);
  EXPECT_EQ(d.uniform("u_shininess"), -1);
  EXPECT_EQ(d.uniform("u_specular"), -1);
  for (const std::string& def : fragmentDefines(d.key)) EXPECT_NE(def, "GSB_SPECULAR");
  // Control: the same query finds the uniforms when the scene does ask for specular.
  const Program& s = programFor(*renderer_, shiny, Path::kGs);
  EXPECT_GE(s.uniform("u_shininess"), 0);
  EXPECT_GE(s.uniform("u_specular"), 0);
}

TEST_F(GpuTest, SceneWithoutBaseTextureSamplesNoBaseTexture) {
  const Program& t = programFor(*renderer_, scene("torus"), Path::kCpu);
  EXPECT_EQ(t.uniform("u_baseColor"), -1);
  EXPECT_GE(t.uniform("u_normalMap"), 0);
}

TEST_F(GpuTest, AttributePathsHaveNoGeometryStage) {
  const Scene s = scene("torus");
  for (Path p : allPaths()) {
    const Program& prog = programFor(*renderer_, s, p);
    if (p == Path::kAnalytic && !s.torus) continue;
    EXPECT_EQ(prog.hasGeometryStage, usesGeometryStage(p)) << pathName(p);
    EXPECT_EQ(attachedOfType(prog.id, GL_GEOMETRY_SHADER), usesGeometryStage(p) ? 1 : 0) << pathName(p);
    EXPECT_EQ(attachedOfType(prog.id, GL_VERTEX_SHADER), 1);
    EXPECT_EQ(attachedOfType(prog.id, GL_FRAGMENT_SHADER), 1);
  }
}

TEST_F(GpuTest, GsPathHasNoTangentAttribute) {
  const Program& gs = programFor(*renderer_, scene("brick-wall"), Path::kGs);
  EXPECT_EQ(glGetAttribLocation(gs.id, "a_tangent"), -1);
  const Program& cpu = programFor(*renderer_, scene("brick-wall"), Path::kCpu);
  EXPECT_EQ(glGetAttribLocation(cpu.id, "a_tangent"), 3);
}

TEST_F(GpuTest, EveryVariantCompilesAndLinks) {
  // All material-bit combinations x 1..kMaxLights lights x the six shading setups: a
  // superset of what the scenes and the benchmark reach.
  int linked = 0;
  for (gsb::Setup setup : {gsb::Setup::kGsLengyel, gsb::Setup::kGsKilgard, gsb::Setup::kAttribute, gsb::Setup::kDerivative,
                           gsb::Setup::kAttributePassthroughGs, gsb::Setup::kGsUp})
    for (std::uint32_t bits = 0; bits < 16; ++bits)
      for (int lights = 1; lights <= kMaxLights; ++lights) {
        const VariantKey key{setup, bits | lightCountBits(lights)};
        auto p = renderer_->programs().get(key);
        ASSERT_TRUE(p.isOk()) << describeVariant(key) << ": " << p.status().message;
        ++linked;
      }
  EXPECT_EQ(linked, 6 * 16 * kMaxLights);
  EXPECT_EQ(renderer_->programs().size(), std::size_t(linked));
}

TEST_F(GpuTest, CompileFailureNamesTheFileTheVariantAndTheLog) {
  // Injected fault: zero lights sizes the interface arrays at 0, which GLSL rejects.
  const VariantKey bad{gsb::Setup::kGsLengyel, kFeatureNormalMap | lightCountBits(0)};
  auto p = renderer_->programs().get(bad);
  ASSERT_FALSE(p.isOk());
  EXPECT_EQ(p.status().code, ErrorCode::kShaderFailed);
  const std::string& m = p.status().message;
  EXPECT_NE(m.find(".geom"), std::string::npos) << m;
  EXPECT_NE(m.find("gs + normal-map,lights=0"), std::string::npos) << m;
  EXPECT_NE(m.find("lib/tangent_frame.glsl"), std::string::npos) << m;
  EXPECT_GT(m.size(), m.find(":\n") + 3) << "the driver log must follow";
  static_cast<void>(renderer_->debugLog().take("expected compile failure"));  // Mesa may also log it; not a failure here
}

bool appearsOnce(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos && text.find(needle) == text.rfind(needle);
}

TEST(ShaderLibrary, IncludesAreExpandedOnceAndNumbered) {
  auto s = assembleStage("tangent_setup.geom", {"GSB_LIGHT_COUNT 1", "GSB_PATH_GS"});
  ASSERT_TRUE(s.isOk());
  ASSERT_EQ(s->files.size(), 8u);
  EXPECT_EQ(s->files[0], "tangent_setup.geom");
  EXPECT_EQ(s->files[1], "lib/tangent_frame.glsl");
  EXPECT_EQ(s->files[2], "lib/safe_math.glsl");        // included by tangent_frame.glsl
  EXPECT_EQ(s->files[3], "lib/shared_defs.glsl");      // generated from shaders/shared.defs, included by safe_math.glsl
  EXPECT_EQ(s->files[4], "lib/up_frame.glsl");         // its own include of tangent_frame.glsl is not expanded again
  EXPECT_EQ(s->files[6], "lib/packed_shade_in.glsl");  // expanded under its #ifdef too; the GLSL preprocessor drops it
  EXPECT_EQ(s->files[7], "lib/capture_record.glsl");   // generated too; also includes shared_defs.glsl
  EXPECT_TRUE(appearsOnce(s->joined(), "bool safeNormalize("));
  EXPECT_TRUE(appearsOnce(s->joined(), "const float kDegenerateEps ="));
  const std::string all = s->joined();
  EXPECT_EQ(all.rfind("#version 450 core\n", 0), 0u);
  EXPECT_EQ(all.find("#include"), std::string::npos);
  EXPECT_EQ(all.find("struct FrameRows"), all.rfind("struct FrameRows")) << "lib included twice";
}

}  // namespace
}  // namespace gsb
