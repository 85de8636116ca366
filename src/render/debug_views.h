// gsbump render: debug views of the tangent frame, and the demo window's presenter.
//
// DebugViews draws a scene with the frame the gs paths build (robust Lengyel, or
// Kilgard's for gs-kilgard), through shaders/debug_*: the perturbed normal, the
// handedness of every triangle, the triangles whose setup took a fallback (FrameFlag
// bits) and lines along T, B, N from each triangle's centroid drawn by a geometry
// shader. Each view is rendered into its own RGBA32F target with the scene's camera
// (viewProjection), the same vertex stage (passthrough.vert) and depth test as the
// shading passes, and read back as an ImageF (row 0 = bottom), like Renderer::render.
//
// ScreenPresenter puts such an image on the current window's default framebuffer and
// draws a text overlay over it (a built-in 3x5 pixel font, as flat triangles).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gsbump/core/image.h>
#include <gsbump/core/path.h>
#include <gsbump/core/status.h>
#include "render/gl.h"
#include "render/program_cache.h"
#include "scene/scene.h"

namespace gsb {

enum class DebugView {
  kNormalMap,      // n_obj * 0.5 + 0.5 of the perturbed normal
  kHandedness,     // green w = +1, red w = -1, per triangle
  kFallbackMask,   // rgba, alpha 1 where the setup took a fallback (or a frame is not finite)
  kTangentFrames,  // grey diffuse surface with T (red), B (green), N (blue) lines per triangle
};

// "debug views: 'cpu-smooth' has no per-triangle frame to show (...)".
std::string noFrameView(Path p);

class DebugViews {
 public:
  // Needs a current GL 4.5 context whose entry points are loaded (Renderer::create).
  DebugViews() = default;
  ~DebugViews();
  DebugViews(const DebugViews&) = delete;
  DebugViews& operator=(const DebugViews&) = delete;

  // `framePath`'s registry row picks the frame (Method::frameShownAs): its own geometry-stage
  // frame (gs, gs-kilgard, up), or its GPU twin's, the same frame by design (cpu -> gs,
  // cpu-up -> up). A method with none (cpu-smooth, analytic, derivative: no per-triangle
  // frame) is kUsage, noFrameView's message. Fails like Renderer::render (kShaderFailed, kGlError).
  Result<ImageF> render(const Scene& scene, DebugView view, Path framePath, int width, int height);

 private:
  Result<GLuint> program(bool lines, FrameConvention frame, bool normalMap);
  std::map<int, GLuint> programs_;
};

// The fallback overlay: the shaded image desaturated and darkened, flagged triangles in
// their mask colour, and magenta wherever the shaded image holds NaN or Inf.
// Also returns how many pixels were flagged and how many were not finite.
struct FallbackOverlay {
  ImageF image;
  std::size_t flaggedPixels = 0, nonFinitePixels = 0;
};
FallbackOverlay fallbackOverlay(const ImageF& shaded, const ImageF& mask);

// Glyph rows of the built-in font for one character (5 rows, 3 bits each, MSB left);
// lower case is drawn as upper case, unknown characters as '?'.
const char* glyphRows(char c);
constexpr int kGlyphWidth = 3, kGlyphHeight = 5;

class ScreenPresenter {
 public:
  ScreenPresenter() = default;
  ~ScreenPresenter();
  ScreenPresenter(const ScreenPresenter&) = delete;
  ScreenPresenter& operator=(const ScreenPresenter&) = delete;

  Status init();
  // Clears the default framebuffer and draws `image` scaled to fill it (nearest texels;
  // 1:1 when the sizes match).
  void drawImage(const ImageF& image, int fbWidth, int fbHeight);
  // Text lines from the top-left corner, each font pixel `scale` window pixels, over a
  // translucent dark box.
  void drawText(const std::vector<std::string>& lines, int fbWidth, int fbHeight, int scale);
  // The default framebuffer's back buffer (what the next swap shows) as RGBA float.
  ImageF readBackBuffer(int fbWidth, int fbHeight) const;

 private:
  GLuint imageProgram_ = 0, overlayProgram_ = 0, texture_ = 0, emptyVao_ = 0, overlayVao_ = 0, overlayVbo_ = 0;
  int texWidth_ = 0, texHeight_ = 0;
};

}  // namespace gsb
