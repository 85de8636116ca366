// gsbump core: CPU images.
//
// Row 0 is the bottom row (texcoord v = 0), matching what glTexImage2D receives and
// what glReadPixels returns, so no flips happen between the CPU and GL. PNG files are
// stored top row first; src/app/png_io flips on read and on write.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace gsb {

// Float image, `channels` interleaved values per pixel.
struct ImageF {
  int width = 0, height = 0, channels = 0;
  std::vector<float> data;

  ImageF() = default;
  ImageF(int w, int h, int c) : width(w), height(h), channels(c), data(std::size_t(w) * h * c, 0.0f) {}
  float& at(int x, int y, int c) { return data[(std::size_t(y) * width + x) * channels + c]; }
  float at(int x, int y, int c) const { return data[(std::size_t(y) * width + x) * channels + c]; }
  // Wrapping access (GL_REPEAT on integer texel coordinates).
  float wrapped(int x, int y, int c) const;
};

// 8-bit RGBA image, as uploaded to GL (GL_RGBA8).
struct ImageRGBA8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data;  // 4 bytes per pixel

  ImageRGBA8() = default;
  ImageRGBA8(int w, int h) : width(w), height(h), data(std::size_t(w) * h * 4, 0) {}
  glm::u8vec4 at(int x, int y) const {
    const std::size_t i = (std::size_t(y) * width + x) * 4;
    return {data[i], data[i + 1], data[i + 2], data[i + 3]};
  }
};

// Quantises a float image in [0,1] (clamped) to 8 bits, round to nearest.
ImageRGBA8 toRGBA8(const ImageF& rgb);

}  // namespace gsb
