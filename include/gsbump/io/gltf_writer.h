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
//
// An asset with nodes (LoadedAsset::nodes, as the glTF loader reads them) is written with
// its motion instead, so that it loads back as it was:
// - nodes: every LoadedNode in order, with its name, children (from the parent links),
//   `matrix` when set, else translation, rotation and scale where they are not the
//   defaults (doubles, written with 17 significant digits: they read back exactly),
//   weights and skin; scene 0 lists the nodes without a parent. An instance that names no
//   node (nodeIndex -1) gets a root node of its own, appended after them, with its world
//   matrix; the world matrices of the others follow from the tree.
// - meshes: one per distinct set of parts a node draws (instances[i].nodeIndex), its
//   primitives those parts in ascending order, the meshes ordered by their part lists (so
//   the parts load back in their order), named after the part, or "NAME" for parts named
//   "NAME#0", "NAME#1", ... as the loader names them; mesh.weights from the first part's
//   morphWeights unless they are all zero (glTF's default). Parts no instance draws are
//   left out.
// - per primitive, besides the attributes above: TANGENT from `tangents` or else from
//   LoadedPart::tangents; JOINTS_n (UNSIGNED_BYTE VEC4 when every joint index of the set
//   is below 256, else UNSIGNED_SHORT: joint indices must be below 65536) and WEIGHTS_n
//   (FLOAT VEC4) per influence set; morph targets with POSITION (with min and max),
//   NORMAL and TANGENT float VEC3 deltas where the target has them (TANGENT deltas only
//   when the primitive has a TANGENT; a target with none of them gets zero POSITION
//   deltas, since glTF needs one attribute). These views are vertex attributes (34962).
// - skins: joints and an inverseBindMatrices accessor (MAT4 float).
// - animations: per sampler an input accessor (SCALAR float, with min and max) and an
//   output accessor (float; VEC3 for translation and scale, VEC4 for rotation, SCALAR
//   with one value per target for weights, by the channels that use it; an unused
//   sampler by its width), its interpolation, and the channels {sampler, target {node,
//   path}}. An animation without channels or samplers is left out (glTF requires both).
//   Their views, and the inverse bind matrices', have no target.
// Key times, values and inverse bind matrices are rounded to float32, as glTF stores them.
// Without nodes the output is the layout above, whatever the parts' deformers hold.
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
