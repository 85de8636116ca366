#include <gsbump/io/image_decode.h>

#include <stb/stb_image.h>

#include <algorithm>
#include <climits>
#include <memory>

#include <gsbump/io/errors.h>
#include "io/file_bytes.h"

namespace gsb::io {

Result<LoadedTexture> decodeImage(const std::string& file, const std::string& what, std::string bytes, int maxSide) {
  LoadedTexture tex;
  const auto starts = [&](const char* sig, std::size_t n) { return bytes.size() >= n && bytes.compare(0, n, sig, n) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) tex.mime = "image/png";
  else if (starts("\xff\xd8\xff", 3)) tex.mime = "image/jpeg";
  else if (bytes.empty()) return badInput(file, BadInput::kTruncated, what + " has no data");
  else return badInput(file, BadInput::kBadMagic, what + " is neither PNG nor JPEG (no PNG or JPEG signature)");
  if (bytes.size() > std::size_t(INT_MAX)) return badInput(file, BadInput::kImageTooLarge, what + " is over 2 GiB");
  if (tex.mime == "image/png") {
    // The IHDR chunk must come first (PNG spec 5.6): its size is known before stb runs.
    if (bytes.size() < 33) return badInput(file, BadInput::kTruncated, what + ": PNG ends inside its IHDR header");
    if (bytes.compare(12, 4, "IHDR") != 0) return badInput(file, BadInput::kImageDecode, what + ": PNG does not start with an IHDR chunk");
    const auto be32 = [&](std::size_t at) {
      return std::uint32_t(std::uint8_t(bytes[at])) << 24 | std::uint32_t(std::uint8_t(bytes[at + 1])) << 16 |
             std::uint32_t(std::uint8_t(bytes[at + 2])) << 8 | std::uint32_t(std::uint8_t(bytes[at + 3]));
    };
    const std::uint32_t pw = be32(16), ph = be32(20);
    if (pw == 0 || ph == 0) return badInput(file, BadInput::kImageEmpty, what + " is " + std::to_string(pw) + "x" + std::to_string(ph));
    if (pw > std::uint32_t(maxSide) || ph > std::uint32_t(maxSide))
      return badInput(file, BadInput::kImageTooLarge,
                      what + " is " + std::to_string(pw) + "x" + std::to_string(ph) + "; the limit is " + std::to_string(maxSide) +
                          " per side");
  }
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int len = int(bytes.size());
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &n))
    return badInput(file, BadInput::kImageDecode, what + " (" + tex.mime + ") cannot be decoded: " + stbi_failure_reason());
  if (w < 1 || h < 1) return badInput(file, BadInput::kImageEmpty, what + " is " + std::to_string(w) + "x" + std::to_string(h));
  if (w > maxSide || h > maxSide)
    return badInput(file, BadInput::kImageTooLarge,
                    what + " is " + std::to_string(w) + "x" + std::to_string(h) + "; the limit is " + std::to_string(maxSide) +
                        " per side");
  int w2 = 0, h2 = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> px(stbi_load_from_memory(data, len, &w2, &h2, &n, 4), stbi_image_free);
  if (!px) return badInput(file, BadInput::kImageDecode, what + " (" + tex.mime + ") cannot be decoded: " + stbi_failure_reason());
  if (w2 != w || h2 != h) return badInput(file, BadInput::kImageDecode, what + ": header and data disagree on the size");
  auto img = std::make_shared<ImageRGBA8>(w, h);
  const std::size_t row = std::size_t(w) * 4;
  for (int y = 0; y < h; ++y)  // files are top row first, gsbump images bottom row first
    std::copy_n(px.get() + std::size_t(h - 1 - y) * row, row, img->data.begin() + std::ptrdiff_t(std::size_t(y) * row));
  tex.image = std::move(img);
  tex.encoded = std::move(bytes);
  return tex;
}

Result<LoadedTexture> loadImageFile(const std::string& file, const std::string& what, const std::string& path, int maxSide) {
  Result<std::string> bytes = readFileBytes(file, what, path);
  if (!bytes.isOk()) return bytes.status();
  return decodeImage(file, what + " '" + path + "'", std::move(bytes.value()), maxSide);
}

}  // namespace gsb::io
