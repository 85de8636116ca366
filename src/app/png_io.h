// gsbump app: PNG files (stb_image / stb_image_write from Debian's libstb) and the one
// function every output file goes through.
//
// Files are top row first; images in gsbump are bottom row first (see core/image.h),
// so both directions flip.
//
// Output rules (writeOutput, checkWritable): a symbolic link is followed to its final
// target, and the target is judged by the same rules. A new path or an existing regular
// file is written to a temporary file in the same directory and renamed into place only
// when complete, so an error never leaves a partial file (a symlink stays a link; its
// target is replaced). An existing FIFO or character device is opened and written
// directly (no temporary file, never replaced). Anything else (a directory, a socket, a
// block device) is refused. "-" is standard output (writePng only). Every failure is
// kIo (exit 2), one line naming the path.
#pragma once

#include <string>

#include "core/image.h"
#include "core/status.h"

namespace gsb {

constexpr int kMaxImageSide = 16384;

// 8-bit RGBA (grey and RGB files are expanded). Rejects missing files, directories,
// undecodable data, 0x0 and sides over kMaxImageSide with kInvalidInput / kIo.
Result<ImageRGBA8> readPngRGBA8(const std::string& path);
// One channel in [0,1] (the red channel, or grey).
Result<ImageF> readPngHeight(const std::string& path);

// Writes an RGBA float image (clamped to [0,1], rounded to 8 bits); "-" is stdout.
Status writePng(const std::string& path, const ImageF& rgba);

// Writes bytes to `path` by the output rules above ("-" is a file named '-').
Status writeOutput(const std::string& path, const std::string& bytes);
// The same as writeOutput (kept for the text outputs).
Status writeTextFile(const std::string& path, const std::string& text);

// Fails (kIo) unless `path` can be written by the rules above: a new file in an existing
// writable directory, a regular file there, a writable FIFO or character device, or a
// symlink whose final target is one of these. "-" (stdout) passes.
Status checkWritable(const std::string& path);

// Fails (kIo) unless `dir` is an existing directory (symlinks followed) or can be created:
// its nearest existing ancestor is a writable directory.
Status checkOutputDir(const std::string& dir);

// Removes an output written by writeOutput when a later one of a set failed: the final
// target of a symlink, and only a regular file (a FIFO or device is left alone).
void removeWrittenOutput(const std::string& path);

}  // namespace gsb
