// gsbump io: writes a LoadedAsset as one self-contained .gltf (JSON with the buffer and
// the images as base64 data URIs), optionally with a TANGENT attribute per part.
//
// The layout: one mesh per part with one TRIANGLES primitive, one node per mesh, one
// material per LoadedMaterial (normalTexture with its scale, baseColorTexture and
// baseColorFactor; the images are the original PNG/JPEG bytes), one buffer holding, per
// part, POSITION, NORMAL, TEXCOORD_0 (v written as 1 - v, glTF's convention), TANGENT
// and uint32 indices, each in its own buffer view. POSITION carries min and max.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/asset.h"

namespace gsb::io {

// `tangents[i]`, when set, holds one vec4 per vertex of asset.parts[i].mesh (w = +-1).
std::string gltfText(const LoadedAsset& asset, const std::vector<std::optional<std::vector<glm::vec4>>>& tangents = {});

// Standard base64 (RFC 4648, with padding).
std::string base64(const std::string& bytes);

}  // namespace gsb::io
