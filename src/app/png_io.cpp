#include "app/png_io.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsbump/io/image_decode.h>

namespace gsb {
namespace fs = std::filesystem;

Result<std::shared_ptr<const ImageRGBA8>> readImage(const std::string& option, const std::string& path) {
  Result<io::LoadedTexture> tex = io::loadImageFile(option, "image", path);
  if (!tex.isOk()) return tex.status();
  return std::move(tex->image);
}

Result<ImageF> readHeightImage(const std::string& option, const std::string& path) {
  Result<std::shared_ptr<const ImageRGBA8>> rgba = readImage(option, path);
  if (!rgba.isOk()) return rgba.status();
  const ImageRGBA8& img = *rgba.value();
  ImageF h(img.width, img.height, 1);
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x) h.at(x, y, 0) = float(img.at(x, y).r) / 255.0f;
  return h;
}

namespace {

const char* kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISREG(m)) return "a regular file";
  return "of an unknown kind";
}

// How an output path is written: a temporary file renamed onto `path` (a new path or a
// regular file) or written through (a FIFO or character device). `path` is the final
// target of any symlinks; `shown` names it for messages ("link -> target").
struct OutputTarget {
  std::string path, shown;
  bool through = false;
};

Status dirWritable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return makeError(ErrorCode::kIo, "output directory '" + dir.string() + "' does not exist");
  if (!fs::is_directory(dir, ec)) return makeError(ErrorCode::kIo, "output directory '" + dir.string() + "' is not a directory");
  if (access(dir.c_str(), W_OK | X_OK) != 0) return makeError(ErrorCode::kIo, "output directory '" + dir.string() + "' is not writable");
  return Status::ok();
}

fs::path parentOf(const std::string& p) { return fs::path(p).parent_path().empty() ? fs::path(".") : fs::path(p).parent_path(); }

Result<OutputTarget> resolveOutput(const std::string& path) {
  if (path.empty()) return makeError(ErrorCode::kIo, "output path is empty");
  std::string p = path, shown = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (lstat(p.c_str(), &st) != 0) {
      if (errno != ENOENT && errno != ENOTDIR)
        return makeError(ErrorCode::kIo, "output '" + shown + "' cannot be inspected: " + std::strerror(errno));
      if (Status s = dirWritable(parentOf(p)); !s) return s;  // a new file (or a dangling link's new target)
      return OutputTarget{p, shown, false};
    }
    if (S_ISLNK(st.st_mode)) {
      std::string link(std::size_t(st.st_size > 0 ? st.st_size : 255) + 1, '\0');
      const ssize_t n = readlink(p.c_str(), link.data(), link.size());
      if (n < 0) return makeError(ErrorCode::kIo, "output '" + shown + "' is a symbolic link that cannot be read: " + std::strerror(errno));
      link.resize(std::size_t(n));
      p = fs::path(link).is_absolute() ? link : (parentOf(p) / link).string();
      shown = path + "' -> '" + p;
      continue;
    }
    if (S_ISREG(st.st_mode)) {
      if (Status s = dirWritable(parentOf(p)); !s) return s;  // the temporary file goes beside it
      return OutputTarget{p, shown, false};
    }
    if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
      if (access(p.c_str(), W_OK) != 0)
        return makeError(ErrorCode::kIo, "output '" + shown + "' (" + kindOf(st.st_mode) + ") is not writable");
      return OutputTarget{p, shown, true};
    }
    return makeError(ErrorCode::kIo, "output '" + shown + "' is " + kindOf(st.st_mode) +
                                         "; only a regular file, a FIFO or a character device can be written");
  }
  return makeError(ErrorCode::kIo, "output '" + path + "' has too many levels of symbolic links");
}

// Writes all of `bytes` to `fd` with SIGPIPE ignored, so a reader that closed early is an
// EPIPE error reported here, not a silent death by signal.
Status writeAll(int fd, const std::string& bytes, const std::string& shown) {
  struct sigaction ignore {
  }, saved{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &saved);
  std::size_t done = 0;
  int err = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;
      break;
    }
    done += std::size_t(n);
  }
  sigaction(SIGPIPE, &saved, nullptr);
  if (err) return makeError(ErrorCode::kIo, "could not write '" + shown + "': " + std::strerror(err));
  return Status::ok();
}

