// gsbump io: glTF 2.0, .gltf (JSON, external or data-URI buffers and images) and .glb,
// through tinygltf (Debian's libtinygltf, a compiled shared library).
//
// gsbump does its own file access (tinygltf's default file callbacks expand paths with
// wordexp, which runs shell substitutions on names taken from the file), its own GLB
// header check before tinygltf sees the bytes (tinygltf 2.7 lets the BIN chunk end up to
// 8 bytes past the file), its own image decoding (io/image_decode.h), and validates every
// accessor, buffer view, index, material and texture itself after tinygltf returns.
//
// What is read (docs/formats.md has the details): the default scene's node hierarchy
// (else scenes[0], else every root node; a file without nodes draws each mesh once as
// is), `matrix` or T * R * S composed in double, world = parent * local; one part per
// TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN primitive of each drawn mesh (strips and fans
// become triangle lists; points and lines are skipped with a warning), placed once per
// node that draws the mesh (LoadedAsset::instances); POSITION, NORMAL, TANGENT, indices
// and the TEXCOORD_n the material maps with (normalTexture.texCoord, else
// baseColorTexture.texCoord), with KHR_texture_transform baked into those texcoords and
// KHR_mesh_quantization's integer attributes when the file lists it; each primitive's
// material (normalTexture and its scale, pbrMetallicRoughness.baseColorTexture and
// baseColorFactor); skins, morph targets and animations (io/gltf_motion.cpp reads them into
// LoadedAsset's nodes, skins, animations and each part's deformer; io/pose.h applies them).
// Cameras are ignored. A
// primitive without NORMAL gets flat normals, as the glTF specification requires (its
// triangles are unwelded: three vertices each, with the face normal); normals from the
// file go through repairNormals.
#pragma once

#include <string>

#include <gsbump/io/asset.h>

namespace gsb::io {

Result<LoadedAsset> loadGltf(const std::string& path);

// `bytes` is the whole .gltf or .glb (chosen by the GLB magic when `binary` is true);
// external files resolve against `baseDir`. The fuzz target calls this.
Result<LoadedAsset> parseGltf(const std::string& file, const std::string& bytes, bool binary, const std::string& baseDir);

}  // namespace gsb::io
