// gsbump core: GL's texture sampling rules on the CPU, for the reference image.
//
// GL_LINEAR magnification/minification without mipmaps and GL_REPEAT wrapping on an
// RGBA8 texture (OpenGL 4.5 core, sec. 8.14.2 and 8.14.2.1):
//   u' = u * width - 0.5,  i0 = floor(u'),  alpha = frac(u'),  i1 = i0 + 1,  both wrapped
//   (likewise v, beta), value = lerp(lerp(t00, t10, alpha), lerp(t01, t11, alpha), beta)
// with UNORM8 texels converted as c / 255.
//
// GL leaves the precision of filtering to the implementation. Two effects are bounded:
// - the weights alpha and beta are quantised to 8 fractional bits (Direct3D 10+ class
//   hardware and llvmpipe): rounding moves a weight by at most 2^-9, the value by at most
//   2^-9 * (the largest change across the footprint along u + along v);
// - the filtered value may be kept at the texel format's precision: llvmpipe rounds
//   RGBA8 results to 8 bits (a 2-texel ramp sampled at 1/64 steps read back exactly
//   k/255), and it does so after each of the two lerps (along u, then along v), so the
//   value moves by up to half an LSB twice, 1/255 in all. A one-axis ramp shows only one
//   rounding; random texels at random 2D texcoords showed up to 0.90 LSB beyond the
//   weight term (tests/gpu/texture_filter_test.cpp measures it on every run).
// `error` is the sum, per channel: a bound on |GL's value - this value|.
#pragma once

#include <glm/glm.hpp>

#include <gsbump/core/image.h>

namespace gsb {

constexpr int kSubtexelBits = 8;
constexpr double kFilteredValueError = 2.0 * 0.5 / 255.0;  // two lerp stages, half an LSB each

struct TexelSample {
  glm::dvec4 value;  // in [0, 1]
  glm::dvec4 error;  // bound from the implementation's filtering precision
  // How far two GPU samples at texcoords within uvErrorTexels of `uv` may differ from
  // each other (gs against cpu). Where the same quantised weights result, the integer
  // filter gives the same bits, so 0; where a weight may round to the neighbouring
  // 1/256 step, 2^-8 times the change along that axis, plus one LSB per lerp stage for
  // the roundings that may then differ. The two paths' texcoords are interpolated by
  // different pipeline stages (vertex or geometry outputs) and need not be bit-equal.
  glm::dvec4 pairError{0.0};
};

// `uvErrorTexels` widens the weight error for an uncertainty in the texcoord itself
// (interpolation rounding), measured in texels.
TexelSample sampleLinearRepeat(const ImageRGBA8& image, glm::dvec2 uv, double uvErrorTexels = 0.0);

}  // namespace gsb
