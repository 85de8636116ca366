#include <gsbump/core/image.h>

#include <algorithm>
#include <cmath>

namespace gsb {

float ImageF::wrapped(int x, int y, int c) const {
  const int wx = ((x % width) + width) % width;
  const int wy = ((y % height) + height) % height;
  return at(wx, wy, c);
}

ImageRGBA8 toRGBA8(const ImageF& img) {
  ImageRGBA8 out(img.width, img.height);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      for (int c = 0; c < 4; ++c) {
        const float v = c < img.channels ? img.at(x, y, c) : 1.0f;
        const float q = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f);
        out.data[(std::size_t(y) * img.width + x) * 4 + c] = std::uint8_t(q);
      }
    }
  }
  return out;
}

}  // namespace gsb
