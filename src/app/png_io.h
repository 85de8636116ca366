// gsbump app: PNG files (stb_image / stb_image_write from Debian's libstb).
//
// Files are top row first; images in gsbump are bottom row first (see core/image.h),
// so both directions flip. Writing goes to a temporary file in the same directory that
// is renamed into place only when complete: an error never leaves a partial file.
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

// Writes an RGBA float image (clamped to [0,1], rounded to 8 bits).
Status writePng(const std::string& path, const ImageF& rgba);

// Writes text through a temporary file renamed into place (never a partial file).
Status writeTextFile(const std::string& path, const std::string& text);

// Fails (kIo) unless `path` names a file that can be created in an existing directory.
Status checkWritable(const std::string& path);

}  // namespace gsb
