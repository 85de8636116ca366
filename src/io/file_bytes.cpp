#include "io/file_bytes.h"

#include <filesystem>
#include <fstream>

#include <gsbump/io/asset.h>
#include <gsbump/io/errors.h>

namespace gsb::io {
namespace fs = std::filesystem;

Result<std::string> readFileBytes(const std::string& file, const std::string& what, const std::string& path) {
  const std::string self = what.empty() ? std::string("the file") : what + " '" + path + "'";
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return badInput(file, BadInput::kMissingFile, self + " does not exist");
  if (fs::is_directory(st)) return badInput(file, BadInput::kNotRegularFile, self + " is a directory");
  if (!fs::is_regular_file(st)) return badInput(file, BadInput::kNotRegularFile, self + " is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return badInput(file, BadInput::kUnreadable, self + ": cannot read its size (" + ec.message() + ")");
  if (size > kMaxFileBytes)
    return badInput(file, BadInput::kUnreadable,
                    self + " is " + std::to_string(size) + " bytes; the limit is " + std::to_string(kMaxFileBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) return badInput(file, BadInput::kUnreadable, self + " cannot be opened");
  std::string bytes(std::size_t(size), '\0');
  in.read(bytes.data(), std::streamsize(size));
  if (std::size_t(in.gcount()) != size) return badInput(file, BadInput::kUnreadable, self + ": read failed");
  return bytes;
}

std::string directoryOf(const std::string& path) { return fs::path(path).parent_path().string(); }

std::string resolve(const std::string& dir, const std::string& uri) {
  const fs::path u(uri);
  if (u.is_absolute() || dir.empty()) return u.string();
  return (fs::path(dir) / u).string();
}

}  // namespace gsb::io
