// gsbump io: writes a LoadedAsset as one self-contained .gltf (JSON with the buffer and
// the images as base64 data URIs) or as one GLB (binary glTF: the JSON chunk, then the
// buffer and the images in the BIN chunk), optionally with a TANGENT attribute per part.
//
// The layout: one mesh per part with one TRIANGLES primitive, one node per mesh (no
// transform; both named after the part) in scene 0, one material per LoadedMaterial
// (normalTexture with its scale, baseColorTexture and baseColorFactor; the images are
// the original PNG/JPEG bytes), one buffer holding, per part, POSITION, NORMAL,
// TEXCOORD_0 (v written as 1 - v, glTF's convention), TANGENT and uint32 indices, each
// in its own tightly packed buffer view at a 4-byte aligned offset, with its target
// (34962 ARRAY_BUFFER for attributes, 34963 ELEMENT_ARRAY_BUFFER for indices; none for
// images). POSITION carries min and max, as the specification requires. A part without
// texcoords (LoadedPart::hasTexcoords false) has no TEXCOORD_0 and, when its material
// has textures, uses an untextured twin of it ("NAME (untextured)", appended after the
// materials), since a texture needs coordinates.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <gsbump/io/asset.h>

namespace gsb::io {

// `tangents[i]`, when set, holds one vec4 per vertex of asset.parts[i].mesh (w = +-1).
std::string gltfText(const LoadedAsset& asset, const std::vector<std::optional<std::vector<glm::vec4>>>& tangents = {});

// The same document as a GLB: 12-byte header (magic "glTF", version 2, total length),
// the JSON chunk padded with spaces, the BIN chunk padded with zeros, each chunk a
// multiple of 4 bytes; the images are buffer views with their mimeType. kUsage when the
// file would pass the container's 4 GiB limit.
Result<std::string> glbBytes(const LoadedAsset& asset, const std::vector<std::optional<std::vector<glm::vec4>>>& tangents = {});

// Standard base64 (RFC 4648, with padding).
std::string base64(const std::string& bytes);

}  // namespace gsb::io
