#include "render/gl_debug.h"

#include "render/gl.h"

namespace gsb {
namespace {

void GLAPIENTRY onDebugMessage(GLenum, GLenum type, GLuint id, GLenum severity, GLsizei length, const GLchar* message, const void* user) {
  std::string text = "GL debug [id " + std::to_string(id) + (type == GL_DEBUG_TYPE_ERROR ? ", error" : "") + "] " +
                     std::string(message, length > 0 ? std::size_t(length) : std::char_traits<char>::length(message));
  static_cast<GlDebugLog*>(const_cast<void*>(user))->record(type == GL_DEBUG_TYPE_ERROR ? GL_DEBUG_SEVERITY_HIGH : severity, text);
}

const char* glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}

}  // namespace

void GlDebugLog::install() {
  if (!glDebugMessageCallback) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onDebugMessage, this);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

void GlDebugLog::record(unsigned severity, const std::string& message) {
  if (severity == GL_DEBUG_SEVERITY_HIGH) failures_.push_back(message);
  else notes_.push_back(message);
}

Status GlDebugLog::take(const char* where) {
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) failures_.push_back(glErrorName(e));
  if (failures_.empty()) return Status::ok();
  std::string msg = std::string("GL reported a failure during ") + where + ":";
  for (const std::string& f : failures_) msg += "\n  " + f;
  failures_.clear();
  return makeError(ErrorCode::kGlError, msg);
}

}  // namespace gsb
