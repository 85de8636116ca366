// Height maps, height-to-normal conversion, and the normal-map encoding.
#include <gtest/gtest.h>

#include <random>

#include <gsbump/core/height_map.h>

namespace gsb {
namespace {

TEST(NormalMap, FlatNormalEncodesAsTheNormalMapBlue) {
  ImageF n(1, 1, 3);
  n.at(0, 0, 2) = 1.0f;
  const ImageRGBA8 e = encodeNormalMap(n);
  // 0.5*255 = 127.5 rounds to 128; decoding gives 1/255 rather than 0 (8-bit cannot hold 0).
  EXPECT_EQ(e.at(0, 0), glm::u8vec4(128, 128, 255, 255));
  const glm::vec3 d = decodeNormal(e.at(0, 0));
  EXPECT_NEAR(d.x, 1.0f / 255.0f, 1e-7f);
  EXPECT_EQ(d.z, 1.0f);
}

TEST(NormalMap, EncodeDecodeRoundTripWithinQuantisation) {
  // Rounding to 8 bits moves rgb by at most 0.5/255, so n = rgb*2 - 1 by at most 1/255.
  const unsigned seed = 1234;
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  ImageF n(64, 64, 3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      glm::vec3 v = glm::normalize(glm::vec3(g(rng), g(rng), std::abs(g(rng)) + 0.1f));
      for (int c = 0; c < 3; ++c) n.at(x, y, c) = v[c];
    }
  const ImageRGBA8 e = encodeNormalMap(n);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec3 d = decodeNormal(e.at(x, y));
      for (int c = 0; c < 3; ++c) ASSERT_LE(std::abs(d[c] - n.at(x, y, c)), 1.0f / 255.0f + 1e-6f) << "seed " << seed;
    }
}

TEST(HeightToNormal, KnownSlope) {
  // h = x/64 rises by 1/64 per texel; with strength 8 the slope is 1/8, so
  // n = normalize(-1/8, 0, 1) away from the wrap-around columns.
  ImageF h(64, 8, 1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 64; ++x) h.at(x, y, 0) = float(x) / 64.0f;
  const ImageF n = heightToNormal(h, 8.0f);
  const glm::vec3 expected = glm::normalize(glm::vec3(-0.125f, 0, 1));
  for (int y = 0; y < 8; ++y)
    for (int x = 1; x < 63; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(n.at(x, y, c), expected[c], 1e-6f) << x << "," << y;
  // A rise towards +v tilts the normal towards -v.
  ImageF hv(8, 64, 1);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 8; ++x) hv.at(x, y, 0) = float(y) / 64.0f;
  EXPECT_LT(heightToNormal(hv, 8.0f).at(3, 30, 1), -0.1f);
}

TEST(HeightToNormal, ZeroStrengthIsFlat) {
  const ImageF n = heightToNormal(makeStuccoHeight(32), 0.0f);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_EQ(n.at(x, y, 2), 1.0f);
}

TEST(BrickHeight, MortarLowBrickFacesHigh) {
  const ImageF h = makeBrickHeight(256, 4);
  EXPECT_LT(h.at(0, 0, 0), 0.01f);     // corner of the tile: mortar
  EXPECT_GT(h.at(64, 32, 0), 0.99f);   // middle of the first brick
  EXPECT_LT(h.at(128, 64, 0), 0.01f);  // course boundary
  for (float v : h.data) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

TEST(StuccoHeight, TileableAndInRange) {
  const ImageF h = makeStuccoHeight(64);
  float lo = 1, hi = 0;
  for (float v : h.data) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_GE(lo, 0.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.2f) << "noise should have relief";
  // Tileable: the jump across the wrap is no larger than the largest jump inside.
  float inside = 0, across = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x + 1 < 64; ++x) inside = std::max(inside, std::abs(h.at(x + 1, y, 0) - h.at(x, y, 0)));
    across = std::max(across, std::abs(h.at(0, y, 0) - h.at(63, y, 0)));
  }
  EXPECT_LE(across, inside * 1.5f);
}

}  // namespace
}  // namespace gsb
