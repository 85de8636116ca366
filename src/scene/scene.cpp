#include "scene/scene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <gsbump/core/height_map.h>
#include <gsbump/core/placement.h>

namespace gsb {
namespace {

constexpr int kTextureSize = 256;
constexpr float kBrickStrength = 4.0f;    // texels of relief: bevels at about 30 degrees
constexpr float kStuccoStrength = 24.0f;  // gentle noise needs more gain for visible relief

struct MapSet {
  std::shared_ptr<const ImageRGBA8> brickNormal, stuccoNormal, brickColor, stuccoColor;
  std::shared_ptr<const ImageF> brickHeight;  // what --displace moves the vertices by
};

MapSet makeMaps(const SceneOptions& o) {
  const ImageF brick = makeBrickHeight(kTextureSize);
  const ImageF stucco = makeStuccoHeight(kTextureSize);
  MapSet m;
  const auto normalOf = [&](const ImageF& h, float defaultStrength) {
    return std::make_shared<const ImageRGBA8>(encodeNormalMap(heightToNormal(h, o.bumpStrength.value_or(defaultStrength))));
  };
  m.brickNormal = normalOf(brick, kBrickStrength);
  m.stuccoNormal = normalOf(stucco, kStuccoStrength);
  if (o.heightMap) m.brickNormal = m.stuccoNormal = normalOf(*o.heightMap, kBrickStrength);
  if (o.normalMap) m.brickNormal = m.stuccoNormal = o.normalMap;
  m.brickHeight = o.heightMap ? o.heightMap : std::make_shared<const ImageF>(brick);
  m.brickColor = std::make_shared<const ImageRGBA8>(toRGBA8(makeBrickColor(brick)));
  m.stuccoColor = std::make_shared<const ImageRGBA8>(toRGBA8(makeStuccoColor(stucco)));
  return m;
}

Material brickMaterial(const MapSet& m, bool textured) {
  Material mat;
  mat.name = "brick";
  mat.normalMap = m.brickNormal;
  if (textured) mat.baseColor = m.brickColor;
  else mat.baseTint = glm::vec3(0.70f, 0.32f, 0.22f);
  mat.specular = glm::vec3(0.35f);
  mat.shininess = 32.0f;
  return mat;
}

Material stuccoMaterial(const MapSet& m) {
  Material mat;
  mat.name = "stucco";
  mat.normalMap = m.stuccoNormal;
  mat.baseColor = m.stuccoColor;
  return mat;
}

glm::ivec2 tessOr(const SceneOptions& o, glm::ivec2 fallback) {
  if (!o.tess && o.displace) return {kDisplacedTessDefault, kDisplacedTessDefault};
  return o.tess.value_or(fallback);
}

// Triangles of the displaceable scenes at the tessellation `o` asks for, before any
// mesh is built (so an absurd --tess is refused without allocating it).
std::size_t plannedTriangles(const std::string& name, const SceneOptions& o) {
  if (name == "torus") {
    const glm::ivec2 t = o.tess.value_or(glm::ivec2(3 * kDisplacedTessDefault, kDisplacedTessDefault));
    return 2 * std::size_t(t.x) * std::size_t(t.y);
  }
  const glm::ivec2 t = tessOr(o, {1, 1});
  return (name == "two-planes" ? 4 : 2) * std::size_t(t.x) * std::size_t(t.y);
}

void finish(Scene& s, std::uint32_t materialBits) { s.features = materialBits | lightCountBits(int(s.lights.size())); }

Scene brickWall(const SceneOptions& o, const MapSet& maps) {
  Scene s;
  s.name = "brick-wall";
  const glm::ivec2 n = tessOr(o, {1, 1});
  s.meshes.push_back(makeGrid(n.x, n.y, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, [](float a, float b) { return glm::vec2(2 * a, 2 * b); }));
  s.materials.push_back(brickMaterial(maps, true));
  s.draws.push_back({0, 0, glm::mat4(1.0f)});
  s.lights.push_back({{1.2f, 0.9f, 1.3f}, {1.0f, 0.97f, 0.9f}});
  s.camera = {{0.25f, 0.15f, 2.8f}, {0, 0, 0}};
  finish(s, kFeatureNormalMap | kFeatureBaseTexture | kFeatureSpecular);
  return s;
}

Scene twoPlanes(const SceneOptions& o, const MapSet& maps) {
  Scene s;
  s.name = "two-planes";
  const glm::ivec2 n = tessOr(o, {1, 1});
  const auto uv = [](float a, float b) { return glm::vec2(2 * a, 2 * b); };
  Mesh m = makeGrid(n.x, n.y, {-1, 0, -1}, {2, 0, 0}, {0, 2, 0}, uv);        // wall, normal +Z
  appendMesh(m, makeGrid(n.x, n.y, {-1, 0, 1}, {2, 0, 0}, {0, 0, -2}, uv));  // floor, normal +Y
  s.meshes.push_back(std::move(m));
  s.materials.push_back(brickMaterial(maps, true));
  s.draws.push_back({0, 0, glm::mat4(1.0f)});
  s.lights.push_back({{0.6f, 1.5f, 0.5f}, {1.0f, 0.95f, 0.85f}});
  s.camera = {{0.9f, 1.6f, 3.4f}, {0, 0.55f, -0.3f}};
  finish(s, kFeatureNormalMap | kFeatureBaseTexture | kFeatureSpecular);
  return s;
}

Scene torusScene(const SceneOptions& o, const MapSet& maps) {
  Scene s;
  s.name = "torus";
  TorusParams p;
  if (o.displace) p.tessS = 3 * kDisplacedTessDefault, p.tessT = kDisplacedTessDefault;
  if (o.tess) p.tessS = o.tess->x, p.tessT = o.tess->y;
  s.meshes.push_back(makeTorus(p));
  s.torus = p;
  s.materials.push_back(brickMaterial(maps, false));
  s.draws.push_back({0, 0, glm::mat4(1.0f)});
  s.lights.push_back({{2.0f, -2.5f, 3.0f}, {0.9f, 0.88f, 0.8f}});
  s.lights.push_back({{-3.0f, 1.0f, 0.5f}, {0.25f, 0.3f, 0.45f}});
  s.camera = {{0.0f, -3.2f, 2.4f}, {0, 0, 0}, {0, 0, 1}};
  finish(s, kFeatureNormalMap | kFeatureSpecular);
  return s;
}

Scene instances(const SceneOptions&, const MapSet& maps) {
  Scene s;
  s.name = "instances";
  s.meshes.push_back(makeBox({0.55f, 0.55f, 0.55f}, 1.0f));
  s.materials.push_back(brickMaterial(maps, true));
  s.materials.push_back(stuccoMaterial(maps));
  const glm::mat4 left = glm::rotate(glm::translate(glm::mat4(1), {-0.75f, 0, 0}), glm::radians(35.0f), {0, 1, 0});
  const glm::mat4 right = glm::rotate(glm::translate(glm::mat4(1), {0.75f, 0, 0}), glm::radians(-30.0f), {0, 1, 0});
  s.draws.push_back({0, 0, left});
  s.draws.push_back({0, 1, right});
  s.lights.push_back({{0.5f, 2.0f, 2.5f}, {1.0f, 0.96f, 0.9f}});
  s.camera = {{0.0f, 1.3f, 3.6f}, {0, 0, 0}};
  finish(s, kFeatureNormalMap | kFeatureBaseTexture);  // no specular: its code is left out
  return s;
}

Scene sheared(const SceneOptions& o, const MapSet& maps) {
  Scene s;
  s.name = "sheared";
  const glm::ivec2 n = tessOr(o, {4, 8});
  constexpr float kShear = 0.6f;  // u = x + 0.6*y: 31 degrees between dP/du and grad u
  // Left half (x in [-1,0]): u = 1.5*(x + k*y); right half mirrored, u = -1.5*(x + k*y).
  // The halves are separate vertices, so the mirror seam at x = 0 is a real seam.
  const auto half = [&](float x0, float sign) {
    return makeGrid(n.x, n.y, {x0, -1, 0}, {1, 0, 0}, {0, 2, 0}, [=](float a, float b) {
      const float x = x0 + a, y = -1 + 2 * b;
      return glm::vec2(sign * 1.5f * (x + kShear * y), 1.5f * y);
    });
  };
  Mesh m = half(-1.0f, 1.0f);
  appendMesh(m, half(0.0f, -1.0f));
  s.meshes.push_back(std::move(m));
  s.materials.push_back(brickMaterial(maps, false));
  s.draws.push_back({0, 0, glm::rotate(glm::mat4(1), glm::radians(-20.0f), {1, 0, 0})});
  s.lights.push_back({{1.0f, 1.2f, 1.6f}, {1.0f, 1.0f, 0.95f}});
  s.camera = {{0.0f, -0.2f, 2.9f}, {0, 0, 0}};
  finish(s, kFeatureNormalMap | kFeatureSpecular);
  return s;
}

bool isRigid(const glm::mat4& m) {
  const glm::mat3 a(m);
  const glm::mat3 g = glm::transpose(a) * a;
  const float s2 = g[0][0];
  if (!(s2 > 0.0f) || !std::isfinite(s2)) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(g[i][j] - (i == j ? s2 : 0.0f)) > 1e-5f * s2) return false;
  return m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f;
}

}  // namespace

