// gsbump platform: headless OpenGL 4.5 core contexts.
//
// One small file pair per backend (egl_context.cpp, osmesa_context.cpp); nothing above
// this layer knows which backend it runs on. The renderer only receives a
// GetProcAddress function, which glad2 uses to load GL. No backend ever switches to
// another: a failure is reported with the backend's own error (exit code 3).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <gsbump/core/status.h>

namespace gsb {

enum class Backend { kEgl, kOsmesa };

std::string_view backendName(Backend b);
std::optional<Backend> parseBackend(std::string_view name);

using GlProc = void (*)();
using GetProcAddressFn = GlProc (*)(const char* name);

struct ContextOptions {
  Backend backend = Backend::kEgl;
  bool debug = false;  // request a debug context (KHR_debug output)
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual GetProcAddressFn getProcAddress() const = 0;
  // e.g. "EGL 1.5 device platform (EGL_MESA_device_software)" or "OSMesa 22.3.6".
  virtual std::string describe() const = 0;
};

// Creates the context and makes it current on the calling thread.
Result<std::unique_ptr<GlContext>> createContext(const ContextOptions& options);

Result<std::unique_ptr<GlContext>> createEglContext(const ContextOptions& options);
Result<std::unique_ptr<GlContext>> createOsmesaContext(const ContextOptions& options);

}  // namespace gsb
