// Posing a loaded glTF (io/pose.h): the animation sampled, the joints composed down the
// node tree, the skin applied with the skinned node's own transform ignored, morph
// weights from the animation, the node or the mesh; checked against positions worked
// out by hand for a quad skinned to two joints.
#include <gtest/gtest.h>

#include <cmath>

#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/pose.h>
#include "gltf_fixtures.h"

namespace gsb::io {
namespace {
using namespace gsb::fixtures;

Result<LoadedAsset> load(const std::string& json) { return parseGltf("s.gltf", json, false, ""); }

void expectNear(glm::vec3 got, glm::dvec3 want, double tol = 1e-6) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[c], want[c], tol) << "component " << c << " of (" << got.x << ", " << got.y << ", " << got.z << ")";
}

LoadedAsset bendingQuad(const std::string& interpolation = "LINEAR", const std::string& skinnedNode = "") {
  GltfBuilder g;
  const std::string anim = tipRotation(g, {0, 1, 2}, {0, 90, 90}, interpolation);
  std::string m = skinnedQuadMembers(g, {}, {}, anim);
  if (!skinnedNode.empty()) m = replaceOnce(m, "{\"name\":\"Skinned\",\"mesh\":0,\"skin\":0}", skinnedNode);
  auto a = load(g.json(m));
  EXPECT_TRUE(a.isOk()) << a.status().message;
  return a.value();
}

TEST(Pose, RestPoseIsTheBindPose) {
  const LoadedAsset a = bendingQuad();
  ASSERT_TRUE(a.warnings.empty()) << a.warnings[0];
  auto posed = poseAsset(a, {});
  ASSERT_TRUE(posed.isOk()) << posed.status().message;
  ASSERT_EQ(posed->parts.size(), 1u);
  EXPECT_EQ(posed->parts[0].mesh.positions, a.parts[0].mesh.positions);
  EXPECT_TRUE(posed->nodes.empty() && posed->skins.empty() && posed->animations.empty());
  EXPECT_TRUE(posed->parts[0].deformer.influences.empty());
  EXPECT_EQ(posed->instances[0].world, glm::dmat4(1.0));
}

TEST(Pose, TheTipJointTurnsTheTopCornersAboutItself) {
  const LoadedAsset a = bendingQuad();
  for (double t : {0.5, 1.0, 5.0}) {  // 45 degrees, 90, and clamped to the last key
    auto posed = poseAsset(a, {0, t});
    ASSERT_TRUE(posed.isOk()) << posed.status().message;
    const double deg = std::min(t, 1.0) * 90.0, r = deg * 3.14159265358979323846 / 180.0;
    const Mesh& m = posed->parts[0].mesh;
    expectNear(m.positions[0], {0, 0, 0});
    expectNear(m.positions[1], {1, 0, 0});
    // (1, 1, 0) is (1, 0, 0) from the tip at (0, 1, 0): turned by deg about +Z.
    expectNear(m.positions[2], {std::cos(r), 1 + std::sin(r), 0});
    expectNear(m.positions[3], {0, 1, 0});
    // The normal of a corner on the tip joint turns with it (a rotation: it stays +Z).
    expectNear(m.normals[2], {0, 0, 1});
  }
}

TEST(Pose, StepHoldsTheFirstKeyUntilTheSecond) {
  const LoadedAsset a = bendingQuad("STEP");
  auto posed = poseAsset(a, {0, 0.99});
  ASSERT_TRUE(posed.isOk());
  expectNear(posed->parts[0].mesh.positions[2], {1, 1, 0});
  posed = poseAsset(a, {0, 1.0});
  expectNear(posed->parts[0].mesh.positions[2], {0, 2, 0});
}

TEST(Pose, TheSkinnedNodesOwnTransformIsIgnored) {
  const LoadedAsset a = bendingQuad("LINEAR", "{\"name\":\"Skinned\",\"mesh\":0,\"skin\":0,\"translation\":[5,0,0],\"scale\":[3,3,3]}");
  auto posed = poseAsset(a, {0, 1.0});
  ASSERT_TRUE(posed.isOk());
  expectNear(posed->parts[0].mesh.positions[2], {0, 2, 0});
  EXPECT_EQ(posed->instances[0].world, glm::dmat4(1.0));
}

TEST(Pose, TheSkeletonsParentMovesTheSkin) {
  GltfBuilder g;
  const std::string anim = tipRotation(g, {0, 1}, {0, 90});
  std::string m = skinnedQuadMembers(g, {}, {}, anim);
  // A new root above joint 1 (node 3), translating the whole skeleton by (0, 0, 2).
  m = replaceOnce(m, "{\"name\":\"tip\",\"translation\":[0,1,0]}]",
                  "{\"name\":\"tip\",\"translation\":[0,1,0]},{\"name\":\"rig\",\"translation\":[0,0,2],\"children\":[1]}]");
  m = replaceOnce(m, "\"scenes\":[{\"nodes\":[0,1]}]", "\"scenes\":[{\"nodes\":[0,3]}]");
  auto a = load(g.json(m));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  auto posed = poseAsset(a.value(), {0, 1.0});
  ASSERT_TRUE(posed.isOk());
  expectNear(posed->parts[0].mesh.positions[0], {0, 0, 2});
  expectNear(posed->parts[0].mesh.positions[2], {0, 2, 2});
}

