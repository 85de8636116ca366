// The glTF loader as a viewer: the scene's node hierarchy (TRS and matrix composed in
// double, shared meshes as instances, cycles refused), strip and fan primitives, points
// and lines skipped, texCoord sets, KHR_texture_transform, KHR_mesh_quantization and
// extensionsRequired. Every file is built here in memory (gltf_fixtures.h).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <gsbump/io/errors.h>
#include <gsbump/io/gltf_loader.h>
#include "gltf_fixtures.h"

namespace gsb::io {
namespace {
using namespace gsb::fixtures;

Result<LoadedAsset> load(const std::string& json) { return parseGltf("t.gltf", json, false, ""); }

glm::dvec3 placed(const LoadedInstance& inst, glm::dvec3 p) { return glm::dvec3(inst.world * glm::dvec4(p, 1.0)); }

void expectNear(glm::dvec3 got, glm::dvec3 want, double tol = 1e-12) {
  EXPECT_NEAR(got.x, want.x, tol) << "x";
  EXPECT_NEAR(got.y, want.y, tol) << "y";
  EXPECT_NEAR(got.z, want.z, tol) << "z";
}

glm::dvec3 faceNormal(const Mesh& m, std::size_t t) {
  const glm::dvec3 p0(m.positions[m.indices[3 * t]]), p1(m.positions[m.indices[3 * t + 1]]), p2(m.positions[m.indices[3 * t + 2]]);
  return glm::normalize(glm::cross(p1 - p0, p2 - p0));
}

void expectError(const Result<LoadedAsset>& a, BadInput kind, const std::string& needle) {
  ASSERT_FALSE(a.isOk()) << "loaded; expected " << badInputName(kind);
  const std::string& m = a.status().message;
  EXPECT_EQ(m.rfind(std::string("t.gltf: ") + badInputName(kind) + ": ", 0), 0u) << m;
  EXPECT_NE(m.find(needle), std::string::npos) << m;
  EXPECT_EQ(a.status().exitCode(), 2) << m;
}

// One quad mesh drawn by the nodes in `nodes`, with `scenes` (top-level members).
std::string quadScene(const std::string& nodes, const std::string& scenes = "") {
  GltfBuilder g;
  const std::string prim = quadPrimitive(g);
  return g.json("\"meshes\":[{\"name\":\"quad\",\"primitives\":[" + prim + "]}],\"nodes\":[" + nodes + "]" +
                (scenes.empty() ? "" : "," + scenes));
}

// ------------------------------------------------------------ scene graph

TEST(GltfScene, SharedMeshIsOnePartWithThreeInstances) {
  auto a = load(quadScene("{\"name\":\"a\",\"mesh\":0,\"translation\":[10,0,0]},{\"mesh\":0,\"translation\":[0,20,0]},{\"mesh\":0}",
                          "\"scene\":0,\"scenes\":[{\"nodes\":[0,1,2]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->parts.size(), 1u);
  ASSERT_EQ(a->instances.size(), 3u);
  for (const LoadedInstance& i : a->instances) EXPECT_EQ(i.part, 0);
  EXPECT_EQ(a->instances[0].node, "a");
  EXPECT_EQ(a->instances[1].node, "node 1");
  expectNear(placed(a->instances[0], {1, 1, 0}), {11, 1, 0});
  expectNear(placed(a->instances[1], {1, 1, 0}), {1, 21, 0});
  expectNear(placed(a->instances[2], {1, 1, 0}), {1, 1, 0});
  EXPECT_TRUE(a->warnings.empty());
}

TEST(GltfScene, ParentRotationComposesOverChildTrs) {
  // Parent: 90 degrees about +Z, then translated by (10,0,0). Child: scaled by 2, then
  // translated by (1,0,0). world = parent * child, local = T * R * S.
  const double s = std::sqrt(0.5);
  const std::string parent = "{\"name\":\"parent\",\"rotation\":[0,0," + std::to_string(s) + "," + std::to_string(s) +
                             "],\"translation\":[10,0,0],\"children\":[1]}";
  auto a = load(
      quadScene(parent + ",{\"name\":\"child\",\"mesh\":0,\"scale\":[2,2,2],\"translation\":[1,0,0]}", "\"scenes\":[{\"nodes\":[0]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->instances.size(), 1u);
  const LoadedInstance& i = a->instances[0];
  EXPECT_EQ(i.node, "child");
  // (1,0,0): child S -> (2,0,0), T -> (3,0,0); parent R -> (0,3,0), T -> (10,3,0).
  expectNear(placed(i, {1, 0, 0}), {10, 3, 0}, 1e-6);
  // (0,1,0): child -> (1,2,0); parent R -> (-2,1,0), T -> (8,1,0).
  expectNear(placed(i, {0, 1, 0}), {8, 1, 0}, 1e-6);
  EXPECT_NEAR(glm::determinant(glm::dmat3(i.world)), 8.0, 1e-6);
}

TEST(GltfScene, NegativeScaleKeepsItsDeterminant) {
  auto a = load(quadScene("{\"mesh\":0,\"scale\":[-1,1,1]}", "\"scenes\":[{\"nodes\":[0]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->instances.size(), 1u);
  EXPECT_EQ(glm::determinant(glm::dmat3(a->instances[0].world)), -1.0);
  expectNear(placed(a->instances[0], {1, 1, 0}), {-1, 1, 0});
}

TEST(GltfScene, MatrixEqualsTheSameTrs) {
  // T (5,6,7) * R (90 degrees about Z) * S (2,3,4), column-major.
  const double s = std::sqrt(0.5);
  const std::string trs = "{\"mesh\":0,\"translation\":[5,6,7],\"rotation\":[0,0," + std::to_string(s) + "," + std::to_string(s) +
                          "],\"scale\":[2,3,4]}";
  const std::string mat = "{\"mesh\":0,\"matrix\":[0,2,0,0, -3,0,0,0, 0,0,4,0, 5,6,7,1]}";
  auto a = load(quadScene(trs + "," + mat, "\"scenes\":[{\"nodes\":[0,1]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->instances.size(), 2u);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a->instances[0].world[c][r], a->instances[1].world[c][r], 1e-6) << c << "," << r;
  expectNear(placed(a->instances[1], {1, 1, 0}), {2, 8, 7});
}

TEST(GltfScene, NonAffineMatrixIsRefused) {
  expectError(load(quadScene("{\"mesh\":0,\"matrix\":[1,0,0,0.5, 0,1,0,0, 0,0,1,0, 0,0,0,1]}")), BadInput::kSchema, "not affine");
}

// Node 0 (x = 1) in scene 0, node 1 (x = 2) in scene 1, node 2 (x = 3, child of node 3
// at x = 100) in neither; node 3 has no mesh.
std::string twoScenes(const std::string& defaultScene, bool scenes = true) {
  const std::string nodes =
      "{\"name\":\"n0\",\"mesh\":0,\"translation\":[1,0,0]},{\"name\":\"n1\",\"mesh\":0,\"translation\":[2,0,0]},"
      "{\"name\":\"n2\",\"mesh\":0,\"translation\":[3,0,0]},{\"name\":\"n3\",\"translation\":[100,0,0],\"children\":[2]}";
  return quadScene(nodes, scenes ? defaultScene + "\"scenes\":[{\"nodes\":[0]},{\"nodes\":[1,3]}]" : "");
}

TEST(GltfScene, DefaultSceneThenFirstSceneThenRootNodes) {
  auto def = load(twoScenes("\"scene\":1,"));
  ASSERT_TRUE(def.isOk()) << def.status().message;
  ASSERT_EQ(def->instances.size(), 2u);
  EXPECT_EQ(def->instances[0].node, "n1");
  EXPECT_EQ(def->instances[1].node, "n2");
  expectNear(placed(def->instances[1], {0, 0, 0}), {103, 0, 0});

  auto first = load(twoScenes(""));
  ASSERT_TRUE(first.isOk()) << first.status().message;
  ASSERT_EQ(first->instances.size(), 1u);
  EXPECT_EQ(first->instances[0].node, "n0");
  expectNear(placed(first->instances[0], {0, 0, 0}), {1, 0, 0});

  auto roots = load(twoScenes("", false));  // roots: nodes 0, 1, 3 (node 2 is node 3's child)
  ASSERT_TRUE(roots.isOk()) << roots.status().message;
  ASSERT_EQ(roots->parts.size(), 1u);
  ASSERT_EQ(roots->instances.size(), 3u);
  EXPECT_EQ(roots->instances[0].node, "n0");
  EXPECT_EQ(roots->instances[1].node, "n1");
  EXPECT_EQ(roots->instances[2].node, "n2");
  expectNear(placed(roots->instances[2], {0, 0, 0}), {103, 0, 0});

  expectError(load(twoScenes("\"scene\":2,")), BadInput::kBadReference, "scene is 2");
}

TEST(GltfScene, NoNodesDrawsEveryMeshOnceAsIs) {
  GltfBuilder g;
  const std::string p0 = quadPrimitive(g), p1 = quadPrimitive(g);
  auto a = load(g.json("\"meshes\":[{\"primitives\":[" + p0 + "]},{\"primitives\":[" + p1 + "]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->parts.size(), 2u);
  ASSERT_EQ(a->instances.size(), 2u);
  EXPECT_EQ(a->instances[1].part, 1);
  EXPECT_EQ(a->instances[1].world, glm::dmat4(1.0));
}

TEST(GltfScene, MeshNoNodeUsesIsNotLoaded) {
  GltfBuilder g;
  const std::string p0 = quadPrimitive(g);
  // Mesh 1 is broken (a missing accessor) but drawn by no node: it is never read.
  auto a = load(g.json("\"meshes\":[{\"primitives\":[" + p0 +
                       "]},{\"primitives\":[{\"attributes\":{\"POSITION\":99}}]}],"
                       "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts.size(), 1u);
  EXPECT_EQ(a->instances.size(), 1u);
}

TEST(GltfScene, SceneThatDrawsNothingIsEmpty) {
  expectError(load(quadScene("{\"name\":\"empty\"}", "\"scenes\":[{\"nodes\":[0]}]")), BadInput::kEmpty,
              "scene 0 draws no mesh (1 mesh is used by no node");
}

TEST(GltfScene, CyclesAndSharedChildrenAreRefused) {
  expectError(load(quadScene("{\"mesh\":0,\"children\":[1]},{\"children\":[0]}")), BadInput::kSchema, "cycle");
  // A cycle below a proper root.
  expectError(load(quadScene("{\"mesh\":0,\"children\":[1]},{\"children\":[2]},{\"children\":[1]}", "\"scenes\":[{\"nodes\":[0]}]")),
              BadInput::kSchema, "twice");
  expectError(load(quadScene("{\"mesh\":0},{\"children\":[2]},{\"children\":[1]}")), BadInput::kSchema, "cycle through node");
  expectError(load(quadScene("{\"mesh\":0,\"children\":[0]}")), BadInput::kSchema, "itself");
  expectError(load(quadScene("{\"children\":[2]},{\"children\":[2]},{\"mesh\":0}", "\"scenes\":[{\"nodes\":[0,1]}]")), BadInput::kSchema,
              "twice");
  expectError(load(quadScene("{\"children\":[1]},{\"mesh\":0}", "\"scenes\":[{\"nodes\":[0,1]}]")), BadInput::kSchema, "as a root node");
  expectError(load(quadScene("{\"children\":[7]}")), BadInput::kBadReference, "child 7");
  expectError(load(quadScene("{\"mesh\":3}")), BadInput::kBadReference, "mesh 3");
}

// `levels` nodes, each the only child of the one before; the last draws the mesh.
std::string chain(int levels) {
  std::string nodes;
  for (int i = 0; i + 1 < levels; ++i) nodes += "{\"children\":[" + std::to_string(i + 1) + "]},";
  return nodes + "{\"mesh\":0}";
}

TEST(GltfScene, DepthIsLimited) {
  expectError(load(quadScene(chain(1100), "\"scenes\":[{\"nodes\":[0]}]")), BadInput::kSchema, "deeper than 1024");
  auto a = load(quadScene(chain(1000), "\"scenes\":[{\"nodes\":[0]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->instances.size(), 1u);
}

TEST(GltfScene, SingularOrNonFiniteWorldNamesTheNode) {
  expectError(load(quadScene("{\"name\":\"flat\",\"mesh\":0,\"scale\":[1,0,1]}")), BadInput::kSchema,
              "node 0 ('flat'): the world matrix is singular");
  expectError(load(quadScene("{\"translation\":[1e308,0,0],\"children\":[1]},{\"name\":\"far\",\"mesh\":0,\"translation\":[1e308,0,0]}")),
              BadInput::kNonFinite, "node 1 ('far')");
  expectError(load(quadScene("{\"mesh\":0,\"rotation\":[0,0,0,0]}")), BadInput::kSchema, "unit quaternion");
  expectError(load(quadScene("{\"mesh\":0,\"translation\":[1,2]}")), BadInput::kSchema, "translation has 2 numbers");
}

// ------------------------------------------------------------ primitive modes

// Positions (x, y) in the XY plane; one primitive of `mode`, indexed when `indices` is
// not empty; normals +Z, TEXCOORD_0 = xy.
std::string modeFile(const std::vector<float>& xy, int mode, const std::vector<std::uint16_t>& indices) {
  GltfBuilder g;
  std::vector<float> pos, nor, uv;
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
    pos.insert(pos.end(), {xy[i], xy[i + 1], 0});
    nor.insert(nor.end(), {0, 0, 1});
    uv.insert(uv.end(), {xy[i], 1 - xy[i + 1]});
  }
  const int p = g.floats(pos, "VEC3"), n = g.floats(nor, "VEC3"), t = g.floats(uv, "VEC2");
  std::string prim = "{\"attributes\":{\"POSITION\":" + std::to_string(p) + ",\"NORMAL\":" + std::to_string(n) +
                     ",\"TEXCOORD_0\":" + std::to_string(t) + "},\"mode\":" + std::to_string(mode);
  if (!indices.empty()) prim += ",\"indices\":" + std::to_string(g.indices(indices));
  return g.json("\"meshes\":[{\"primitives\":[" + prim + "}]}]");
}

void expectAllFacing(const Mesh& m, glm::dvec3 n) {
  for (std::size_t t = 0; t < m.triangleCount(); ++t) expectNear(faceNormal(m, t), n, 1e-6);
}

TEST(GltfModes, TriangleStripKeepsWindingOnOddTriangles) {
  // 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1), 4 (0,2): (0,1,2) is counter-clockwise; the odd
  // triangle is (2,1,3), and (1,2,3) would face -Z.
  const std::vector<float> xy = {0, 0, 1, 0, 0, 1, 1, 1, 0, 2};
  for (bool indexed : {false, true}) {
    auto a = load(modeFile(xy, 5, indexed ? std::vector<std::uint16_t>{0, 1, 2, 3, 4} : std::vector<std::uint16_t>{}));
    ASSERT_TRUE(a.isOk()) << a.status().message;
    const Mesh& m = a->parts[0].mesh;
    ASSERT_EQ(m.triangleCount(), 3u) << indexed;
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
    expectAllFacing(m, {0, 0, 1});
  }
}

TEST(GltfModes, StitchedStripDropsDegenerateTriangles) {
  // Two 4-vertex strips joined by repeating 3 and 4: 8 triangles, 4 of them degenerate.
  const std::vector<float> xy = {0, 0, 1, 0, 0, 1, 1, 1, 2, 0, 3, 0, 2, 1, 3, 1};
  auto a = load(modeFile(xy, 5, {0, 1, 2, 3, 3, 4, 4, 5, 6, 7}));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  const Mesh& m = a->parts[0].mesh;
  ASSERT_EQ(m.triangleCount(), 4u);
  expectAllFacing(m, {0, 0, 1});
}

TEST(GltfModes, TriangleFan) {
  const std::vector<float> xy = {0, 0, 1, 0, 1, 1, 0, 1, -1, 1};
  for (bool indexed : {false, true}) {
    auto a = load(modeFile(xy, 6, indexed ? std::vector<std::uint16_t>{0, 1, 2, 3, 4} : std::vector<std::uint16_t>{}));
    ASSERT_TRUE(a.isOk()) << a.status().message;
    const Mesh& m = a->parts[0].mesh;
    ASSERT_EQ(m.triangleCount(), 3u);
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    expectAllFacing(m, {0, 0, 1});
  }
}

TEST(GltfModes, PointsAndLinesAreSkippedWithOneWarning) {
  GltfBuilder g;
  const std::string tri = quadPrimitive(g);
  const std::string lines = quadPrimitive(g, true, false, ",\"mode\":1");
  const std::string points = quadPrimitive(g, true, false, ",\"mode\":0");
  auto a = load(g.json("\"meshes\":[{\"primitives\":[" + lines + "," + tri + "," + points + "]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->parts.size(), 1u);
  EXPECT_EQ(a->parts[0].mesh.triangleCount(), 2u);
  ASSERT_EQ(a->warnings.size(), 1u);
  EXPECT_EQ(a->warnings[0].rfind("t.gltf: skipped 2 primitives that are points or lines", 0), 0u) << a->warnings[0];
}

TEST(GltfModes, OnlyLinesIsNotTriangles) {
  GltfBuilder g;
  const std::string lines = quadPrimitive(g, true, false, ",\"mode\":3");
  expectError(load(g.json("\"meshes\":[{\"primitives\":[" + lines + "]}]")), BadInput::kNotTriangles, "LINE_STRIP");
  expectError(load(modeFile({0, 0, 1, 0, 0, 1}, 9, {})), BadInput::kSchema, "mode 9");
}

// ------------------------------------------------------------ KHR_mesh_quantization

std::string quantizedFile(bool listed) {
  GltfBuilder g;
  // POSITION: normalised SHORT, 8-byte stride; TEXCOORD_0: normalised UNSIGNED_SHORT;
  // NORMAL: normalised BYTE, 4-byte stride; TANGENT: normalised BYTE.
  const int pos = g.add<std::int16_t>({0, 0, 0, 32767, 0, 0, -32768, 16384, -32767}, kShort, "VEC3", true, 8);
  const int uv = g.add<std::uint16_t>({0, 65535, 65535, 65535, 32768, 0}, kUnsignedShort, "VEC2", true);
  const int nor = g.add<std::int8_t>({0, 0, 127, 0, 0, 127, 0, -128, 0}, kByte, "VEC3", true, 4);
  const int tan = g.add<std::int8_t>({127, 0, 0, 127, 127, 0, 0, -127, 127, 0, 0, -128}, kByte, "VEC4", true);
  const std::string ext = listed ? "\"extensionsUsed\":[\"KHR_mesh_quantization\"],\"extensionsRequired\":[\"KHR_mesh_quantization\"],"
                                 : "";
  return g.json(ext + "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                ",\"TEXCOORD_0\":" + std::to_string(uv) + ",\"NORMAL\":" + std::to_string(nor) + ",\"TANGENT\":" + std::to_string(tan) +
                "}}]}],\"nodes\":[{\"mesh\":0,\"scale\":[2,2,2],\"translation\":[0,0,1]}]");
}

TEST(GltfQuantization, NormalizedIntegersDecodeAsTheSpecSays) {
  auto a = load(quantizedFile(true));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  const LoadedPart& p = a->parts[0];
  EXPECT_EQ(p.mesh.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(p.mesh.positions[2], glm::vec3(-1, float(16384 / 32767.0), -1));  // -32768 -> max(c / 32767, -1) = -1
  EXPECT_EQ(p.mesh.texcoords[0], glm::vec2(0, 0));                            // glTF (0, 1) -> (u, 1 - v)
  EXPECT_EQ(p.mesh.texcoords[1], glm::vec2(1, 0));
  EXPECT_EQ(p.mesh.texcoords[2], glm::vec2(float(32768 / 65535.0), 1));
  EXPECT_EQ(p.mesh.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(p.mesh.normals[2], glm::vec3(0, -1, 0));  // -128 -> -1
  ASSERT_TRUE(p.tangents);
  EXPECT_EQ((*p.tangents)[0], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ((*p.tangents)[1], glm::vec4(1, 0, 0, -1));
  EXPECT_EQ((*p.tangents)[2], glm::vec4(1, 0, 0, -1));
  // The node's scale and offset place the dequantised mesh.
  ASSERT_EQ(a->instances.size(), 1u);
  expectNear(placed(a->instances[0], glm::dvec3(p.mesh.positions[1])), {2, 0, 1});
}

TEST(GltfQuantization, OnlyWithTheExtensionListed) { expectError(load(quantizedFile(false)), BadInput::kSchema, "KHR_mesh_quantization"); }

TEST(GltfQuantization, UnnormalizedTexcoordsAndPositions) {
  GltfBuilder g;
  const int pos = g.add<std::uint8_t>({0, 0, 0, 10, 0, 0, 0, 10, 0}, kUnsignedByte, "VEC3", false, 4);
  const int uv = g.add<std::uint8_t>({0, 0, 2, 0, 0, 3}, kUnsignedByte, "VEC2", false, 4);
  auto a = load(g.json("\"extensionsUsed\":[\"KHR_mesh_quantization\"],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" +
                       std::to_string(pos) + ",\"TEXCOORD_0\":" + std::to_string(uv) + "}}]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts[0].mesh.positions[1], glm::vec3(10, 0, 0));
  EXPECT_EQ(a->parts[0].mesh.texcoords[1], glm::vec2(2, 1));
  EXPECT_EQ(a->parts[0].mesh.texcoords[2], glm::vec2(0, -2));
  EXPECT_EQ(a->parts[0].normals, NormalSource::kComputedFlat);
}

// ------------------------------------------------------------ texcoord sets and KHR_texture_transform

std::string materialFile(const std::string& material, bool uv0 = true, bool uv1 = true, const std::string& ext = "") {
  GltfBuilder g;
  const std::string prim = quadPrimitive(g, uv0, uv1, ",\"material\":0");
  return g.json(ext + "\"meshes\":[{\"primitives\":[" + prim + "]}],\"materials\":[" + material + "]," + flatNormalImages());
}

TEST(GltfTexcoords, NormalTextureTexCoordPicksTheSet) {
  auto a = load(materialFile("{\"normalTexture\":{\"index\":0,\"texCoord\":1}}"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  const LoadedPart& p = a->parts[0];
  EXPECT_TRUE(p.hasTexcoords);
  EXPECT_EQ(p.mesh.texcoords[2], glm::vec2(0.75f, 0.25f));  // TEXCOORD_1 (0.75, 0.75), v flipped
  EXPECT_TRUE(a->warnings.empty());
}

TEST(GltfTexcoords, BaseColourSetWhenThereIsNoNormalTexture) {
  auto a = load(materialFile("{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0,\"texCoord\":1}}}"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts[0].mesh.texcoords[2], glm::vec2(0.75f, 0.25f));
}

TEST(GltfTexcoords, BaseColourOnAnotherSetWarns) {
  auto a = load(
      materialFile("{\"normalTexture\":{\"index\":0},\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0,\"texCoord\":1}}}"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts[0].mesh.texcoords[2], glm::vec2(1, 1));  // TEXCOORD_0
  ASSERT_EQ(a->warnings.size(), 1u);
  EXPECT_NE(a->warnings[0].find("TEXCOORD_1"), std::string::npos) << a->warnings[0];
}

TEST(GltfTexcoords, MissingSetLoadsWithoutTexcoords) {
  auto a = load(materialFile("{\"normalTexture\":{\"index\":0,\"texCoord\":1}}", true, false));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_FALSE(a->parts[0].hasTexcoords);
  for (const glm::vec2& t : a->parts[0].mesh.texcoords) EXPECT_EQ(t, glm::vec2(0));
  ASSERT_EQ(a->warnings.size(), 1u);
  EXPECT_NE(a->warnings[0].find("(no-texcoords: mesh 0 primitive 0 has no TEXCOORD_1)"), std::string::npos) << a->warnings[0];

  GltfBuilder g;
  const std::string prim = quadPrimitive(g, false, false);
  auto none = load(g.json("\"meshes\":[{\"primitives\":[" + prim + "]}]"));
  ASSERT_TRUE(none.isOk()) << none.status().message;
  EXPECT_FALSE(none->parts[0].hasTexcoords);
  EXPECT_EQ(none->parts[0].mesh.texcoords.size(), 4u);
}

TEST(GltfTexcoords, TextureTransformRotatesAsTheExtensionSays) {
  // offset (0, 1), rotation 90 degrees, scale (2, 1): uv' = T R S uv with R = [c s; -s c].
  const std::string tt = "\"extensions\":{\"KHR_texture_transform\":{\"offset\":[0,1],\"rotation\":1.5707963267948966,\"scale\":[2,1]}}";
  auto a = load(
      materialFile("{\"normalTexture\":{\"index\":0," + tt + "}}", true, false, "\"extensionsUsed\":[\"KHR_texture_transform\"],"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  const Mesh& m = a->parts[0].mesh;
  // Vertex 1: glTF uv (1, 1): S (2, 1), R (1, -2), T (1, -1); gsbump (u, 1 - v) = (1, 2).
  EXPECT_NEAR(m.texcoords[1].x, 1.0, 1e-6);
  EXPECT_NEAR(m.texcoords[1].y, 2.0, 1e-6);
  // Vertex 3: glTF uv (0, 0) -> (0, 1) -> gsbump (0, 0).
  EXPECT_NEAR(m.texcoords[3].x, 0.0, 1e-6);
  EXPECT_NEAR(m.texcoords[3].y, 0.0, 1e-6);
  // Vertex 2: glTF uv (1, 0): S (2, 0), R (0, -2), T (0, -1); gsbump (0, 2).
  EXPECT_NEAR(m.texcoords[2].x, 0.0, 1e-6);
  EXPECT_NEAR(m.texcoords[2].y, 2.0, 1e-6);
  EXPECT_TRUE(a->warnings.empty());
}

TEST(GltfTexcoords, TextureTransformTexCoordOverridesAndBaseColourDiffers) {
  const std::string tt = "\"extensions\":{\"KHR_texture_transform\":{\"texCoord\":1,\"offset\":[0.5,0]}}";
  auto a = load(materialFile("{\"normalTexture\":{\"index\":0," + tt +
                                 "},\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0,\"texCoord\":1}}}",
                             true, true,
                             "\"extensionsUsed\":[\"KHR_texture_transform\"],\"extensionsRequired\":[\"KHR_texture_transform\"],"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts[0].mesh.texcoords[2], glm::vec2(1.25f, 0.25f));  // TEXCOORD_1 (0.75, 0.75) + (0.5, 0), v flipped
  ASSERT_EQ(a->warnings.size(), 1u);
  EXPECT_NE(a->warnings[0].find("KHR_texture_transform"), std::string::npos) << a->warnings[0];
}

// ------------------------------------------------------------ extensionsRequired, normals

TEST(GltfExtensions, RequiredExtensionsGsbumpDoesNotImplementAreNamed) {
  for (const char* ext : {"KHR_draco_mesh_compression", "EXT_meshopt_compression"}) {
    const std::string e = std::string("\"extensionsUsed\":[\"") + ext + "\"],\"extensionsRequired\":[\"" + ext + "\"],";
    expectError(load(materialFile("{}", true, false, e)), BadInput::kUnsupported, std::string("requires extension ") + ext);
  }
  auto ok = load(materialFile(
      "{}", true, false,
      "\"extensionsUsed\":[\"KHR_materials_emissive_strength\"],\"extensionsRequired\":[\"KHR_materials_emissive_strength\"],"));
  EXPECT_TRUE(ok.isOk()) << ok.status().message;
}

TEST(GltfNormals, ZeroNormalsFromTheFileAreRepaired) {
  GltfBuilder g;
  const int pos = g.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int nor = g.floats({0, 0, 0, 0, 0, 1, 0, 0, 1}, "VEC3");
  auto a = load(g.json("\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                       ",\"NORMAL\":" + std::to_string(nor) + "}}]}]"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts[0].repairedNormals, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(a->parts[0].mesh.normals[0], glm::vec3(0, 0, 1));
  bool warned = false;
  for (const std::string& w : a->warnings) warned = warned || w.find("replaced by face normals") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace gsb::io

namespace gsb::io {
namespace {

// A skinned node whose mesh has no JOINTS/WEIGHTS is drawn unskinned, said in one line
// (--strict: unsupported); the morph target is read with the mesh's weight, the
// animation with its sampler, and nothing is applied until the asset is posed.
TEST(GltfMotion, SkinWithoutInfluencesIsSaidAndTheRestIsRead) {
  GltfBuilder g;
  const int dy = g.floats({0, 0.1f, 0, 0, 0.1f, 0, 0, 0.1f, 0, 0, 0.1f, 0}, "VEC3");
  const std::string prim = quadPrimitive(g, true, false, ",\"targets\":[{\"POSITION\":" + std::to_string(dy) + "}]");
  const int times = g.floats({0, 1}, "SCALAR");
  const int turns = g.floats({0, 0, 0, 1, 0, 0, 0.7071f, 0.7071f}, "VEC4");
  const std::string members =
      "\"meshes\":[{\"name\":\"Tube\",\"primitives\":[" + prim +
      "],\"weights\":[0.5]}],"
      "\"nodes\":[{\"mesh\":0,\"skin\":0},{\"name\":\"root\",\"children\":[2]},{\"name\":\"tip\"}],"
      "\"skins\":[{\"name\":\"Armature\",\"joints\":[1,2]}],\"scenes\":[{\"nodes\":[0,1]}],\"scene\":0,"
      "\"animations\":[{\"name\":\"Bend\",\"channels\":[{\"sampler\":0,\"target\":{\"node\":2,\"path\":\"rotation\"}}],"
      "\"samplers\":[{\"input\":" +
      std::to_string(times) + ",\"output\":" + std::to_string(turns) + "}]}]";
  auto a = load(g.json(members));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->warnings.size(), 1u);
  EXPECT_EQ(a->warnings[0],
            "t.gltf: 1 part is drawn by a skinned node but has no JOINTS/WEIGHTS (unsupported: part 0 'Tube' (drawn by node 0)); drawn "
            "unskinned");
  const Status strict = io::warningAsError(a->file, a->warnings[0]);
  EXPECT_NE(strict.message.find("unsupported"), std::string::npos) << strict.message;
  EXPECT_EQ(strict.code, ErrorCode::kInvalidInput);
  ASSERT_EQ(a->parts.size(), 1u);
  EXPECT_EQ(a->parts[0].mesh.positions[2], glm::vec3(1, 1, 0));  // as stored until posed
  ASSERT_EQ(a->parts[0].deformer.targets.size(), 1u);
  EXPECT_EQ(a->parts[0].morphWeights, std::vector<float>{0.5f});
  ASSERT_EQ(a->animations.size(), 1u);
  EXPECT_EQ(a->animations[0].name, "Bend");
  EXPECT_EQ(a->animations[0].end, 1.0);
  ASSERT_EQ(a->skins.size(), 1u);
  EXPECT_EQ(a->skins[0].joints, (std::vector<int>{1, 2}));
}

}  // namespace
}  // namespace gsb::io
