#include "bake/map_png.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>

#include <gsbump/io/image_decode.h>

// Debian's libstb exports stb_image_write's zlib compressor (the one its PNG writer uses);
// the header declares it only inside its implementation section.
extern "C" unsigned char* stbi_zlib_compress(unsigned char* data, int data_len, int* out_len, int quality);

namespace gsb {
namespace {

std::uint32_t crc32(const std::string& bytes, std::size_t from) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = from; i < bytes.size(); ++i) c = table[(c ^ std::uint8_t(bytes[i])) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

void put32(std::string& s, std::uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(char((v >> (8 * k)) & 0xff));
}

void chunk(std::string& png, const char* type, const std::string& data) {
  put32(png, std::uint32_t(data.size()));
  const std::size_t start = png.size();
  png.append(type, 4);
  png += data;
  put32(png, crc32(png, start));
}

}  // namespace

Result<std::string> encodeMapPng(int width, int height, const std::vector<glm::u16vec3>& codes, int bits) {
  const std::size_t w = std::size_t(width), h = std::size_t(height);
  if (bits == 8) {
    std::vector<unsigned char> rgb(w * h * 3);
    for (std::size_t y = 0; y < h; ++y)
      for (std::size_t x = 0; x < w; ++x)
        for (int k = 0; k < 3; ++k) rgb[((h - 1 - y) * w + x) * 3 + std::size_t(k)] = static_cast<unsigned char>(codes[y * w + x][k]);
    std::string bytes;
    const auto append = [](void* ctx, void* data, int size) {
      static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (!stbi_write_png_to_func(append, &bytes, width, height, 3, rgb.data(), int(w * 3)))
      return makeError(ErrorCode::kIo, "could not encode the map as PNG");
    return bytes;
  }
  std::string raw;
  raw.reserve(h * (1 + w * 6));
  for (std::size_t y = 0; y < h; ++y) {
    raw.push_back(0);  // filter: none
    for (std::size_t x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k) {
        const std::uint16_t c = codes[(h - 1 - y) * w + x][k];
        raw.push_back(char(c >> 8)), raw.push_back(char(c & 0xff));
      }
  }
  int zlen = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> z(stbi_zlib_compress(reinterpret_cast<unsigned char*>(raw.data()), int(raw.size()), &zlen,
                                                                       8),
                                                    std::free);
  if (!z) return makeError(ErrorCode::kIo, "could not compress the 16-bit map");
  std::string ihdr;
  put32(ihdr, std::uint32_t(width)), put32(ihdr, std::uint32_t(height));
  ihdr += std::string("\x10\x02\x00\x00\x00", 5);  // depth 16, colour type 2 (RGB), deflate, filter 0, no interlace
  std::string png("\x89PNG\r\n\x1a\n", 8);
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", std::string(reinterpret_cast<const char*>(z.get()), std::size_t(zlen)));
  chunk(png, "IEND", "");
  return png;
}

Result<MapCodes> decodeMapPng(const std::string& path, const std::string& bytes) {
  auto checked = io::decodeImage(path, "the map '" + path + "'", bytes, 16384);
  if (!checked.isOk()) return checked.status();
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  MapCodes m;
  m.image = checked->image;
  m.bits = stbi_is_16_bit_from_memory(data, int(bytes.size())) ? 16 : 8;
  int w = 0, h = 0, n = 0;
  std::unique_ptr<stbi_us, void (*)(void*)> px(stbi_load_16_from_memory(data, int(bytes.size()), &w, &h, &n, 3), stbi_image_free);
  if (!px) return makeError(ErrorCode::kInvalidInput, path + ": the map cannot be read back: " + stbi_failure_reason());
  m.width = w, m.height = h;
  m.codes.resize(std::size_t(w) * std::size_t(h));
  const int scale = m.bits == 16 ? 1 : 257;
  for (std::size_t y = 0; y < std::size_t(h); ++y)
    for (std::size_t x = 0; x < std::size_t(w); ++x)
      for (int k = 0; k < 3; ++k)
        m.codes[y * std::size_t(w) + x][k] = std::uint16_t(px.get()[((std::size_t(h) - 1 - y) * std::size_t(w) + x) * 3 + std::size_t(k)] /
                                                           scale);
  return m;
}

}  // namespace gsb
