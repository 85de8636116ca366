// EGL backend without a display server: the EGL device platform (EGL_EXT_device_enumeration
// + EGL_EXT_platform_device), which NVIDIA drivers and Mesa both offer, and Mesa's
// surfaceless platform where no device is found. Rendering goes to framebuffer objects,
// so the context is made current with no surface (EGL_KHR_surfaceless_context).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "platform/context.h"

namespace gsb {
namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_BAD_DEVICE_EXT: return "EGL_BAD_DEVICE_EXT";
    default: {
      char b[32];
      std::snprintf(b, sizeof b, "EGL error 0x%x", unsigned(e));
      return b;
    }
  }
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay d, EGLContext c, std::string what) : display_(d), context_(c), what_(std::move(what)) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  GetProcAddressFn getProcAddress() const override {
    return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); };
  }
  std::string describe() const override { return what_; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string what_;
};

// Initialises `display` and makes a current 4.5 core context on it, or says why not.
Result<std::unique_ptr<GlContext>> contextOn(EGLDisplay display, const std::string& what, bool debug) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    return makeError(ErrorCode::kContextFailed, what + ": eglInitialize failed (" + eglErrorName(eglGetError()) + ")");
  const auto fail = [&](const std::string& step) -> Status {
    const std::string msg = what + ": " + step + " (" + eglErrorName(eglGetError()) + ")";
    eglTerminate(display);
    return makeError(ErrorCode::kContextFailed, msg);
  };
  const char* exts = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(exts, "EGL_KHR_surfaceless_context")) {
    eglTerminate(display);
    return makeError(ErrorCode::kContextFailed, what + ": EGL_KHR_surfaceless_context is not supported");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed");
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0) {
    if (!hasExtension(exts, "EGL_KHR_no_config_context")) return fail("no EGLConfig with EGL_OPENGL_BIT");
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   4,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   5,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_CONTEXT_OPENGL_DEBUG,
                                   debug ? EGL_TRUE : EGL_FALSE,
                                   EGL_NONE};
  EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (ctx == EGL_NO_CONTEXT) return fail("eglCreateContext for OpenGL 4.5 core failed");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    const std::string msg = what + ": eglMakeCurrent without a surface failed (" + eglErrorName(eglGetError()) + ")";
    eglDestroyContext(display, ctx);
    eglTerminate(display);
    return makeError(ErrorCode::kContextFailed, msg);
  }
  return std::unique_ptr<GlContext>(
      std::make_unique<EglContext>(display, ctx, what + ", EGL " + std::to_string(major) + "." + std::to_string(minor)));
}

}  // namespace

Result<std::unique_ptr<GlContext>> createEglContext(const ContextOptions& options) {
  const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!clientExts)
    return makeError(ErrorCode::kContextFailed, "backend egl: no EGL client extensions (" + eglErrorName(eglGetError()) +
                                                    "); is an EGL vendor library (libegl-mesa0 or a GPU driver) installed?");
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay || !hasExtension(clientExts, "EGL_EXT_platform_base"))
    return makeError(ErrorCode::kContextFailed, "backend egl: EGL_EXT_platform_base is not supported");

  std::string tried;
  // 1. The device platform: every enumerated device, in order.
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (queryDevices && hasExtension(clientExts, "EGL_EXT_platform_device")) {
    EGLint n = 0;
    queryDevices(0, nullptr, &n);
    std::vector<EGLDeviceEXT> devices(std::size_t(n > 0 ? n : 0));
    if (n > 0 && queryDevices(n, devices.data(), &n)) {
      for (EGLint i = 0; i < n; ++i) {
        const char* devExts = queryDeviceString ? queryDeviceString(devices[std::size_t(i)], EGL_EXTENSIONS) : nullptr;
        std::string what = "backend egl: device " + std::to_string(i) + " (" + (devExts && *devExts ? devExts : "no extensions") + ")";
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], nullptr);
        if (d == EGL_NO_DISPLAY) {
          tried += "; " + what + ": eglGetPlatformDisplayEXT failed (" + eglErrorName(eglGetError()) + ")";
          continue;
        }
        auto r = contextOn(d, what, options.debug);
        if (r.isOk()) return r;
        tried += "; " + r.status().message;
      }
    } else {
      tried += "; backend egl: eglQueryDevicesEXT found no device";
    }
  }
  // 2. Mesa's surfaceless platform.
  if (hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) {
      auto r = contextOn(d, "backend egl: surfaceless platform", options.debug);
      if (r.isOk()) return r;
      tried += "; " + r.status().message;
    } else {
      tried += "; backend egl: surfaceless eglGetPlatformDisplayEXT failed (" + eglErrorName(eglGetError()) + ")";
    }
  }
  if (tried.empty()) tried = "; neither EGL_EXT_platform_device nor EGL_MESA_platform_surfaceless is available";
  return makeError(ErrorCode::kContextFailed, "backend egl: no OpenGL 4.5 core context" + tried);
}

}  // namespace gsb
