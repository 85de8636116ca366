#include "verify/texture_sampling.h"

#include <cmath>

namespace gsb {
namespace {

int wrap(long long i, int n) { return int(((i % n) + n) % n); }

glm::dvec4 texel(const ImageRGBA8& img, int x, int y) { return glm::dvec4(img.at(x, y)) / 255.0; }

}  // namespace

TexelSample sampleLinearRepeat(const ImageRGBA8& img, glm::dvec2 uv, double uvErrorTexels) {
  const double u = uv.x * img.width - 0.5, v = uv.y * img.height - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const double a = u - fu, b = v - fv;
  const int x0 = wrap((long long)fu, img.width), x1 = wrap((long long)fu + 1, img.width);
  const int y0 = wrap((long long)fv, img.height), y1 = wrap((long long)fv + 1, img.height);
  const glm::dvec4 t00 = texel(img, x0, y0), t10 = texel(img, x1, y0), t01 = texel(img, x0, y1), t11 = texel(img, x1, y1);
  TexelSample s;
  s.value = glm::mix(glm::mix(t00, t10, a), glm::mix(t01, t11, a), b);
  const double step = std::ldexp(1.0, -(kSubtexelBits + 1)) + uvErrorTexels;
  const glm::dvec4 alongU = glm::max(glm::abs(t10 - t00), glm::abs(t11 - t01));
  const glm::dvec4 alongV = glm::max(glm::abs(t01 - t00), glm::abs(t11 - t10));
  s.error = step * (alongU + alongV) + kFilteredValueError;
  // Distance of each weight, in units of its 1/256 step, to the nearest rounding boundary.
  const double steps = double(1 << kSubtexelBits), reach = uvErrorTexels * steps;
  const auto mayFlip = [&](double w) { return std::abs(w * steps - std::floor(w * steps) - 0.5) <= reach; };
  const bool flipU = mayFlip(a), flipV = mayFlip(b);
  if (flipU || flipV)
    s.pairError = (flipU ? alongU : glm::dvec4(0.0)) / steps + (flipV ? alongV : glm::dvec4(0.0)) / steps + kFilteredValueError;
  return s;
}

}  // namespace gsb