std::shared_ptr<const std::vector<ImageRGBA8>> makeNormalizationCubeMap(int size) {
  auto faces = std::make_shared<std::vector<ImageRGBA8>>();
  for (int f = 0; f < 6; ++f) {
    ImageF face(size, size, 3);
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const float sc = 2.0f * (float(i) + 0.5f) / float(size) - 1.0f, tc = 2.0f * (float(j) + 0.5f) / float(size) - 1.0f;
        const glm::vec3 dirs[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc}, {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
        const glm::vec3 n = glm::normalize(dirs[f]);
        for (int c = 0; c < 3; ++c) face.at(i, j, c) = n[c] * 0.5f + 0.5f;
      }
    faces->push_back(toRGBA8(face));
  }
  return faces;
}

Scene makeCaseScene(const std::string& name, const Mesh& mesh, bool zeroTexelMap) {
  Scene s;
  s.name = name;
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
  const glm::dvec3 centre = (lo + hi) * 0.5;
  double size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  if (!(size > 0) || !std::isfinite(size)) size = 1;
  const float sz = float(size);
  s.meshes.push_back(mesh);
  SceneOptions none;
  MapSet maps = makeMaps(none);
  if (zeroTexelMap) {
    auto img = std::make_shared<ImageRGBA8>(16, 16);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x)
        for (int c = 0; c < 3; ++c) img->data[(std::size_t(y) * 16 + x) * 4 + c] = std::uint8_t(x % 2 ? 128 : 127);
    for (int p = 0; p < 256; ++p) img->data[std::size_t(p) * 4 + 3] = 255;
    maps.brickNormal = img;
  }
  s.materials.push_back(brickMaterial(maps, false));
  s.draws.push_back({0, 0, glm::translate(glm::mat4(1.0f), -glm::vec3(centre))});
  s.lights.push_back({glm::vec3(0.8f, 0.9f, 1.6f) * sz, {1.0f, 1.0f, 1.0f}});
  s.camera = {glm::vec3(0.2f, 0.3f, 2.5f) * sz, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.01f * sz, 10.0f * sz};
  finish(s, kFeatureNormalMap | kFeatureSpecular);
  return s;
}

