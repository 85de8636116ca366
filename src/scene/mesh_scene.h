// gsbump io: a Scene from a user's mesh file (`--mesh FILE`).
//
// One draw per instance (asset.h: a glTF node's placement of a part, or each OBJ part
// once), its world matrix the draw's placement (core/placement.h: every path builds
// frames from the placed, world-space triangles; a mirroring node draws a copy of the
// part with reversed winding), model matrix identity; parts without texcoords are
// drawn without bump mapping (Draw::bump). The camera is framed to the world bounds (looking from +Z, slightly above and to the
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

#include <gsbump/io/asset.h>
#include "scene/scene.h"

namespace gsb::io {

// By extension: .obj, .gltf, .glb (any case); anything else is unknown-format.
Result<LoadedAsset> loadMesh(const std::string& path);

struct MeshScene {
  Scene scene;
  std::shared_ptr<const LoadedAsset> asset;  // scene.meshes[i] is asset->parts[i].mesh
  std::vector<std::string> notes;            // one line each: computed normals, fallback maps (--verbose)
  // One line per part without texcoords ("FILE: part 2 'Body': no texcoords, bump
  // mapping left out"); every command prints them.
  std::vector<std::string> bumpLeftOut;
  std::vector<int> drawPart;  // scene.draws[i] draws asset->parts[drawPart[i]]
  // The loader's warnings (LoadedAsset::warnings: what was skipped or replaced), one
  // line each; every command prints them, with or without --verbose.
  std::vector<std::string> warnings;
  // For a file with skins, morph targets or animations: the pose drawn (io/pose.h),
  // one line; every command prints it.
  std::vector<std::string> poseNotes;
};

Result<MeshScene> sceneFromAsset(std::shared_ptr<const LoadedAsset> asset, const SceneOptions& options);

// What every command calls: options.meshFile set -> the mesh's scene (the name is then
// unused; --tess is a usage error), otherwise core's buildScene(name, options). The
// loader's warnings go to MeshScene::warnings; with options.strict the first of them
// is the error instead (warningAsError, io/errors.h).
Result<MeshScene> buildSceneOrMesh(const std::string& name, const SceneOptions& options);

}  // namespace gsb::io
