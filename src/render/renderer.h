// gsbump render: draws a Scene through one Path into an RGBA32F framebuffer.
//
// The renderer is backend-agnostic: it is created from a GetProcAddress function
// (any current GL 4.5 core context) and never asks which platform made it.
//
// Data flow per path (docs/architecture.md):
//   gs, gs-kilgard : indexed P,N,uv -> passthrough.vert -> tangent_setup.geom -> shade.frag
//   cpu            : per-corner P,N,uv,tangent (cornerTangents) -> attrib_tangent.vert -> shade.frag
//   cpu-smooth     : indexed P,N,uv,tangent (smoothVertexTangents) -> same
//   analytic       : indexed P,N,uv,tangent (torusAnalyticTangents) -> same
#pragma once

#include <memory>
#include <string>

#include "core/image.h"
#include "core/path.h"
#include "core/scene.h"
#include "core/status.h"
#include "platform/context.h"
#include "render/gl_debug.h"
#include "render/program_cache.h"

namespace gsb {

struct GlInfo {
  std::string vendor, renderer, version;
};

class Renderer {
 public:
  // Loads GL through `getProc` (the context must be current) and checks for 4.5 core.
  static Result<std::unique_ptr<Renderer>> create(GetProcAddressFn getProc, bool debugOutput);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const GlInfo& info() const { return info_; }
  ProgramCache& programs() { return programs_; }
  GlDebugLog& debugLog() { return debug_; }

  // Renders into a width x height RGBA32F target and reads it back (row 0 = bottom).
  // Fails with kUsage if the path cannot run on the scene or the size exceeds the
  // context's limits, kShaderFailed/kGlError on GL trouble.
  Result<ImageF> render(const Scene& scene, Path path, int width, int height);

  // The variant a (scene, path) pair uses.
  static VariantKey variantFor(const Scene& scene, Path path) { return {setupOf(path), scene.features}; }

 private:
  Renderer() = default;
  GlInfo info_;
  GlDebugLog debug_;
  ProgramCache programs_;
  GLuint vao_ = 0;
};

}  // namespace gsb
