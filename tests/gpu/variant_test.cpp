// Shader variants: only the code a scene needs, no geometry stage on attribute paths,
// every variant compiles and links, and failures name the file and the features.
#include <gtest/gtest.h>

#include <gsbump/core/shader_kit.h>
#include "gpu_fixture.h"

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
  const std::pair<gsb::Setup, FrameConvention> setups[] = {{gsb::Setup::kGeometryFrame, FrameConvention::kLengyel},
                                                           {gsb::Setup::kGeometryFrame, FrameConvention::kKilgard},
                                                           {gsb::Setup::kAttribute, FrameConvention::kLengyel},
                                                           {gsb::Setup::kDerivative, FrameConvention::kLengyel},
                                                           {gsb::Setup::kAttributePassthroughGs, FrameConvention::kLengyel},
                                                           {gsb::Setup::kGeometryFrame, FrameConvention::kUp}};
  for (const auto& [setup, convention] : setups)
    for (std::uint32_t bits = 0; bits < 16; ++bits)
      for (int lights = 1; lights <= kMaxLights; ++lights) {
        const VariantKey key{setup, bits | lightCountBits(lights), false, Fault::kNone, false, 0, convention};
        auto p = renderer_->programs().get(key);
        ASSERT_TRUE(p.isOk()) << describeVariant(key) << ": " << p.status().message;
        ++linked;
      }
  EXPECT_EQ(linked, 6 * 16 * kMaxLights);
  EXPECT_EQ(renderer_->programs().size(), std::size_t(linked));
}

TEST_F(GpuTest, CompileFailureNamesTheFileTheVariantAndTheLog) {
  // Injected fault: zero lights sizes the interface arrays at 0, which GLSL rejects.
  const VariantKey bad{gsb::Setup::kGeometryFrame, kFeatureNormalMap | lightCountBits(0)};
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

TEST(ShaderKit, IncludesAreGuardedAndNumbered) {
  auto s = assembleStage("tangent_setup.geom", {"GSB_LIGHT_COUNT 1", "GSB_FRAME_LENGYEL"});
  ASSERT_TRUE(s.isOk()) << s.status().message;
  EXPECT_EQ(s->files[0], "tangent_setup.geom");
  EXPECT_EQ(s->files[1], "lib/frame_kernel.glsl");
  EXPECT_EQ(s->files[2], "lib/tangent_frame.glsl");
  EXPECT_EQ(s->files[3], "lib/safe_math.glsl");    // included by tangent_frame.glsl
  EXPECT_EQ(s->files[4], "lib/shared_defs.glsl");  // generated from shaders/shared.defs, included by safe_math.glsl
  EXPECT_EQ(s->files[5], "kernels/lengyel.glsl");  // expanded under its #if; the GLSL preprocessor keeps one kernel
  EXPECT_EQ(s->files[6], "kernels/kilgard.glsl");
  EXPECT_EQ(s->files[7], "kernels/up.glsl");
  EXPECT_EQ(s->files[8], "lib/up_frame.glsl");
  const std::string all = s->joined();
  EXPECT_EQ(all.rfind("#version 450 core\n", 0), 0u);
  EXPECT_EQ(all.find("#include"), std::string::npos);
  // Each file once per place it is included, inside its own guard: the GLSL preprocessor keeps the first
  // copy it reaches, whichever #if it sits under.
  EXPECT_NE(all.find("#ifndef GSB_INCLUDED_2\n#define GSB_INCLUDED_2\n#line 1 2\n"), std::string::npos);
  EXPECT_TRUE(appearsOnce(all, "#define GSB_INCLUDED_5\n"));
  EXPECT_GT(all.find("struct FrameRows"), all.find("#ifndef GSB_INCLUDED_2"));
}

TEST(ShaderKit, AnUnknownFileOrAMethodWithoutTheStageIsRefusedByName) {
  auto missing = assembleStage("no_such.geom", {});
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.status().code, ErrorCode::kUsage);
  EXPECT_NE(missing.status().message.find("'no_such.geom'"), std::string::npos) << missing.status().message;
  auto cpuGeometry = setupStageSource(Path::kCpu, ShaderStage::kGeometry, kFeatureNormalMap | lightCountBits(1));
  ASSERT_FALSE(cpuGeometry.isOk());
  EXPECT_NE(cpuGeometry.status().message.find("'cpu' has no geometry stage"), std::string::npos) << cpuGeometry.status().message;
  auto compute = setupStageSource(Path::kCompute, ShaderStage::kVertex, lightCountBits(1));
  EXPECT_FALSE(compute.isOk());
  auto noLights = setupStageSource(Path::kGs, ShaderStage::kFragment, kFeatureNormalMap);
  ASSERT_FALSE(noLights.isOk());
  EXPECT_NE(noLights.status().message.find("light count 0"), std::string::npos) << noLights.status().message;
}

// The kit's recipe is the renderer's: for every geometry-stage method and feature combination a
// scene reaches, the program cache compiles the kit's entry files with the kit's defines (plus none).
TEST(ShaderKit, TheRecipeIsTheRenderersVariant) {
  for (Path p : {Path::kGs, Path::kGsKilgard, Path::kUp, Path::kCpu, Path::kMikktspace, Path::kDerivative})
    for (std::uint32_t bits = 0; bits < 128; ++bits) {
      const std::uint32_t features = bits | lightCountBits(2);
      Scene scene;
      scene.features = features;
      const VariantKey key = Renderer::variantFor(scene, p);
      const auto recipe = [&](ShaderStage st) { return setupStageRecipe(p, st, features); };
      ASSERT_TRUE(recipe(ShaderStage::kVertex).isOk());
      EXPECT_EQ(recipe(ShaderStage::kVertex)->entry, vertexEntry(key)) << pathName(p);
      EXPECT_EQ(recipe(ShaderStage::kVertex)->defines, vertexDefines(key)) << pathName(p) << " " << describeVariant(key);
      EXPECT_EQ(recipe(ShaderStage::kFragment)->defines, fragmentDefines(key)) << pathName(p) << " " << describeVariant(key);
      if (geometryEntry(key)) {
        EXPECT_EQ(recipe(ShaderStage::kGeometry)->entry, geometryEntry(key));
        EXPECT_EQ(recipe(ShaderStage::kGeometry)->defines, geometryDefines(key)) << pathName(p) << " " << describeVariant(key);
      }
    }
}

}  // namespace
}  // namespace gsb
