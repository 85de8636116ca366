// gsbump io: glTF 2.0, .gltf (JSON, external or data-URI buffers and images) and .glb,
// through tinygltf (Debian's libtinygltf, a compiled shared library).
//
// gsbump does its own file access (tinygltf's default file callbacks expand paths with
// wordexp, which runs shell substitutions on names taken from the file), its own GLB
// header check before tinygltf sees the bytes (tinygltf 2.7 lets the BIN chunk end up to
// 8 bytes past the file), its own image decoding (io/image_decode.h), and validates every
// accessor, buffer view, index, material and texture itself after tinygltf returns.
//
// What is read: every mesh's primitives (mode TRIANGLES only) with POSITION, NORMAL,
// TEXCOORD_0, TANGENT and indices; each primitive's material (normalTexture and its
// scale, pbrMetallicRoughness.baseColorTexture and baseColorFactor). Node transforms,
// skins, morph targets and animations are ignored: each mesh is drawn once in its own
// object space. A primitive without NORMAL gets flat normals, as the glTF specification
// requires (its triangles are unwelded: three vertices each, with the face normal).
#pragma once

#include <string>

#include "io/asset.h"

namespace gsb::io {

Result<LoadedAsset> loadGltf(const std::string& path);

// `bytes` is the whole .gltf or .glb (chosen by the GLB magic when `binary` is true);
// external files resolve against `baseDir`. The fuzz target calls this.
Result<LoadedAsset> parseGltf(const std::string& file, const std::string& bytes, bool binary, const std::string& baseDir);

}  // namespace gsb::io