std::vector<SceneInfo> sceneCatalog() {
  return {
      {"brick-wall", "a quad in the XY plane (normal +Z) with a brick normal map, base texture and specular"},
      {"two-planes", "the brick wall plus a floor (normal +Y) under one light; the floor's frame rotates the light"},
      {"torus", "the lecture's torus, chart (u,v) = (-6s, 2t) (mirrored, w = -1), two lights, analytic frame"},
      {"instances", "one box drawn twice, with a brick and with a stucco bump map; diffuse only"},
      {"sheared", "a plane whose UVs are sheared by 31 degrees and mirrored on its right half"},
  };
}

Result<Scene> buildScene(const std::string& name, const SceneOptions& options) {
  if (options.tess && (options.tess->x < 1 || options.tess->y < 1 || options.tess->x > 4096 || options.tess->y > 4096))
    return makeError(ErrorCode::kUsage, "--tess: each count must be in 1..4096");
  if (options.bumpStrength && !(std::isfinite(*options.bumpStrength) && *options.bumpStrength >= 0.0f))
    return makeError(ErrorCode::kUsage, "--bump-strength: must be a finite number >= 0");
  if (options.displace) {
    if (name != "brick-wall" && name != "two-planes" && name != "torus")
      return makeError(ErrorCode::kUsage, "--displace: scene '" + name + "' has no displaced variant (brick-wall, two-planes, torus)");
    if (!std::isfinite(*options.displace)) return makeError(ErrorCode::kUsage, "--displace: the amount must be a finite number");
    const std::size_t tris = plannedTriangles(name, options);
    if (tris > kMaxDisplacedTriangles)
      return makeError(ErrorCode::kUsage, "--tess: the displaced " + name + " would have " + std::to_string(tris) +
                                              " triangles, more than the limit of " + std::to_string(kMaxDisplacedTriangles));
  }
  if (options.detailBump && !options.displace) return makeError(ErrorCode::kUsage, "--detail-bump needs --displace");
  const MapSet maps = makeMaps(options);
  Scene s;
  if (name == "brick-wall") s = brickWall(options, maps);
  else if (name == "two-planes") s = twoPlanes(options, maps);
  else if (name == "torus") s = torusScene(options, maps);
  else if (name == "sheared") s = sheared(options, maps);
  else if (name == "instances") {
    if (options.tess) return makeError(ErrorCode::kUsage, "--tess: scene 'instances' is a fixed box and takes no tessellation");
    s = instances(options, maps);
  } else {
    std::string known;
    for (const SceneInfo& i : sceneCatalog()) known += std::string(known.empty() ? "" : ", ") + i.name;
    return makeError(ErrorCode::kUsage, "unknown scene '" + name + "' (known: " + known + ")");
  }
  for (const SceneInfo& i : sceneCatalog())
    if (s.name == i.name) s.description = i.summary;
  if (options.displace) {
    s.displacement = Displacement{maps.brickHeight, *options.displace};
    s.name += "-displaced";
    s.description += "; displaced by the height map (amount " + std::to_string(*options.displace) + "), per-face normals" +
                     (options.detailBump ? ", normal map on top" : "");
    s.features |= kFeatureDisplace;
    if (!options.detailBump) s.features &= ~std::uint32_t(kFeatureNormalMap);
  }
  if (options.shadows) s.features |= kFeatureShadow;
  if (Status st = validateScene(s); !st) return st;
  return s;
}

