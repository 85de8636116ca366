// gsbump core: comparing two RGBA32F renders.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include <gsbump/core/image.h>

namespace gsb {

struct DiffStats {
  std::array<double, 4> maxAbs{};  // per channel r, g, b, a
  std::array<double, 4> meanAbs{};
  std::int64_t pixelsOverTolerance = 0;  // pixels where any channel differs by more than tolerance
  std::int64_t nonFinite = 0;            // pixels holding NaN or Inf in either image
  double tolerance = 0;
  double maxOverall() const { return std::max({maxAbs[0], maxAbs[1], maxAbs[2], maxAbs[3]}); }
};

// Both images must be 4-channel and the same size.
DiffStats compareImages(const ImageF& a, const ImageF& b, double tolerance);

// |a - b| scaled by `gain` (clamped to 1) as an RGB image; alpha 1.
ImageF differenceImage(const ImageF& a, const ImageF& b, double gain);

}  // namespace gsb
