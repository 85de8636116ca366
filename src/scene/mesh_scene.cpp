#include "scene/mesh_scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gsbump/core/height_map.h>
#include <gsbump/core/placement.h>
#include <gsbump/io/errors.h>
#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/obj_loader.h>
#include <gsbump/io/pose.h>

namespace gsb::io {
namespace fs = std::filesystem;
namespace {

std::shared_ptr<const ImageRGBA8> withNormalScale(const std::shared_ptr<const ImageRGBA8>& img, float scale) {
  if (scale == 1.0f) return img;
  auto out = std::make_shared<ImageRGBA8>(img->width, img->height);
  for (std::size_t i = 0; i + 3 < img->data.size(); i += 4) {
    glm::vec3 n = decodeNormal({img->data[i], img->data[i + 1], img->data[i + 2], img->data[i + 3]});
    n.x *= scale, n.y *= scale;  // glTF: scaledNormal = normalize((n * 2 - 1) * vec3(scale, scale, 1))
    const float len = glm::length(n);
    n = len > 0 && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1);
    for (int c = 0; c < 3; ++c)
      out->data[i + std::size_t(c)] = std::uint8_t(std::lround(std::clamp(n[c] * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f));
    out->data[i + 3] = img->data[i + 3];
  }
  return out;
}

std::shared_ptr<const ImageRGBA8> brickNormalMap(const SceneOptions& o) {
  if (o.normalMap) return o.normalMap;
  const float strength = o.bumpStrength.value_or(4.0f);
  if (o.heightMap) return std::make_shared<const ImageRGBA8>(encodeNormalMap(heightToNormal(*o.heightMap, strength)));
  return std::make_shared<const ImageRGBA8>(encodeNormalMap(heightToNormal(makeBrickHeight(256), strength)));
}

const char* normalSourceText(NormalSource s) {
  return s == NormalSource::kComputedFlat ? "flat (face normals, glTF's rule)" : "smooth (area-weighted vertex normals)";
}

}  // namespace

Result<LoadedAsset> loadMesh(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj") return loadObj(path);
  if (ext == ".gltf" || ext == ".glb") return loadGltf(path);
  return badInput(path, BadInput::kUnknownFormat, "extension '" + ext + "' is not .obj, .gltf or .glb");
}

Result<MeshScene> sceneFromAsset(std::shared_ptr<const LoadedAsset> asset, const SceneOptions& options) {
  MeshScene ms;
  ms.asset = asset;
  Scene& s = ms.scene;
  s.name = fs::path(asset->file).stem().string();
  if (s.name.empty()) s.name = "mesh";
  s.description = "mesh file " + asset->file;
  const bool override = options.normalMap || options.heightMap;
  const std::shared_ptr<const ImageRGBA8> fallback = brickNormalMap(options);
  bool anyBase = false;
  for (const LoadedMaterial& m : asset->materials) anyBase = anyBase || m.baseColor.has_value();
  const auto white = std::make_shared<ImageRGBA8>(1, 1);
  std::fill(white->data.begin(), white->data.end(), std::uint8_t(255));
  std::vector<bool> usesFallback;
  const auto makeMaterial = [&](const LoadedMaterial* lm) {
    Material mat;
    mat.name = lm ? lm->name : "default";
    if (lm && lm->normalMap && !override) mat.normalMap = withNormalScale(lm->normalMap->image, lm->normalScale);
    else mat.normalMap = fallback;
    usesFallback.push_back(!override && !(lm && lm->normalMap));
    if (anyBase) mat.baseColor = lm && lm->baseColor ? lm->baseColor->image : white;
    mat.baseTint = lm ? glm::vec3(lm->baseColorFactor) : glm::vec3(0.75f);
    mat.specular = glm::vec3(0.25f);
    mat.shininess = 32.0f;
    return mat;
  };
  for (const LoadedMaterial& m : asset->materials) s.materials.push_back(makeMaterial(&m));
  const int defaultMaterial = int(s.materials.size());
  s.materials.push_back(makeMaterial(nullptr));
  // One scene mesh per part, plus one with reversed winding for the parts that a
  // mirroring node places (core/placement.h), shared by all such nodes.
  std::vector<int> meshOf(asset->parts.size(), -1), mirroredMeshOf(asset->parts.size(), -1);
  bool deforms = false;
  for (const LoadedInstance& inst : asset->instances) deforms = deforms || inst.pose;
  const auto addMesh = [&](Mesh m, const LoadedPart& p) {
    s.meshes.push_back(std::move(m));
    if (deforms)
      s.deformers.push_back(p.deformer.skinned() || !p.deformer.targets.empty() ? std::make_shared<const Deformer>(p.deformer) : nullptr);
  };
  for (std::size_t i = 0; i < asset->parts.size(); ++i) {
    meshOf[i] = int(s.meshes.size());
    addMesh(asset->parts[i].mesh, asset->parts[i]);
  }
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  bool placed = false;
  for (const LoadedInstance& inst : instancesOf(*asset)) {
    const LoadedPart& p = asset->parts[std::size_t(inst.part)];
    const glm::mat4 placement(inst.world);
    if (!isValidPlacement(placement))
      return badInput(asset->file, BadInput::kNonFinite,
                      "the world matrix of " + (inst.node.empty() ? std::string("a node") : inst.node) +
                          " is not a finite, invertible affine matrix in float");
    int mesh = meshOf[std::size_t(inst.part)];
    if (glm::determinant(glm::dmat3(inst.world)) < 0) {
      if (mirroredMeshOf[std::size_t(inst.part)] < 0) {
        mirroredMeshOf[std::size_t(inst.part)] = int(s.meshes.size());
        addMesh(reversedWinding(p.mesh), p);
      }
      mesh = mirroredMeshOf[std::size_t(inst.part)];
    }
    Draw d;
    d.mesh = mesh;
    d.material = p.material >= 0 ? p.material : defaultMaterial;
    d.placement = placement;
    d.bump = p.hasTexcoords;
    d.name = "part " + std::to_string(inst.part) + (p.name.empty() ? "" : " '" + p.name + "'") +
             (inst.node.empty() ? "" : ", node '" + inst.node + "'");
    d.pose = inst.pose;
    placed = placed || !isIdentity(placement);
    s.draws.push_back(d);
    ms.drawPart.push_back(inst.part);
    const Mesh shape = inst.pose ? deformMesh(p.mesh, p.deformer, *inst.pose) : Mesh{};
    for (const glm::vec3& v : (inst.pose ? shape : p.mesh).positions) {
      const glm::dvec3 w(placedPosition(v, placement));
      lo = glm::min(lo, w), hi = glm::max(hi, w);
    }
  }
  for (std::size_t i = 0; i < asset->parts.size(); ++i) {
    const LoadedPart& p = asset->parts[i];
    const std::string part = "part " + std::to_string(i) + (p.name.empty() ? "" : " '" + p.name + "'");
    if (p.normals != NormalSource::kFile)
      ms.notes.push_back(asset->file + ": " + part + " has no normals; computed " + normalSourceText(p.normals));
    if (!p.hasTexcoords) ms.bumpLeftOut.push_back(asset->file + ": " + part + ": no texcoords, bump mapping left out");
  }
  bool fallbacks = false, anyBump = false;
  for (const Draw& d : s.draws) {
    fallbacks = fallbacks || (d.bump && usesFallback[std::size_t(d.material)]);
    anyBump = anyBump || d.bump;
  }
  if (fallbacks) ms.notes.push_back(asset->file + ": no normal map in the file; using gsbump's brick normal map");
  const glm::dvec3 centre = (lo + hi) * 0.5;
  double radius = glm::length(hi - lo) * 0.5;
  if (!(radius > 0) || !std::isfinite(radius)) radius = 1;
  if (!(glm::length(centre) + 3.0 * radius < 1e30))  // keeps every float conversion below in range
    return badInput(asset->file, BadInput::kNonFinite, "the bounds are too large to frame");
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.35, 0.45, 1.0));
  s.camera.eye = glm::vec3(centre + dir * (2.6 * radius));
  s.camera.target = glm::vec3(centre);
  s.camera.up = {0, 1, 0};
  s.camera.fovyDegrees = 45.0f;
  s.camera.nearPlane = float(0.05 * radius);
  s.camera.farPlane = float(10.0 * radius);
  s.lights.push_back({glm::vec3(centre + glm::dvec3(1.2, 1.6, 2.4) * radius), {1.0f, 1.0f, 0.97f}});
  // Leave out what no draw needs: without a part that has texcoords, no normal map and
  // no base texture are compiled at all.
  s.features = kFeatureSpecular | lightCountBits(1) | (placed ? kFeaturePlacement : 0u) | (deforms ? kFeatureDeform : 0u);
  if (anyBump) s.features |= kFeatureNormalMap | (anyBase ? kFeatureBaseTexture : 0u);
  if (Status st = validateScene(s); !st) return badInput(asset->file, BadInput::kSchema, st.message);
  return ms;
}