Status validateScene(const Scene& s) {
  for (std::size_t i = 0; i < s.meshes.size(); ++i)
    if (Status st = validateMesh(s.meshes[i], s.name + "#" + std::to_string(i)); !st) return st;
  const int lights = lightCountOf(s.features);
  if (lights < 1 || lights > kMaxLights || std::size_t(lights) != s.lights.size())
    return makeError(ErrorCode::kInvalidInput, "scene '" + s.name + "': light count must be 1.." + std::to_string(kMaxLights));
  bool placed = false;
  for (const Draw& d : s.draws) {
    if (d.mesh < 0 || std::size_t(d.mesh) >= s.meshes.size() || d.material < 0 || std::size_t(d.material) >= s.materials.size())
      return makeError(ErrorCode::kInternal, "scene '" + s.name + "': draw refers to a missing mesh or material");
    if (!isRigid(d.model))
      return makeError(ErrorCode::kInvalidInput,
                       "scene '" + s.name + "': a model matrix is not rigid (rotation, translation, uniform scale)");
    if (!isValidPlacement(d.placement))
      return makeError(ErrorCode::kInvalidInput, "scene '" + s.name + "': a placement is not a finite, invertible affine matrix");
    placed = placed || !isIdentity(d.placement);
  }
  if (placed != bool(s.features & kFeaturePlacement))
    return makeError(ErrorCode::kInternal, "scene '" + s.name + "': placement feature bit and draws disagree");
  if (!s.deformers.empty() && s.deformers.size() != s.meshes.size())
    return makeError(ErrorCode::kInternal, "scene '" + s.name + "': deformers and meshes differ in number");
  bool deformed = false;
  for (const Draw& d : s.draws) {
    if (!d.pose) continue;
    deformed = true;
    const Deformer* def = deformerOf(s, d);
    if (!def) return makeError(ErrorCode::kInternal, "scene '" + s.name + "': a draw with a pose has no deformer");
    if (def->skinned() && d.pose->joints.empty())
      return makeError(ErrorCode::kInternal, "scene '" + s.name + "': a skinned draw has no joint matrices");
    if (d.pose->joints.size() != d.pose->jointNormals.size() || d.pose->weights.size() != def->targets.size())
      return makeError(ErrorCode::kInternal, "scene '" + s.name + "': a draw's pose does not fit its deformer");
    if (std::string e = checkDeformer(*def, s.meshes[std::size_t(d.mesh)], def->skinned() ? d.pose->joints.size() : 0); !e.empty())
      return makeError(ErrorCode::kInvalidInput, "scene '" + s.name + "': " + e);
    for (const glm::mat4& j : d.pose->joints)
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(j[c].x + j[c].y + j[c].z + j[c].w))
          return makeError(ErrorCode::kNonFinite, "scene '" + s.name + "': a joint matrix is not finite");
    for (const glm::mat3& k : d.pose->jointNormals)
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(k[c].x + k[c].y + k[c].z))
          return makeError(ErrorCode::kNonFinite, "scene '" + s.name + "': a joint's normal matrix is not finite (a joint scaled to 0)");
    for (float w : d.pose->weights)
      if (!std::isfinite(w)) return makeError(ErrorCode::kNonFinite, "scene '" + s.name + "': a morph weight is not finite");
  }
  if (deformed != bool(s.features & kFeatureDeform))
    return makeError(ErrorCode::kInternal, "scene '" + s.name + "': deformation feature bit and draws disagree");
  for (const Material& m : s.materials) {
    if (!(std::isfinite(m.shininess) && m.shininess >= 1.0f))
      return makeError(ErrorCode::kInvalidInput, "material '" + m.name + "': shininess must be a finite number >= 1");
    const auto bad = [&](const std::shared_ptr<const ImageRGBA8>& img) {
      return !img || img->width < 1 || img->height < 1 || img->data.size() != std::size_t(img->width) * img->height * 4;
    };
    if ((s.features & kFeatureNormalMap) && bad(m.normalMap))
      return makeError(ErrorCode::kInvalidInput, "material '" + m.name + "': normal map missing or malformed");
    if ((s.features & kFeatureBaseTexture) && bad(m.baseColor))
      return makeError(ErrorCode::kInvalidInput, "material '" + m.name + "': base-colour texture missing or malformed");
  }
  if ((s.features & kFeatureCubeNormalize) && (!s.normalizeCube || s.normalizeCube->size() != 6))
    return makeError(ErrorCode::kInvalidInput, "scene '" + s.name + "': normalization cube map missing");
  if (bool(s.features & kFeatureDisplace) != s.displacement.has_value())
    return makeError(ErrorCode::kInternal, "scene '" + s.name + "': displacement feature bit and data disagree");
  if (s.displacement) {
    if (Status st = validateDisplacement(*s.displacement); !st) return st;
    for (const Mesh& m : s.meshes)
      if (m.triangleCount() > kMaxDisplacedTriangles)
        return makeError(ErrorCode::kUsage, "scene '" + s.name + "': a displaced mesh may have at most " +
                                                std::to_string(kMaxDisplacedTriangles) + " triangles");
  }
  return Status::ok();
}

