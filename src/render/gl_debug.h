// gsbump render: KHR_debug output and glGetError, collected so that callers (and the
// tests) can fail on them. High-severity debug messages and any GL error count as
// failures; lower severities are kept as notes and printed with --verbose.
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/status.h>

namespace gsb {

class GlDebugLog {
 public:
  // Enables GL_DEBUG_OUTPUT (synchronous) and installs the callback.
  void install();
  // glGetError until GL_NO_ERROR, plus any high-severity messages since the last
  // call; returns kGlError naming them, and clears the log.
  Status take(const char* where);
  const std::vector<std::string>& notes() const { return notes_; }
  void clearNotes() { notes_.clear(); }

  // Used by the callback.
  void record(unsigned severity, const std::string& message);

 private:
  std::vector<std::string> failures_;
  std::vector<std::string> notes_;
};

}  // namespace gsb
