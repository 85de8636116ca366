// gsbump io: PNG and JPEG decoding for textures (stb_image from Debian's libstb),
// hardened: the signature and the size are checked from the header (stbi_info) before
// anything is allocated, 0x0 and sides over the limit are rejected, and every other
// format stb_image knows (BMP, GIF, PSD, ...) is refused.
#pragma once

#include <string>

#include <gsbump/core/image.h>
#include <gsbump/core/status.h>
#include <gsbump/io/asset.h>

namespace gsb::io {

// `file` and `what` name the image in the message ("mesh.gltf", "image 2").
// Output is RGBA8, bottom row first (core/image.h).
Result<LoadedTexture> decodeImage(const std::string& file, const std::string& what, std::string bytes, int maxSide = kMaxTextureSide);

// Reads and decodes an image file (readFileBytes + decodeImage).
Result<LoadedTexture> loadImageFile(const std::string& file, const std::string& what, const std::string& path,
                                    int maxSide = kMaxTextureSide);

}  // namespace gsb::io
