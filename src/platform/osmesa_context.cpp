// OSMesa backend: an off-screen Mesa context. gsbump renders into its own framebuffer
// objects, so the OSMesa colour buffer is a 1x1 placeholder.
#include <GL/osmesa.h>

#include <vector>

#include "platform/context.h"

namespace gsb {
namespace {

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(OSMesaContext ctx) : ctx_(ctx), pixel_(4, 0) {}
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  bool makeCurrent() { return OSMesaMakeCurrent(ctx_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE; }
  GetProcAddressFn getProcAddress() const override {
    return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); };
  }
  std::string describe() const override { return "OSMesa (core profile 4.5, off-screen)"; }

 private:
  OSMesaContext ctx_;
  std::vector<unsigned char> pixel_;
};

}  // namespace

Result<std::unique_ptr<GlContext>> createOsmesaContext(const ContextOptions&) {
  // OSMesa has no debug-context attribute; KHR_debug output is enabled on the context
  // itself by the renderer (glEnable(GL_DEBUG_OUTPUT)).
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) return makeError(ErrorCode::kContextFailed, "backend osmesa: OSMesaCreateContextAttribs failed for an OpenGL 4.5 core context");
  auto context = std::make_unique<OsmesaContext>(ctx);
  if (!context->makeCurrent()) return makeError(ErrorCode::kContextFailed, "backend osmesa: OSMesaMakeCurrent failed");
  return std::unique_ptr<GlContext>(std::move(context));
}

}  // namespace gsb
