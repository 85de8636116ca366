#include "render/gl_program.h"

#include <gsbump/core/shader_kit.h>

namespace gsb {
namespace {

std::string filesOf(const StageSource& s) {
  std::string f;
  for (std::size_t i = 0; i < s.files.size(); ++i) f += (i ? ", " : "") + std::to_string(i + 1) + "=" + s.files[i];
  return f;
}

Result<GLuint> compileStage(const StageSpec& stage, const std::string& what) {
  Result<StageSource> src = assembleStage(stage.entry, stage.defines);
  if (!src.isOk()) return src.status();
  std::vector<const char*> ptrs;
  for (const std::string& s : src->strings) ptrs.push_back(s.c_str());
  const GLuint sh = glCreateShader(stage.type);
  glShaderSource(sh, GLsizei(ptrs.size()), ptrs.data(), nullptr);
  glCompileShader(sh);
  GLint ok = GL_FALSE, len = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return sh;
  glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
  std::string log(std::size_t(len > 0 ? len : 1), '\0');
  glGetShaderInfoLog(sh, GLsizei(log.size()), nullptr, log.data());
  glDeleteShader(sh);
  return makeError(ErrorCode::kShaderFailed, std::string("shader ") + stage.entry + " failed to compile for " + what +
                                                 " (GLSL 450 core; log source numbers: " + filesOf(src.value()) + "):\n" + log.c_str());
}

}  // namespace

Result<GLuint> buildProgram(const std::vector<StageSpec>& stages, const std::string& what) {
  std::vector<GLuint> shaders;
  for (const StageSpec& s : stages) {
    Result<GLuint> sh = compileStage(s, what);
    if (!sh.isOk()) {
      for (GLuint x : shaders) glDeleteShader(x);
      return sh.status();
    }
    shaders.push_back(sh.value());
  }
  const GLuint prog = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(prog, s);
  glLinkProgram(prog);
  for (GLuint s : shaders) glDeleteShader(s);  // flagged; they stay attached, so the program can be inspected
  GLint ok = GL_FALSE, len = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return prog;
  glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
  std::string log(std::size_t(len > 0 ? len : 1), '\0');
  glGetProgramInfoLog(prog, GLsizei(log.size()), nullptr, log.data());
  glDeleteProgram(prog);
  return makeError(ErrorCode::kShaderFailed, "program for " + what + " failed to link:\n" + log.c_str());
}

FloatTarget::FloatTarget(int w, int h, GLenum format) {
  glCreateFramebuffers(1, &fbo_);
  glCreateRenderbuffers(1, &color_);
  glCreateRenderbuffers(1, &depth_);
  glNamedRenderbufferStorage(color_, format, w, h);
  glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, w, h);
  glNamedFramebufferRenderbuffer(fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
}

FloatTarget::~FloatTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
  glDeleteRenderbuffers(1, &depth_);
}

}  // namespace gsb
