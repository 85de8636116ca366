#include "app/png_io.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <unistd.h>

namespace gsb {
namespace fs = std::filesystem;

namespace {

Status checkReadable(const std::string& path, const char* what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return makeError(ErrorCode::kIo, std::string(what) + " '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) return makeError(ErrorCode::kIo, std::string(what) + " '" + path + "' is a directory");
  return Status::ok();
}

}  // namespace

Result<ImageRGBA8> readPngRGBA8(const std::string& path) {
  if (Status st = checkReadable(path, "image"); !st) return st;
  int w = 0, h = 0, n = 0;
  if (!stbi_info(path.c_str(), &w, &h, &n))
    return makeError(ErrorCode::kInvalidInput, "image '" + path + "' cannot be decoded (" + stbi_failure_reason() + ")");
  if (w < 1 || h < 1) return makeError(ErrorCode::kInvalidInput, "image '" + path + "' is empty (0x0)");
  if (w > kMaxImageSide || h > kMaxImageSide)
    return makeError(ErrorCode::kInvalidInput, "image '" + path + "' is " + std::to_string(w) + "x" + std::to_string(h) +
                                                   "; the limit is " + std::to_string(kMaxImageSide) + " per side");
  std::unique_ptr<unsigned char, void (*)(void*)> px(stbi_load(path.c_str(), &w, &h, &n, 4), stbi_image_free);
  if (!px) return makeError(ErrorCode::kInvalidInput, "image '" + path + "' cannot be decoded (" + stbi_failure_reason() + ")");
  ImageRGBA8 img(w, h);
  for (int y = 0; y < h; ++y)
    std::copy_n(px.get() + std::size_t(h - 1 - y) * w * 4, std::size_t(w) * 4, img.data.begin() + std::ptrdiff_t(std::size_t(y) * w * 4));
  return img;
}

Result<ImageF> readPngHeight(const std::string& path) {
  Result<ImageRGBA8> rgba = readPngRGBA8(path);
  if (!rgba.isOk()) return rgba.status();
  ImageF h(rgba->width, rgba->height, 1);
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x) h.at(x, y, 0) = float(rgba->at(x, y).r) / 255.0f;
  return h;
}

Status checkWritable(const std::string& path) {
  std::error_code ec;
  if (path.empty()) return makeError(ErrorCode::kIo, "output path is empty");
  if (fs::is_directory(path, ec)) return makeError(ErrorCode::kIo, "output '" + path + "' is a directory");
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::is_directory(dir, ec)) return makeError(ErrorCode::kIo, "output directory '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0) return makeError(ErrorCode::kIo, "output directory '" + dir.string() + "' is not writable");
  return Status::ok();
}

Status writeTextFile(const std::string& path, const std::string& text) {
  if (Status st = checkWritable(path); !st) return st;
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();  // flush and close before judging: a full disk shows up here
    if (out.fail()) {
      std::error_code ec;
      fs::remove(tmp, ec);
      return makeError(ErrorCode::kIo, "could not write '" + path + "'");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return makeError(ErrorCode::kIo, "could not move the finished file to '" + path + "'");
  }
  return Status::ok();
}

Status writePng(const std::string& path, const ImageF& rgba) {
  if (Status st = checkWritable(path); !st) return st;
  const ImageRGBA8 q = toRGBA8(rgba);
  std::vector<unsigned char> flipped(q.data.size());
  const std::size_t row = std::size_t(q.width) * 4;
  for (int y = 0; y < q.height; ++y)
    std::copy_n(q.data.begin() + std::ptrdiff_t(std::size_t(q.height - 1 - y) * row), row, flipped.begin() + std::ptrdiff_t(std::size_t(y) * row));
  // Encode in memory, then write through the checked path (stb's own file writer does
  // not report fwrite/fclose failures).
  std::string bytes;
  const auto append = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), std::size_t(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, q.width, q.height, 4, flipped.data(), int(row)))
    return makeError(ErrorCode::kIo, "could not encode '" + path + "' as PNG");
  return writeTextFile(path, bytes);
}

}  // namespace gsb