glm::mat4 viewProjection(const Scene& scene, int width, int height) {
  const Camera& cam = scene.camera;
  const glm::mat4 view = glm::lookAt(cam.eye, cam.target, cam.up);
  const glm::mat4 proj = glm::perspective(glm::radians(cam.fovyDegrees), float(width) / float(height), cam.nearPlane, cam.farPlane);
  return proj * view;
}

float matchingBumpStrength(float amount) { return 256.0f * amount; }

std::string drawLabel(const Scene& scene, std::size_t d) {
  const std::string& name = d < scene.draws.size() ? scene.draws[d].name : std::string();
  return "draw " + std::to_string(d) + (name.empty() ? "" : " (" + name + ")");
}

std::uint32_t drawFeatures(const Scene& scene, const Draw& draw) {
  return draw.bump ? scene.features : scene.features & ~std::uint32_t(kFeatureNormalMap | kFeatureBaseTexture);
}

const Deformer* deformerOf(const Scene& scene, const Draw& draw) {
  if (!draw.pose || std::size_t(draw.mesh) >= scene.deformers.size()) return nullptr;
  return scene.deformers[std::size_t(draw.mesh)].get();
}

const Mesh& surfaceMesh(const Scene& scene, const Draw& draw, Mesh& scratch) {
  const Mesh* base = &scene.meshes[std::size_t(draw.mesh)];
  Mesh deformed;
  if (const Deformer* d = deformerOf(scene, draw)) {
    deformed = deformMesh(*base, *d, *draw.pose);
    base = &deformed;
  }
  if (isIdentity(draw.placement)) {
    if (scene.displacement) return scratch = displaceMesh(*base, *scene.displacement);
    if (base == &deformed) return scratch = std::move(deformed);
    return *base;
  }
  Mesh& m = scratch;
  if (!scene.displacement) return m = placeMesh(*base, draw.placement);
  m = placeMesh(displaceMesh(*base, *scene.displacement), draw.placement);
  for (std::size_t c = 0; c + 2 < m.indices.size(); c += 3) {
    const glm::vec3 n = faceNormal(m.positions[m.indices[c]], m.positions[m.indices[c + 1]], m.positions[m.indices[c + 2]]);
    for (std::size_t k = 0; k < 3; ++k) m.normals[m.indices[c + k]] = n;
  }
  return m;
}

