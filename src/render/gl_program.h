// gsbump render: compiling and linking programs from shaders/, and the RGBA32F render
// target every pass draws into. Shared by the program cache (the paths under test) and
// the debug views, so both report a failing shader the same way.
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/status.h>
#include "render/gl.h"

namespace gsb {

struct StageSpec {
  GLenum type;                       // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
  const char* entry;                 // file under shaders/
  std::vector<std::string> defines;  // "NAME" or "NAME VALUE"
};

// Compiles every stage (assembleStage: #version, defines, includes) and links them.
// A failure is kShaderFailed naming the file, `what` (e.g. "variant 'gs + ...'"), the
// source-string numbers of the files the log refers to, and the driver's log.
Result<GLuint> buildProgram(const std::vector<StageSpec>& stages, const std::string& what);

// A colour renderbuffer of `format` plus a 24-bit depth buffer.
class FloatTarget {
 public:
  FloatTarget(int w, int h, GLenum format);
  ~FloatTarget();
  FloatTarget(const FloatTarget&) = delete;
  FloatTarget& operator=(const FloatTarget&) = delete;
  GLuint fbo() const { return fbo_; }
  bool complete() const { return glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE; }

 private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace gsb
