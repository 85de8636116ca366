// gsbump core: scenes as data.
//
// A scene is meshes + materials + draws + lights + camera, and the feature bits that
// say which shader code it needs. Nothing here touches GL; src/render turns a Scene
// into draw calls. Object space is where every path builds its frame; lights and the
// eye are given in world space and moved into each draw's object space on the CPU,
// which is exact because model matrices are rigid (rotation, translation and uniform
// scale, checked by validateScene).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/deformation.h>
#include <gsbump/core/image.h>
#include <gsbump/core/mesh.h>
#include <gsbump/core/method_tangents.h>
#include <gsbump/core/path.h>
#include <gsbump/core/shader_kit.h>
#include <gsbump/core/status.h>
#include <gsbump/core/torus.h>
#include "scene/displacement.h"

namespace gsb {
namespace io {
struct LoadedAsset;
}

// Feature bits (kFeature*, lightCountBits, kMaxLights): core/shader_kit.h.

struct Material {
  std::string name;
  std::shared_ptr<const ImageRGBA8> normalMap;  // required when kFeatureNormalMap
  std::shared_ptr<const ImageRGBA8> baseColor;  // required when kFeatureBaseTexture
  glm::vec3 baseTint{1.0f};                     // multiplies the base colour
  glm::vec3 specular{0.0f};
  float shininess = 1.0f;
};

struct Light {
  glm::vec3 position;  // world space, point light without attenuation
  glm::vec3 color;
};

struct Camera {
  glm::vec3 eye, target, up{0, 1, 0};
  float fovyDegrees = 45.0f;
  float nearPlane = 0.1f, farPlane = 50.0f;
};

struct Draw {
  int mesh = 0;
  int material = 0;
  glm::mat4 model{1.0f};  // rigid: rotation, translation, uniform scale
  // Applied to the mesh before any frame is built (core/placement.h): any invertible
  // affine matrix, e.g. a glTF node's world matrix. Frames live in the placed space,
  // which `model` then maps to the world. Not the identity -> kFeaturePlacement.
  glm::mat4 placement{1.0f};
  // Set: the draw's mesh is deformed by Scene::deformers[mesh] in this pose before it is
  // placed (core/deformation.h; a skinned draw's placement is the identity, its joints
  // carry it to the world). Every path builds its frames from the deformed triangles:
  // the gs paths deform in the vertex stage, the others on the CPU (surfaceMesh), to the
  // bit alike. Any set -> kFeatureDeform.
  std::shared_ptr<const DrawPose> pose{};
  // False for a part without texture coordinates: it cannot carry a normal map, so it is
  // drawn on every path by one variant without tangent setup, shaded with its
  // interpolated normal (no normal map, no base texture; see drawFeatures).
  bool bump = true;
  // What a report calls it: a mesh file's part and node ("part 2 'roof'"); "" for the
  // built-in scenes (drawLabel then says "draw N").
  std::string name{};
};

// The Cg book's normalization cube map: each texel of the six faces (GL order +X, -X,
// +Y, -Y, +Z, -Z; face coordinates per OpenGL 4.5 table 8.19) holds the unit vector of
// its direction, encoded rgb = n*0.5 + 0.5.
std::shared_ptr<const std::vector<ImageRGBA8>> makeNormalizationCubeMap(int size);

struct Scene {
  std::string name;
  std::string description;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Draw> draws;
  std::vector<Light> lights;
  float ambient = 0.1f;
  Camera camera;
  std::uint32_t features = 0;                                    // material bits | lightCountBits(lights.size())
  std::optional<TorusParams> torus;                              // set when meshes[0] is the analytic torus
  std::shared_ptr<const std::vector<ImageRGBA8>> normalizeCube;  // required when kFeatureCubeNormalize
  std::optional<Displacement> displacement;                      // required when kFeatureDisplace (src/scene/displacement.h)
  // Per mesh (empty, or one per mesh; null: not deformable): the skin influences and morph
  // targets the draws with a pose deform it by.
  std::vector<std::shared_ptr<const Deformer>> deformers;
  // Per mesh (empty, or one per mesh; null: not kept): mikk-carried's frames of the bind
  // shape (carriedMikkTangents with no pose), kept by whoever draws a mesh in many poses
  // (the moving bench), as an engine bakes them once; absent, mikk-carried computes them.
  std::vector<std::shared_ptr<const MethodTangents>> bindTangents;
};

// "draw 3 (part 2 'roof')" or "draw 3": how a report names draw `d` of `scene`.
std::string drawLabel(const Scene& scene, std::size_t d);

// Inputs a user can change from the command line.
struct SceneOptions {
  std::optional<glm::ivec2> tess;               // --tess S,T (parametric meshes only)
  std::optional<float> bumpStrength;            // --bump-strength (height-map relief in texels)
  std::shared_ptr<const ImageRGBA8> normalMap;  // --normal-map FILE (replaces every material's)
  std::shared_ptr<const ImageF> heightMap;      // --height-map FILE (converted with bumpStrength)
  std::string meshFile;                         // --mesh FILE: io::buildSceneOrMesh loads it (buildScene ignores it)
  std::optional<float> displace;                // --displace AMOUNT (brick-wall, two-planes, torus)
  bool detailBump = false;                      // --detail-bump: keep the normal map on the displaced surface
  bool shadows = false;                         // --shadows: shadow map for light 0
  bool strict = false;                          // --strict: a mesh file's first load warning is an error (exit 2)
  std::optional<double> time;                   // --time SECONDS: a mesh file's pose (io/pose.h)
  std::string animation;                        // --animation NAME|INDEX: which of its animations
  // The mesh file as already loaded (the demo poses it again at each frame of an
  // animation without reading the file again); null: io::buildSceneOrMesh loads meshFile.
  std::shared_ptr<const io::LoadedAsset> meshAsset;
};

struct SceneInfo {
  const char* name;
  const char* summary;
};
std::vector<SceneInfo> sceneCatalog();

Result<Scene> buildScene(const std::string& name, const SceneOptions& options);

// A scene that frames one mesh of the stability battery: brick normal map, specular,
// one light, camera and light scaled to the mesh, model matrix translating it to the
// origin (the frames are still built from the mesh's own object-space coordinates).
// `zeroTexelMap` swaps in a normal map whose bilinear filtering passes through the
// zero vector (columns alternating 127 and 128). Not validated: the caller decides.
Scene makeCaseScene(const std::string& name, const Mesh& mesh, bool zeroTexelMap);

// The feature bits one draw is shaded with: the scene's, less the normal map and base
// texture when the draw has no bump mapping (Draw::bump false).
std::uint32_t drawFeatures(const Scene& scene, const Draw& draw);

// The deformer of a draw with a pose, else null.
const Deformer* deformerOf(const Scene& scene, const Draw& draw);

// The triangles of one draw as the attribute paths and every CPU reference see them:
// the draw's mesh, deformed (deformMesh) when the draw has a pose, displaced (displaceMesh) when the scene displaces, then placed
// (placeMesh; a displaced mesh's face normals are then taken from the placed corners,
// as the geometry stage takes them). Returns the scene's own mesh where neither applies
// (no copy), else `scratch`, which it fills.
const Mesh& surfaceMesh(const Scene& scene, const Draw& draw, Mesh& scratch);

// Sizes, indices, finiteness, rigid model matrices, valid placements (and
// kFeaturePlacement set exactly when one is not the identity), feature/texture consistency.
Status validateScene(const Scene& scene);

// Projection * view of the scene's camera for a width x height target (GL clip space).
// The renderer draws with it and the CPU reference projects with it.
glm::mat4 viewProjection(const Scene& scene, int width, int height);

// The scene as the attribute paths draw it: every mesh replaced by displaceMesh() (de-
// indexed, displaced, face normals) and kFeatureDisplace cleared; every placed draw
// given its own placed mesh (surfaceMesh), its placement the identity and
// kFeaturePlacement cleared. The CPU references
// (frames, visibility, reference shading, budgets) are computed on it; for a scene
// without displacement it is a copy.
Scene surfaceScene(const Scene& scene);

// The light-0 shadow map's projection * view: a perspective frustum from the light
// towards the centre of the scene's bounds (displaced by at most |amount|), wide enough
// to hold its bounding sphere. Every path's shadow pass and lookup use it.
glm::mat4 shadowViewProjection(const Scene& scene);

// Default tessellation of displaced scenes (cells per side), and the bump strength
// (texels of relief, see heightToNormal) whose normal map matches a displacement of
// `amount` on the brick wall: its 2x2 object units carry 2x2 repeats of a 256-texel
// map, 256 texels per object unit, so a height step dh over one texel is a slope of
// 256 * amount * dh either way.
constexpr int kDisplacedTessDefault = 128;
float matchingBumpStrength(float amount);

// Whether `path` can run on `scene` (analytic needs an analytic frame).
Status pathAvailable(const Scene& scene, Path path);

}  // namespace gsb
