// gsbump bake: a baked map as PNG bytes, exactly its codes: 8-bit RGB through
// stb_image_write, 16-bit RGB (which stb_image_write cannot write) as IHDR, one IDAT
// compressed by stb's zlib and IEND, big-endian samples, filter 0 on every row (PNG spec
// 11.2, 12.7). Rows go top first in the file, bottom first in gsbump (core/image.h). And the
// codes read back from such a file, as 16-bit (an 8-bit code c reads back as 257 c, which
// decodes to the same normal), for the texture-space round trip.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/ext/vector_uint3_sized.hpp>

#include <gsbump/core/image.h>
#include <gsbump/core/status.h>

namespace gsb {

// `bits` 8 (codes <= 255) or 16.
Result<std::string> encodeMapPng(int width, int height, const std::vector<glm::u16vec3>& codes, int bits);

struct MapCodes {
  int width = 0, height = 0, bits = 8;
  std::vector<glm::u16vec3> codes;          // bottom row first, on the file's scale (255 or 65535)
  std::shared_ptr<const ImageRGBA8> image;  // the file as the renderer samples it (io's 8-bit decode)
};
// The PNG in `bytes` (from `path`, for messages): io's image checks and 8-bit decode first
// (io/image_decode.h, the one every image input takes), then stb's 16-bit decoder. kInvalidInput naming the file where it cannot be read.
Result<MapCodes> decodeMapPng(const std::string& path, const std::string& bytes);

}  // namespace gsb
