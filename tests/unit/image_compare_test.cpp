#include <gtest/gtest.h>

#include <cmath>

#include "verify/image_compare.h"

namespace gsb {
namespace {

TEST(ImageCompare, CountsPixelsOverTolerance) {
  ImageF a(4, 1, 4), b(4, 1, 4);
  b.at(1, 0, 0) = 0.5e-3f;  // under
  b.at(2, 0, 1) = 2e-3f;    // over
  b.at(3, 0, 2) = NAN;      // non-finite counts as over
  const DiffStats d = compareImages(a, b, 1e-3);
  EXPECT_EQ(d.pixelsOverTolerance, 2);
  EXPECT_EQ(d.nonFinite, 1);
  EXPECT_NEAR(d.maxAbs[1], 2e-3, 1e-9);
  EXPECT_NEAR(d.meanAbs[0], 0.5e-3 / 4, 1e-9);
}

TEST(ImageCompare, DifferenceImageSaturates) {
  ImageF a(1, 1, 4), b(1, 1, 4);
  b.at(0, 0, 0) = 0.1f;
  const ImageF d = differenceImage(a, b, 100.0);
  EXPECT_EQ(d.at(0, 0, 0), 1.0f);
  EXPECT_EQ(d.at(0, 0, 1), 0.0f);
}

}  // namespace
}  // namespace gsb
