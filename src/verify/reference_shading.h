// gsbump core: the CPU reference image, independent of the GPU's arithmetic.
//
// The GPU renders only a visibility buffer (which triangle covers each pixel and the
// pixel's perspective-correct barycentrics); everything else is evaluated here in
// double: interpolation of texcoords and tangent-space vectors from the barycentrics,
// the frames of the C++ twins (verify/frame_check.h referenceCorners), texture sampling by
// GL's rules (verify/texture_sampling.h) and the shading twin (verify/shading.h). This
// separates "the geometry shader computes the right frame" from "the rasterizer agrees
// with itself".
//
// Each pixel also gets its own budgets (docs/equivalence.md, sec. 6), from
// pixelShadingBound at the pixel's own n, l, v: against the reference, the triangle's
// frame and interpolation bound plus the texture filtering precision at that pixel's
// footprint; for gs against cpu (same texels, same filtering) the frame bound only.
#pragma once

#include <cstdint>
#include <vector>

#include <gsbump/core/image.h>
#include "scene/scene.h"
#include "verify/frame_check.h"

namespace gsb {

// One RGBA32F texel per pixel: (b1, b2, triangle index, draw index + 1); b0 = 1 - b1 - b2.
// draw index + 1 == 0 marks the background. Triangle indices are exact up to 2^24.
struct VisibilityBuffer {
  int width = 0, height = 0;
  std::vector<glm::vec4> texels;  // row 0 = bottom
  // How near (pixels) a pixel centre may lie to an edge of its triangle and still be
  // covered by the triangle across the edge in another pipeline: rasterisers snap window
  // coordinates to 2^-GL_SUBPIXEL_BITS of a pixel, and two pipelines (the vertex stage
  // alone, or with a geometry stage) may round a window coordinate one way and the other
  // (llvmpipe does), which moves the snapped edge by one step: twice that step
  // (docs/equivalence.md sec. 8). 0: no pixel is on an edge.
  double edgeBand = 0;
};

struct ReferenceImage {
  int width = 0, height = 0;
  std::vector<glm::dvec4> color;      // RGBA
  std::vector<double> tolerance;      // per pixel, per channel bound on |gs - reference|; 0 on background
  std::vector<double> pairTolerance;  // per pixel bound on |gs - cpu| (both GPU images); 0 on background
  // Per pixel bound on two GPU images of conventions whose exact frames agree within the
  // triangle's frameAngle (gs-kilgard:gs, cpu-smooth:cpu where their condition holds):
  // 3 frameAngle + cpuGenerator in place of pairFrameAngle (docs/equivalence.md sec. 8).
  std::vector<double> equalFramesTolerance;
  std::vector<int> draw, triangle;  // -1 on background
  // 1 where the pixel centre lies within VisibilityBuffer::edgeBand of its triangle's
  // edge: another pipeline may cover it with the triangle across the edge.
  std::vector<std::uint8_t> edge;
};

constexpr glm::vec4 kClearColor{0.02f, 0.02f, 0.03f, 1.0f};

ReferenceImage shadeReference(const Scene& scene, FrameConvention convention, const VisibilityBuffer& vis,
                              Formulation formulation = Formulation::kRobust);

// Heat map of error / budget per pixel: black (0) - blue - green - yellow - red (1);
// white where the budget is exceeded; the background stays dark grey.
ImageF heatMap(const ImageF& gpu, const std::vector<glm::dvec4>& reference, const std::vector<double>& budget);

std::vector<glm::dvec4> toDouble(const ImageF& img);

}  // namespace gsb