Status writeThrough(const OutputTarget& t, const std::string& bytes) {
  const int fd = ::open(t.path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return makeError(ErrorCode::kIo, "could not open '" + t.shown + "': " + std::strerror(errno));
  Status st = writeAll(fd, bytes, t.shown);
  if (::close(fd) != 0 && st) st = makeError(ErrorCode::kIo, "could not write '" + t.shown + "': " + std::strerror(errno));
  return st;
}

Status writeReplacing(const OutputTarget& t, const std::string& bytes) {
  const std::string tmp = t.path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << bytes;
    out.close();  // flush and close before judging: a full disk shows up here
    if (out.fail()) {
      std::error_code ec;
      fs::remove(tmp, ec);
      return makeError(ErrorCode::kIo, "could not write '" + t.shown + "'");
    }
  }
  std::error_code ec;
  fs::rename(tmp, t.path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return makeError(ErrorCode::kIo, "could not move the finished file to '" + t.shown + "'");
  }
  return Status::ok();
}

}  // namespace

Status checkWritable(const std::string& path) {
  if (path == "-") return Status::ok();
  Result<OutputTarget> t = resolveOutput(path);
  return t.isOk() ? Status::ok() : t.status();
}

Status checkOutputDir(const std::string& dir) {
  if (dir.empty()) return makeError(ErrorCode::kIo, "output directory name is empty");
  std::error_code ec;
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  const fs::file_status st = fs::status(p, ec);  // follows symlinks
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) {
      struct stat s {};
      const std::string what = ::stat(p.c_str(), &s) == 0 ? kindOf(s.st_mode) : "of an unknown kind";
      return makeError(ErrorCode::kIo, "'" + dir + "' exists and is not a directory (it is " + what + ")");
    }
    if (access(p.c_str(), W_OK | X_OK) != 0) return makeError(ErrorCode::kIo, "directory '" + dir + "' is not writable");
    return Status::ok();
  }
  if (fs::is_symlink(fs::symlink_status(p, ec))) return makeError(ErrorCode::kIo, "'" + dir + "' is a symbolic link to a missing target");
  for (fs::path up = p.parent_path();; up = up.parent_path()) {
    if (up.empty()) up = ".";
    const fs::file_status us = fs::status(up, ec);
    if (fs::exists(us)) {
      if (!fs::is_directory(us)) return makeError(ErrorCode::kIo, "cannot create '" + dir + "': '" + up.string() + "' is not a directory");
      if (access(up.c_str(), W_OK | X_OK) != 0)
        return makeError(ErrorCode::kIo, "cannot create '" + dir + "': '" + up.string() + "' is not writable");
      return Status::ok();
    }
    if (up == "." || up == up.root_path()) return makeError(ErrorCode::kIo, "cannot create '" + dir + "'");
  }
}

void removeWrittenOutput(const std::string& path) {
  Result<OutputTarget> t = resolveOutput(path);
  if (!t.isOk() || t->through) return;
  std::error_code ec;
  fs::remove(t->path, ec);
}

Status writeOutput(const std::string& path, const std::string& bytes) {
  Result<OutputTarget> t = resolveOutput(path);
  if (!t.isOk()) return t.status();
  return t->through ? writeThrough(t.value(), bytes) : writeReplacing(t.value(), bytes);
}

Status writeTextFile(const std::string& path, const std::string& text) { return writeOutput(path, text); }

Status writePng(const std::string& path, const ImageF& rgba) {
  if (path == "-" && isatty(1))
    return makeError(ErrorCode::kIo, "output '-': standard output is a terminal; redirect it to a file or a pipe");
  if (Status st = checkWritable(path); !st) return st;
  const ImageRGBA8 q = toRGBA8(rgba);
  std::vector<unsigned char> flipped(q.data.size());
  const std::size_t row = std::size_t(q.width) * 4;
  for (int y = 0; y < q.height; ++y)
    std::copy_n(q.data.begin() + std::ptrdiff_t(std::size_t(q.height - 1 - y) * row), row,
                flipped.begin() + std::ptrdiff_t(std::size_t(y) * row));
  // Encode in memory, then write through the checked path (stb's own file writer does
  // not report fwrite/fclose failures).
  std::string bytes;
  const auto append = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), std::size_t(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, q.width, q.height, 4, flipped.data(), int(row)))
    return makeError(ErrorCode::kIo, "could not encode '" + path + "' as PNG");
  if (path == "-") {
    std::fflush(stdout);
    return writeAll(1, bytes, "standard output");
  }
  return writeOutput(path, bytes);
}

}  // namespace gsb
