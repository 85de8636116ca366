#include <gsbump/io/image_decode.h>

#include <stb/stb_image.h>

#include <algorithm>
#include <climits>
#include <memory>
#include <vector>

#include <gsbump/io/errors.h>
#include "io/file_bytes.h"

namespace gsb::io {
namespace {

std::uint32_t be32(const std::string& b, std::size_t at) {
  return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
}

// A chunk type as text: its four bytes, any that are not printable ASCII as '?'.
std::string printableTag(std::string tag) {
  for (char& c : tag)
    if (c < 0x20 || c > 0x7e) c = '?';
  return tag;
}

// The bytes a PNG's IDAT stream must inflate to (filter byte + packed row per row, the
// seven Adam7 passes when interlaced), from its IHDR; 0 for a colour type PNG does not have.
std::uint64_t pngRawBytes(const std::string& b) {
  const std::uint64_t w = be32(b, 16), h = be32(b, 20), depth = std::uint8_t(b[24]);
  const int type = std::uint8_t(b[25]);
  const int channels = type == 0 ? 1 : type == 2 ? 3 : type == 3 ? 1 : type == 4 ? 2 : type == 6 ? 4 : 0;
  const auto rows = [&](std::uint64_t pw, std::uint64_t ph) { return pw && ph ? ph * (1 + (pw * channels * depth + 7) / 8) : 0; };
  if (std::uint8_t(b[28]) == 0) return rows(w, h);
  static constexpr int kAdam7[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4}, {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::uint64_t n = 0;
  for (const auto& p : kAdam7)
    n += rows(w > std::uint64_t(p[0]) ? (w - p[0] + p[2] - 1) / p[2] : 0, h > std::uint64_t(p[1]) ? (h - p[1] + p[3] - 1) / p[3] : 0);
  return n;
}

// stb_image grows its inflate buffer without a bound: a few hundred bytes of IDAT can
// ask it for gigabytes (found by fuzz_image). So the IDAT stream is inflated first into
// a buffer of exactly the size its IHDR implies, which stb's zlib refuses to grow, and a
// stream that does not fit, or falls short, is refused before stb decodes the file.
// deflate expands at most 1032:1, so a stream too short for its image is refused without
// allocating the image. stb also sizes its IDAT buffer from a chunk's declared length
// before it reads the chunk, so a chunk that runs past the end of the file is refused
// here (fuzz_image: a 1.2 GB IDAT length in a 160-byte file made it ask for 2 GiB).
Status checkPngStream(const std::string& file, const std::string& what, const std::string& b) {
  std::string idat;
  for (std::size_t at = 8; at + 8 <= b.size();) {
    const std::uint64_t len = be32(b, at);
    const std::string type = b.substr(at + 4, 4);
    if (at + 12 + len > b.size())  // truncated or corrupt: either way, not a PNG stb may size buffers from
      return badInput(file, BadInput::kImageDecode,
                      what + " (image/png) cannot be decoded: chunk '" + printableTag(type) + "' at byte " + std::to_string(at) +
                          " declares " + std::to_string(len) + " bytes, past the end of the file (" + std::to_string(b.size() - at - 8) +
                          " bytes after its header)");
    if (type == "IDAT") idat.append(b, at + 8, std::size_t(len));
    at += 12 + std::size_t(len);
    if (type == "IEND") break;
  }
  const std::uint64_t raw = pngRawBytes(b);
  if (raw == 0 || idat.empty()) return Status::ok();  // no colour type or no data: stb says what is wrong
  const auto refuse = [&](const std::string& why) {
    return badInput(file, BadInput::kImageDecode, what + " (image/png) cannot be decoded: " + why);
  };
  if (raw > 1032 * std::uint64_t(idat.size()) + 64 || raw > std::uint64_t(INT_MAX))
    return refuse("its " + std::to_string(idat.size()) + " bytes of IDAT cannot hold the " + std::to_string(raw) +
                  " bytes its IHDR declares");
  std::vector<char> out(static_cast<std::size_t>(raw));
  const int got = stbi_zlib_decode_buffer(out.data(), int(out.size()), idat.data(), int(idat.size()));
  if (got < 0 || std::uint64_t(got) != raw)
    return refuse("the IDAT stream does not inflate to the " + std::to_string(raw) + " bytes its IHDR declares");
  return Status::ok();
}

}  // namespace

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
    const std::uint32_t pw = be32(bytes, 16), ph = be32(bytes, 20);
    if (pw == 0 || ph == 0) return badInput(file, BadInput::kImageEmpty, what + " is " + std::to_string(pw) + "x" + std::to_string(ph));
    if (pw > std::uint32_t(maxSide) || ph > std::uint32_t(maxSide))
      return badInput(file, BadInput::kImageTooLarge,
                      what + " is " + std::to_string(pw) + "x" + std::to_string(ph) + "; the limit is " + std::to_string(maxSide) +
                          " per side");
    if (Status st = checkPngStream(file, what, bytes); !st) return st;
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
