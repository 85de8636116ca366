// gsbump io: a Scene from a user's mesh file (`--mesh FILE`).
//
// One draw per part, model matrix identity (frames are built in the file's object
// space), the camera framed to the bounds (looking from +Z, slightly above and to the
// right, at 2.6 bounding radii), one white point light beside the camera, ambient 0.1,
// Blinn-Phong specular 0.25 with shininess 32. Materials come from the file: its normal
// map (glTF normalTexture.scale baked into the texels: n.xy *= scale, renormalised) and
// base-colour texture and factor; a material without a normal map gets gsbump's brick
// normal map, so every mesh shows its tangent frames. `--normal-map`/`--height-map`
// replace every material's normal map as on the built-in scenes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"
#include "io/asset.h"

namespace gsb::io {

// By extension: .obj, .gltf, .glb (any case); anything else is unknown-format.
Result<LoadedAsset> loadMesh(const std::string& path);

struct MeshScene {
  Scene scene;
  std::shared_ptr<const LoadedAsset> asset;  // scene.meshes[i] is asset->parts[i].mesh
  std::vector<std::string> notes;            // one line each: computed normals, fallback maps
};

Result<MeshScene> sceneFromAsset(std::shared_ptr<const LoadedAsset> asset, const SceneOptions& options);

// What every command calls: options.meshFile set -> the mesh's scene (the name is then
// unused; --tess is a usage error), otherwise core's buildScene(name, options).
Result<MeshScene> buildSceneOrMesh(const std::string& name, const SceneOptions& options);

}  // namespace gsb::io
