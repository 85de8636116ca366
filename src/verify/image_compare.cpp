#include "verify/image_compare.h"

#include <algorithm>
#include <cmath>

namespace gsb {

DiffStats compareImages(const ImageF& a, const ImageF& b, double tolerance) {
  DiffStats s;
  s.tolerance = tolerance;
  const std::size_t pixels = std::size_t(a.width) * a.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    bool over = false, bad = false;
    for (int c = 0; c < 4; ++c) {
      const float x = a.data[p * 4 + c], y = b.data[p * 4 + c];
      if (!std::isfinite(x) || !std::isfinite(y)) {
        bad = true;
        continue;
      }
      const double d = std::abs(double(x) - double(y));
      s.maxAbs[c] = std::max(s.maxAbs[c], d);
      s.meanAbs[c] += d;
      over = over || d > tolerance;
    }
    s.pixelsOverTolerance += (over || bad) ? 1 : 0;
    s.nonFinite += bad ? 1 : 0;
  }
  for (double& m : s.meanAbs) m /= double(std::max<std::size_t>(pixels, 1));
  return s;
}

ImageF differenceImage(const ImageF& a, const ImageF& b, double gain) {
  ImageF out(a.width, a.height, 4);
  const std::size_t pixels = std::size_t(a.width) * a.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(double(a.data[p * 4 + c]) - double(b.data[p * 4 + c]));
      out.data[p * 4 + c] = std::isfinite(d) ? float(std::min(1.0, d * gain)) : 1.0f;
    }
    out.data[p * 4 + 3] = 1.0f;
  }
  return out;
}

}  // namespace gsb
