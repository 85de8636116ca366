// gsbump io: meshes and textures loaded from users' files (Wavefront OBJ, glTF 2.0).
//
// Everything here has been validated by gsbump itself after the third-party parser
// returned (sizes, index ranges, finiteness, primitive modes, texture sizes): a
// LoadedAsset that exists is safe to build a Scene from. Conventions are gsbump's
// (core/mesh.h): texcoord v grows upwards and images are stored bottom row first, so
// glTF's texcoords are loaded as (u, 1 - v); tangents keep glTF's meaning, w = +-1 and
// bitangent = cross(normal, tangent.xyz) * w, which points along +v in gsbump's
// convention exactly as it points along -v in glTF's (normal maps are +Y up in both).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/animation.h>
#include <gsbump/core/deformation.h>
#include <gsbump/core/image.h>
#include <gsbump/core/mesh.h>
#include <gsbump/core/status.h>

namespace gsb::io {

// Where a part's normals came from.
enum class NormalSource { kFile, kComputedSmooth, kComputedFlat };

struct LoadedTexture {
  std::shared_ptr<const ImageRGBA8> image;  // decoded, bottom row first
  std::string encoded;                      // the file's bytes (PNG or JPEG), for copies
  std::string mime;                         // "image/png" or "image/jpeg"
};

struct LoadedMaterial {
  std::string name;
  std::optional<LoadedTexture> normalMap;  // tangent-space, +Y up
  float normalScale = 1.0f;                // glTF normalTexture.scale (1 for OBJ)
  std::optional<LoadedTexture> baseColor;
  glm::vec4 baseColorFactor{1.0f};
};

// One triangle list with one material (a glTF primitive, or the faces of an OBJ that
// share a material).
struct LoadedPart {
  std::string name;
  Mesh mesh;
  int material = -1;  // index into LoadedAsset::materials, -1 none
  NormalSource normals = NormalSource::kFile;
  std::optional<std::vector<glm::vec4>> tangents;  // authored (glTF TANGENT), per vertex
  // False when these faces have no texture coordinates (a glTF primitive without the
  // TEXCOORD_n its normal texture names, or the OBJ faces written without `vt`): the
  // texcoords are then all zero and the part is drawn without bump mapping on every path.
  bool hasTexcoords = true;
  // Vertices whose normal in the file was zero-length or non-finite, replaced by the
  // normalised sum of their faces' normals (repairNormals); exports flag them.
  std::vector<std::uint32_t> repairedNormals;
  // glTF JOINTS_n/WEIGHTS_n and morph targets (POSITION, NORMAL, TANGENT deltas), as
  // stored; poseAsset (io/pose.h) applies them. Empty for OBJ and static glTF.
  Deformer deformer;
  std::vector<float> morphWeights;  // the mesh's default weights (glTF mesh.weights), else zeros
};

// A glTF node as stored, for posing (io/pose.h): its local transform (`matrix`, or T, R,
// S, which animations replace channel by channel), parent, what it draws and with which
// skin, and its morph weights.
struct LoadedNode {
  std::string name;  // the node's name, or "node N"
  int parent = -1;
  std::optional<glm::dmat4> matrix;  // set: the local matrix (not animatable)
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z (glm's order); unit
  glm::dvec3 scale{1.0};
  std::vector<double> weights;  // node.weights, overriding the mesh's; empty: the mesh's
  int skin = -1;                // into LoadedAsset::skins
};

struct LoadedSkin {
  std::string name;
  std::vector<int> joints;              // node indices
  std::vector<glm::dmat4> inverseBind;  // one per joint (identity when the file has none)
};

struct AnimationChannel {
  int node = 0;
  ChannelPath path = ChannelPath::kTranslation;
  int sampler = 0;  // into LoadedAnimation::samplers
};

struct LoadedAnimation {
  std::string name;  // the animation's name, or "animation N"
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
  double start = 0, end = 0;  // the first and last key time over all its samplers
};

// One placement of a part in the world: a glTF node that references the part's mesh
// (composed down the node tree), or the identity for OBJ. A part placed by several
// nodes has several instances and is still one part.
struct LoadedInstance {
  int part = 0;
  glm::dmat4 world{1.0};  // column-major, glTF's convention; any invertible affine matrix
  std::string node;       // the node's name, or "node N"; empty for OBJ
  int nodeIndex = -1;     // into LoadedAsset::nodes; -1 for OBJ and node-less glTF
  // Set in an asset posed for drawing (poseAsset with kDeformOnDraw): the part's mesh is
  // the bind shape and this pose deforms it by the part's deformer when it is drawn.
  std::shared_ptr<const DrawPose> pose{};
};

struct LoadedAsset {
  std::string file;    // as given by the user; every message starts with it
  std::string format;  // "obj", "gltf", "glb"
  std::vector<LoadedPart> parts;
  std::vector<LoadedMaterial> materials;
  std::vector<LoadedInstance> instances;  // empty: every part once, identity (instancesOf)
  // What was skipped or replaced while loading, one line each ("FILE: ..."): lines and
  // points, a missing MTL or texture, a texCoord set that is not there. Commands print
  // them; --strict turns the first into an error (exit 2).
  std::vector<std::string> warnings;
  // What moves (glTF only; io/pose.h): the node tree, skins and animations. A posed asset
  // (poseAsset) has none of them: its parts are the deformed meshes.
  std::vector<LoadedNode> nodes;
  std::vector<LoadedSkin> skins;
  std::vector<LoadedAnimation> animations;

  std::size_t triangleCount() const;
  bool hasAuthoredTangents() const;
};

// Hard limits of the loaders (each also bounds what a corrupt file can make us allocate).
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 30;  // 1 GiB per file
constexpr std::uint64_t kMaxVertices = std::uint64_t(1) << 26;   // 67M per part
constexpr std::uint64_t kMaxIndices = std::uint64_t(3) << 26;    // 67M triangles per part
constexpr int kMaxTextureSide = 16384;

// The asset's instances, or one identity instance per part when it lists none.
std::vector<LoadedInstance> instancesOf(const LoadedAsset& asset);

// Smooth, area-weighted vertex normals (the sum of the unnormalised face normals of the
// triangles that use a vertex); a vertex whose sum vanishes gets its first face's
// normal, or +Z when every face it touches is degenerate.
std::vector<glm::vec3> computeSmoothNormals(const Mesh& mesh);

// Normals as found in the wild, made usable; every loader calls it on every part whose
// normals came from the file. A normal that is zero-length or has a NaN/Inf component is
// replaced by the normalised sum of the unnormalised face normals of the triangles
// around it (the triangles that use any vertex at the same position in the part, so the
// vertices split at a UV seam or welded per (v, vt, vn) get the same normal), else by
// the first non-degenerate face normal among them, else +Z, and its index is appended to
// `part.repairedNormals` (ascending). Every other normal is normalised (finite but not
// unit length: silently). The caller adds one warning per part with repairs:
// "FILE: part N 'NAME': K zero-length or non-finite normals replaced by face normals".
void repairNormals(LoadedPart& part);

// The final check every loader ends with: finiteness of positions and texcoords (and of
// normals, which repairNormals has made finite), index ranges, counts, tangents
// w = +-1, texture sizes. `file` prefixes the message.
Status validateAsset(const LoadedAsset& asset);

}  // namespace gsb::io