Result<MeshScene> buildSceneOrMesh(const std::string& name, const SceneOptions& options) {
  if (options.meshFile.empty()) {
    if (options.time || !options.animation.empty())
      return makeError(ErrorCode::kUsage, std::string(options.time ? "--time" : "--animation") +
                                              " applies to a --mesh file with animations; the built-in scenes do not move");
    Result<Scene> s = buildScene(name, options);
    if (!s.isOk()) return s.status();
    MeshScene ms;
    ms.scene = std::move(s.value());
    return ms;
  }
  if (options.tess) return makeError(ErrorCode::kUsage, "--tess does not apply to --mesh (a file's mesh has its own tessellation)");
  if (options.bumpStrength && !(std::isfinite(*options.bumpStrength) && *options.bumpStrength >= 0.0f))
    return makeError(ErrorCode::kUsage, "--bump-strength: must be a finite number >= 0");
  Result<LoadedAsset> a = options.meshAsset ? Result<LoadedAsset>(*options.meshAsset) : loadMesh(options.meshFile);
  if (!a.isOk()) return a.status();
  if (options.strict && !a->warnings.empty()) return warningAsError(a->file, a->warnings.front());
  std::vector<std::string> warnings = a->warnings, poseNotes;
  Result<LoadedAsset> posed = posedForOptions(std::move(a.value()), options.animation, options.time, poseNotes, PoseOutput::kDeformOnDraw);
  if (!posed.isOk()) return posed.status();
  Result<MeshScene> ms = sceneFromAsset(std::make_shared<const LoadedAsset>(std::move(posed.value())), options);
  if (ms.isOk()) ms->warnings = std::move(warnings), ms->poseNotes = std::move(poseNotes);
  return ms;
}

}  // namespace gsb::io
