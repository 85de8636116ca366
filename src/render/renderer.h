// gsbump render: draws a Scene through one Path into an RGBA32F framebuffer.
//
// The renderer is backend-agnostic: it is created from a GetProcAddress function
// (any current GL 4.5 core context) and never asks which platform made it.
//
// Data flow per path (docs/architecture.md):
//   gs, gs-kilgard : indexed P,N,uv -> passthrough.vert -> tangent_setup.geom -> shade.frag
//   cpu            : per-corner P,N,uv,tangent (fastCornerTangents), drawn as arrays -> attrib_tangent.vert -> shade.frag
//   cpu-smooth     : indexed P,N,uv,tangent (smoothVertexTangents) -> same
//   analytic       : indexed P,N,uv,tangent (torusAnalyticTangents) -> same
//   compute        : indexed P,N,uv -> tangent_setup.comp (once; again when the displacement or
//                    placement changes) -> per-corner P,N,uv,tangent buffer, drawn as arrays -> attrib_tangent.vert -> same
// Every vertex and index buffer the CPU fills is written in place (render/filled_buffer.h).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <gsbump/core/image.h>
#include <gsbump/core/path.h>
#include <gsbump/core/status.h>
#include "platform/context.h"
#include "render/compute_setup.h"
#include "render/gl_debug.h"
#include "render/program_cache.h"
#include "scene/scene.h"
#include "verify/frame_check.h"
#include "verify/reference_shading.h"

namespace gsb {

struct GlInfo {
  std::string vendor, renderer, version;
};

// How the gs, gs-kilgard and cpu paths build their frames: the formulation (robust by
// default, or Lengyel's and Kilgard's text as written) and, for tests of the checks, a
// fault injected into gs.
struct SetupOptions {
  Fault fault = Fault::kNone;
  Formulation formulation = Formulation::kRobust;
  bool passthroughGs = false;  // cpu only: add a geometry stage that only re-emits (benchmark diagnostic)
  bool computeOnce = false;    // compute, tests only: never rerun the setup when the geometry changes (a stale buffer)
  std::uint32_t gsStage = 0;   // geometry-stage paths only: interface variants (GsStageBits, render/program_cache.h)
};

class GpuMesh;
class GpuTexture;
class FloatTarget;
struct SceneTextures;

// One path's GPU state for a scene at one size, uploaded once so that it can be drawn
// many times (benchmarks). Valid while its Renderer and the Scene live.
class PreparedPass {
 public:
  ~PreparedPass();
  PreparedPass(const PreparedPass&) = delete;
  PreparedPass& operator=(const PreparedPass&) = delete;
  void draw() const;         // one frame into the pass's RGBA32F target (no readback, no finish)
  double timedDraw() const;  // glFinish, draw, glFinish: wall milliseconds of one frame
  ImageF read() const;       // the target's pixels, row 0 = bottom
  double setupMs = 0;        // CPU frame work (tangents for the attribute paths) + upload, glFinish to glFinish
  double sharedMs = 0;       // within setupMs: what every method's prepare does alike (the scene's textures), glFinish to glFinish
  double computeMs = 0;      // compute: its setup's first run over every draw, glFinish to glFinish (within setupMs)
  // compute: how often its setup has run, over all draws (one per draw after prepare;
  // draw() runs a draw's again when the scene's displacement or the draw's placement changed).
  std::size_t computeRuns() const;
  // compute: draw `draw`'s per-corner buffers as drawn, read back (tests); empty for other paths.
  std::vector<ComputedCorner> computedCorners(std::size_t draw) const;

 private:
  friend class Renderer;
  PreparedPass();
  struct Impl;
  std::unique_ptr<Impl> impl_;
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
  // Fails with kUsage if the path cannot run on the scene, the size exceeds the
  // context's limits, or `setup` asks for a naive formulation or a fault the method's
  // registry row does not have; kShaderFailed/kGlError on GL trouble.
  Result<ImageF> render(const Scene& scene, Path path, int width, int height, const SetupOptions& setup = {});
  Result<std::unique_ptr<PreparedPass>> prepare(const Scene& scene, Path path, int width, int height, const SetupOptions& setup = {});

  // The visibility pass of the CPU reference: same camera and depth test as render().
  Result<VisibilityBuffer> renderVisibility(const Scene& scene, int width, int height);

  // Frame capture: what the geometry stage of `path` (a method whose row has capture: gs,
  // gs-kilgard, up) emits for every
  // triangle corner, by transform feedback with rasterisation off; one vector per draw,
  // 3 corners per triangle in index order. For compute, the record its setup writes for
  // every corner beside the buffers it draws (tangent_setup.comp under GSB_CAPTURE).
  Result<std::vector<std::vector<CapturedCorner>>> captureFrames(const Scene& scene, Path path, const SetupOptions& setup = {});

  // The same capture, streamed: for each draw with bump mapping, in scene order, `sink`
  // gets its corners in order, a run [first, first + count) at a time, as the raw records
  // of captureLayout(scene.lights.size()) (shaders/shared.defs), read through a mapping of
  // the feedback buffer that is valid only during the call; a draw without bump mapping
  // gets no call. A sink's error stops the capture and is returned. Nothing is held on the
  // CPU side but what the sink keeps (captureFrames decodes every record; `gsbump
  // tangents` keeps only the tangent, its sign and the flags).
  using CaptureSink = std::function<Status(std::size_t draw, std::size_t first, const float* records, std::size_t count)>;
  Status streamCapture(const Scene& scene, Path path, const CaptureSink& sink, const SetupOptions& setup = {});

  // The variant a (scene, path) pair uses.
  static VariantKey variantFor(const Scene& scene, Path path, const SetupOptions& setup = {}) {
    const Setup s = setup.passthroughGs && path == Path::kCpu ? Setup::kAttributePassthroughGs : setupOf(path);
    return {s,
            scene.features,
            false,
            setup.fault,
            setup.formulation == Formulation::kNaive && method(path).naive,
            setup.gsStage,
            method(path).convention};
  }

 private:
  Renderer() = default;
  Status checkSize(int width, int height) const;
  Status streamComputed(const Scene& scene, const SetupOptions& setup, const CaptureSink& sink);
  GlInfo info_;
  GlDebugLog debug_;
  ProgramCache programs_;
};

}  // namespace gsb