Scene surfaceScene(const Scene& scene) {
  Scene s = scene;
  const bool placed = (scene.features & (kFeaturePlacement | kFeatureDeform)) != 0;
  if (!scene.displacement && !placed) return s;
  if (placed) {
    s.meshes.clear();
    s.meshes.reserve(scene.draws.size());
    s.deformers.clear();
    s.bindTangents.clear();
    for (Draw& d : s.draws) {
      Mesh scratch;
      s.meshes.push_back(surfaceMesh(scene, d, scratch));
      d.mesh = int(s.meshes.size()) - 1;
      d.placement = glm::mat4(1.0f);
      d.pose.reset();
    }
  } else {
    for (Mesh& m : s.meshes) m = displaceMesh(m, *scene.displacement);
  }
  s.features &= ~std::uint32_t(kFeatureDisplace | kFeaturePlacement | kFeatureDeform);
  if (scene.displacement) s.torus.reset();  // the analytic frame is the undisplaced torus's
  s.displacement.reset();
  return s;
}

glm::mat4 shadowViewProjection(const Scene& scene) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  float grow = 0.0f;
  for (const Draw& d : scene.draws) {
    const float scale = glm::length(glm::vec3(d.model[0]));
    if (scene.displacement) grow = std::max(grow, std::abs(scene.displacement->amount) * scale);
    Mesh deformed;
    if (const Deformer* def = deformerOf(scene, d)) deformed = deformMesh(scene.meshes[std::size_t(d.mesh)], *def, *d.pose);
    for (const glm::vec3& p : (d.pose ? deformed : scene.meshes[std::size_t(d.mesh)]).positions) {
      const glm::vec3 w(d.model * glm::vec4(placedPosition(p, d.placement), 1.0f));
      lo = glm::min(lo, w), hi = glm::max(hi, w);
    }
  }
  lo -= glm::vec3(grow), hi += glm::vec3(grow);
  const glm::vec3 centre = (lo + hi) * 0.5f;
  const float radius = 0.5f * glm::length(hi - lo) + 1e-6f;
  const glm::vec3 light = scene.lights[0].position;
  const glm::vec3 dir = glm::normalize(centre - light + glm::vec3(0.0f, 0.0f, 1e-9f));
  const glm::vec3 up = std::abs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::mat4 view = glm::lookAt(light, centre, up);
  // The frustum's half-angle and depth range from the eight corners of the bounds in
  // the light's view (x, y against -z): tight for a light outside the scene; a light
  // among the geometry gets at most 85 degrees, and what lies beyond stays lit.
  constexpr float kMaxTan = 11.43f;  // tan(85 degrees)
  float tanHalf = 0.0f, nearest = INFINITY, farthest = 0.0f;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
    const glm::vec3 v(view * glm::vec4(corner, 1.0f));
    const float depth = -v.z;
    farthest = std::max(farthest, depth);
    if (depth <= 1e-4f * radius) {
      tanHalf = kMaxTan;
      continue;
    }
    nearest = std::min(nearest, depth);
    tanHalf = std::max({tanHalf, std::abs(v.x) / depth, std::abs(v.y) / depth});
  }
  tanHalf = std::min(tanHalf * 1.01f + 1e-6f, kMaxTan);
  const float nearPlane = std::max(std::isfinite(nearest) ? 0.99f * nearest : 0.0f, 1e-3f * radius);
  const float farPlane = std::max(1.01f * farthest, 2.0f * nearPlane);
  return glm::perspective(2.0f * std::atan(tanHalf), 1.0f, nearPlane, farPlane) * view;
}

Status pathAvailable(const Scene& scene, Path path) {
  const Method& m = method(path);
  if (scene.displacement && (m.needs & kNeedsUndisplaced))
    return makeError(ErrorCode::kUsage, "path '" + std::string(m.name) + "' is not available on the displaced scene '" + scene.name +
                                            "' (" + std::string(m.notDisplacedWhy) + ")");
  if ((m.needs & kNeedsAnalyticSurface) && !scene.torus)
    return makeError(ErrorCode::kUsage,
                     "path '" + std::string(m.name) + "' needs an analytic frame; scene '" + scene.name + "' has none (only torus)");
  return Status::ok();
}

}  // namespace gsb
