// shaders/shared.defs read both ways: a compute shader that includes the embedded
// lib/shared_defs.glsl writes every shared value by its GLSL name, and each must equal the
// C++ value of the same name in core/shared_defs.h to the bit (the reals as float32,
// which the generator guarantees holds them exactly). This is where a literal that the
// GLSL compiler parses differently from the C++ one, or a name whose value differs
// between the two generated files, would show.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include <gsbump/core/shader_kit.h>
#include <gsbump/core/shared_defs.h>
#include "gpu_fixture.h"
#include "render/gl.h"
#include "render/gl_program.h"
#include "render/program_cache.h"

namespace gsb {
namespace {

constexpr std::size_t kReals = std::size(kSharedReals), kInts = std::size(kSharedInts);

// The shader's values: the reals' bit patterns, then the integers.
std::vector<std::uint32_t> valuesFromGlsl(std::string& log) {
  Result<std::string> defs = shaderSource("lib/shared_defs.glsl");
  if (!defs.isOk()) {
    log = defs.status().message;
    return {};
  }
  std::string src = "#version 450 core\nlayout(local_size_x = 1) in;\n" + defs.value() +
                    "layout(std430, binding = 0) buffer Out { uint v[]; };\nvoid main() {\n";
  std::size_t i = 0;
  for (const SharedReal& r : kSharedReals) src += "  v[" + std::to_string(i++) + "] = floatBitsToUint(" + r.name + ");\n";
  for (const SharedInt& n : kSharedInts) src += "  v[" + std::to_string(i++) + "] = uint(" + n.name + ");\n";
  src += "}\n";
  const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  const char* text = src.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[4096] = {};
    glGetShaderInfoLog(shader, sizeof buf, nullptr, buf);
    log = buf;
    glDeleteShader(shader);
    return {};
  }
  const GLuint prog = glCreateProgram();
  glAttachShader(prog, shader);
  glLinkProgram(prog);
  glDeleteShader(shader);
  std::vector<std::uint32_t> out(i, 0xdeadbeefu);
  GLuint buffer = 0;
  glCreateBuffers(1, &buffer);
  glNamedBufferStorage(buffer, GLsizeiptr(out.size() * 4), out.data(), GL_MAP_READ_BIT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);
  glUseProgram(prog);
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(buffer, 0, GLsizeiptr(out.size() * 4), out.data());
  glUseProgram(0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
  glDeleteBuffers(1, &buffer);
  glDeleteProgram(prog);
  return out;
}

TEST_F(GpuTest, SharedDefinitionsAreTheSameInGlslAndCpp) {
  ASSERT_GE(kReals, 9u);
  ASSERT_GE(kInts, 18u);
  std::string log;
  const std::vector<std::uint32_t> glsl = valuesFromGlsl(log);
  ASSERT_EQ(glsl.size(), kReals + kInts) << log;
  for (std::size_t i = 0; i < kReals; ++i) {
    const double v = kSharedReals[i].value;
    ASSERT_EQ(double(float(v)), v) << kSharedReals[i].name << " is not a float32";
    EXPECT_EQ(glsl[i], std::bit_cast<std::uint32_t>(float(v)))
        << kSharedReals[i].name << ": GLSL " << std::bit_cast<float>(glsl[i]) << ", C++ " << v;
  }
  for (std::size_t i = 0; i < kInts; ++i) EXPECT_EQ(glsl[kReals + i], std::uint32_t(kSharedInts[i].value)) << kSharedInts[i].name;
}

// The capture record: the byte offsets the geometry stage declares, from GL's own
// reflection of the linked capture program, are 4 x captureLayout()'s float offsets, for
// one and for several lights.
TEST_F(GpuTest, CaptureRecordLayoutIsTheSameInGlslAndCpp) {
  for (int lights : {1, 3}) {
    Scene s = scene("brick-wall");
    s.lights.resize(std::size_t(lights), s.lights[0]);
    s.features = (s.features & ~lightCountBits(lightCountOf(s.features))) | lightCountBits(lights);
    VariantKey key = Renderer::variantFor(s, Path::kGs);
    key.capture = true;
    auto prog = buildProgram({{GL_VERTEX_SHADER, vertexEntry(key), vertexDefines(key)},
                              {GL_GEOMETRY_SHADER, geometryEntry(key), geometryDefines(key)},
                              {GL_FRAGMENT_SHADER, fragmentEntry(key), fragmentDefines(key)}},
                             "capture layout test");
    ASSERT_TRUE(prog.isOk()) << prog.status().message;
    const CaptureLayout layout = captureLayout(std::size_t(lights));
    const std::pair<const char*, std::size_t> fields[] = {{"cap_t", layout.t},
                                                          {"cap_b", layout.b},
                                                          {"cap_n", layout.n},
                                                          {"cap_viewTs", layout.viewTs},
                                                          {"cap_lightTs[0]", layout.lightTs},
                                                          {"cap_flags", layout.flags},
                                                          {"cap_position", layout.position}};
    for (const auto& [name, offset] : fields) {
      const GLuint index = glGetProgramResourceIndex(prog.value(), GL_TRANSFORM_FEEDBACK_VARYING, name);
      ASSERT_NE(index, GL_INVALID_INDEX) << name;
      const GLenum props[] = {GL_OFFSET};
      GLint bytes = -1;
      glGetProgramResourceiv(prog.value(), GL_TRANSFORM_FEEDBACK_VARYING, index, 1, props, 1, nullptr, &bytes);
      EXPECT_EQ(std::size_t(bytes), 4 * offset) << name << ", " << lights << " lights";
    }
    GLint stride = 0;
    const GLenum strideProp[] = {GL_TRANSFORM_FEEDBACK_BUFFER_STRIDE};
    glGetProgramResourceiv(prog.value(), GL_TRANSFORM_FEEDBACK_BUFFER, 0, 1, strideProp, 1, nullptr, &stride);
    EXPECT_EQ(std::size_t(stride), 4 * layout.floats) << lights << " lights";
    glDeleteProgram(prog.value());
  }
}

}  // namespace
}  // namespace gsb