TEST(Pose, MorphWeightsComeFromTheAnimationThenTheNodeThenTheMesh) {
  GltfBuilder g;
  const int dz = g.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const std::string prim = quadPrimitive(g, true, false, ",\"targets\":[{\"POSITION\":" + std::to_string(dz) + "}]");
  const int in = g.floats({0, 1}, "SCALAR"), out = g.floats({0, 1}, "SCALAR");
  const std::string members = "\"meshes\":[{\"primitives\":[" + prim +
                              "],\"weights\":[0.25]}],\"nodes\":[{\"mesh\":0%s}],\"scenes\":[{\"nodes\":[0]}],"
                              "\"animations\":[{\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"weights\"}}],"
                              "\"samplers\":[{\"input\":" +
                              std::to_string(in) + ",\"output\":" + std::to_string(out) + "}]}]";
  const auto z = [&](const std::string& node, PoseRequest r) {
    auto a = load(g.json(replaceOnce(members, "%s", node)));
    EXPECT_TRUE(a.isOk()) << a.status().message;
    auto p = poseAsset(a.value(), r);
    EXPECT_TRUE(p.isOk());
    return p->parts[0].mesh.positions[2].z;
  };
  EXPECT_EQ(z("", {}), 0.25f);                           // the mesh's weight
  EXPECT_EQ(z(",\"weights\":[0.5]", {}), 0.5f);          // the node's overrides it
  EXPECT_EQ(z(",\"weights\":[0.5]", {0, 0.75}), 0.75f);  // the animation's overrides both
}

// Morph targets as exporters write them (Blender's shape keys): sparse accessors without a
// buffer view, zeros but for the vertices a key moves; and a sparse POSITION over a view.
TEST(Pose, SparseMorphTargetsAndSparseAttributesAreRead) {
  GltfBuilder g;
  const int idx = g.add(std::vector<std::uint16_t>{2, 3}, 5123, "SCALAR");
  const int val = g.floats({0, 0, 1, 0, 0, 2}, "VEC3");  // +1 and +2 in z for vertices 2 and 3
  const std::string prim = quadPrimitive(g, true, false, ",\"targets\":[{\"POSITION\":%T}]");
  std::string members = "\"meshes\":[{\"primitives\":[" + prim +
                        "],\"weights\":[0.5]}],\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]";
  std::string json = g.json(members);
  // The target: accessor N+1, appended, with no buffer view.
  const std::string sparse = "{\"componentType\":5126,\"count\":4,\"type\":\"VEC3\",\"sparse\":{\"count\":2,\"indices\":{\"bufferView\":" +
                             std::to_string(idx) + ",\"componentType\":5123},\"values\":{\"bufferView\":" + std::to_string(val) + "}}}";
  const std::size_t end = json.rfind("]}");
  const int target = int(g.accessors.size());
  json = json.substr(0, end) + "," + sparse + json.substr(end);
  json = replaceOnce(json, "%T", std::to_string(target));
  auto a = load(json);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->parts[0].deformer.targets.size(), 1u);
  EXPECT_EQ(a->parts[0].deformer.targets[0].positions, (std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {0, 0, 1}, {0, 0, 2}}));
  auto posed = poseAsset(a.value(), {});
  ASSERT_TRUE(posed.isOk());
  EXPECT_EQ(posed->parts[0].mesh.positions[3], glm::vec3(0, 1, 1));  // (0, 1, 0) + 0.5 * (0, 0, 2)
  // A sparse POSITION over its buffer view: the view's elements, two replaced.
  const std::string over = "\"type\":\"VEC3\",\"sparse\":{\"count\":2,\"indices\":{\"bufferView\":" + std::to_string(idx) +
                           ",\"componentType\":5123},\"values\":{\"bufferView\":" + std::to_string(val) + "}}";
  const std::string position = g.accessors[2];  // quadPrimitive's POSITION (after idx and val)
  auto b = load(replaceOnce(json, position, replaceOnce(position, "\"type\":\"VEC3\"", over)));
  ASSERT_TRUE(b.isOk()) << b.status().message;
  EXPECT_EQ(b->parts[0].mesh.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 2}}));
}

TEST(Pose, OptionsNameTheAnimationAndRefuseWhatIsNotThere) {
  const LoadedAsset a = bendingQuad();
  std::vector<std::string> notes;
  auto rest = posedForOptions(a, "", std::nullopt, notes);
  ASSERT_TRUE(rest.isOk());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "s.gltf: drawn at the rest pose; --time SECONDS plays animation 'Bend' at 0 s (keys 0 .. 2 s)");
  notes.clear();
  auto posed = posedForOptions(a, "Bend", 0.5, notes);
  ASSERT_TRUE(posed.isOk());
  EXPECT_EQ(notes[0], "s.gltf: drawn at animation 'Bend' at 0.5 s (keys 0 .. 2 s)");
  EXPECT_TRUE(posedForOptions(a, "0", 0.5, notes).isOk());
  auto missing = posedForOptions(a, "Walk", 0.5, notes);
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.status().message, "--animation Walk: s.gltf has no such animation (it has 0 'Bend')");
  EXPECT_EQ(missing.status().code, ErrorCode::kUsage);
  auto nan = posedForOptions(a, "", NAN, notes);
  ASSERT_FALSE(nan.isOk());
  EXPECT_EQ(nan.status().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace gsb::io
