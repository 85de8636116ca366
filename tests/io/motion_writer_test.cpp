// The glTF writer's motion layout (io/gltf_writer.h): an asset with a node tree, a skin,
// morph targets and animations written as .gltf and as GLB and parsed back, every field
// equal. Every number is chosen to be exact in float32 (dyadic fractions) and every
// normal a fixed point of the loader's normalisation, so "equal" means bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/gltf_writer.h>
#include <gsbump/io/image_decode.h>
#include <gsbump/io/pose.h>
#include "fixtures.h"

namespace gsb::io {
namespace {

// n normalised the way repairNormals does (in double, rounded once), until it is stable.
glm::vec3 stableNormal(glm::vec3 n) {
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 next(glm::dvec3(n) / glm::length(glm::dvec3(n)));
    if (next == n) break;
    n = next;
  }
  return n;
}

// A quad in the XY plane around `at`: 4 vertices, 2 triangles, texcoords on the unit
// square, normals tilted by `tilt` (stable), tangents +X.
LoadedPart quad(const std::string& name, glm::vec3 at, glm::vec3 tilt, int material) {
  LoadedPart p;
  p.name = name;
  p.material = material;
  p.mesh.positions = {at + glm::vec3(-0.5f, -0.5f, 0), at + glm::vec3(0.5f, -0.5f, 0), at + glm::vec3(0.5f, 0.5f, 0),
                      at + glm::vec3(-0.5f, 0.5f, 0)};
  p.mesh.texcoords = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 0.75f}};
  for (int v = 0; v < 4; ++v) p.mesh.normals.push_back(stableNormal(glm::vec3(0, 0, 1) + tilt * float(v)));
  p.mesh.indices = {0, 1, 2, 0, 2, 3};
  p.tangents = std::vector<glm::vec4>{{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, -1}, {0, 1, 0, 1}};
  return p;
}

LoadedTexture pngTexture(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  auto t = decodeImage("t", "image", fixtures::png(w, h, r, g, b));
  EXPECT_TRUE(t.isOk());
  return t.value();
}

AnimationSampler sampler(Interpolation i, std::vector<double> times, std::vector<double> values, int width) {
  AnimationSampler s;
  s.interpolation = i;
  s.times = std::move(times);
  s.values = std::move(values);
  s.width = width;
  return s;
}

// Nodes 0 'hips' (TRS) > 1 'spine' (TRS) > 2 'hand' (matrix) > 6.. 262 'bone k' (257
// leaves, so the skin has 260 joints and part 1's JOINTS need UNSIGNED_SHORT); root 3
// 'body' draws parts 0 and 1 ('body#0', 'body#1': one mesh of two primitives) with skin
// 0; root 4 'face' (translation, node weights) and its child 5 'face copy' draw part 2,
// which has two morph targets. Animation 'Walk' has a sampler of each interpolation on
// each path; 'Blink' animates the copy's weights.
LoadedAsset motionAsset() {
  LoadedAsset a;
  a.file = "motion";
  a.format = "gltf";
  LoadedMaterial m0;
  m0.name = "skin";
  m0.normalMap = pngTexture(4, 2, 128, 128, 255);
  m0.normalScale = 0.75f;
  m0.baseColor = pngTexture(2, 2, 200, 100, 50);
  m0.baseColorFactor = {0.5f, 0.25f, 1.0f, 1.0f};
  LoadedMaterial m1;
  m1.name = "face";
  m1.normalMap = pngTexture(2, 4, 120, 130, 250);
  a.materials = {m0, m1};

  LoadedPart body0 = quad("body#0", {0, 0, 0}, {0.25f, 0, 0}, 0);
  InfluenceSet s0, s1;
  for (std::uint32_t v = 0; v < 4; ++v) {
    s0.joints.push_back({0, 1 + v % 2, 2, 3});
    s0.weights.push_back({0.5f, 0.25f, 0.0f, 0.0f});
    s1.joints.push_back({255, 4, 0, 0});
    s1.weights.push_back({0.125f, 0.125f, 0.0f, 0.0f});
  }
  body0.deformer.influences = {s0, s1};
  LoadedPart body1 = quad("body#1", {2, 0, 0}, {0, 0.5f, 0}, 0);
  InfluenceSet s2;
  for (std::uint32_t v = 0; v < 4; ++v) {
    s2.joints.push_back({259, 0, 1, 2});
    s2.weights.push_back({0.75f, 0.25f, 0.0f, 0.0f});
  }
  body1.deformer.influences = {s2};
  body1.tangents.reset();
  LoadedPart face = quad("face", {0, 2, 0}, {0, 0, -0.125f}, 1);
  MorphTarget t0, t1;
  for (int v = 0; v < 4; ++v) {
    t0.positions.push_back({0.0f, 0.0f, 0.25f * float(v)});
    t0.normals.push_back({0.125f, -0.0625f, 0.0f});
    t0.tangents.push_back({0.0f, 0.0f, -0.5f});
    t1.positions.push_back({-0.5f * float(v), 0.0f, 0.0f});
  }
  face.deformer.targets = {t0, t1};
  face.morphWeights = {0.5f, 0.0f};
  a.parts = {body0, body1, face};

  a.nodes.resize(263);
  a.nodes[0].name = "hips";
  a.nodes[0].translation = {0.5, -1.25, 2};
  a.nodes[0].rotation = glm::dquat(0.5, 0.5, 0.5, 0.5);
  a.nodes[0].scale = {1, 2, 0.5};
  a.nodes[1].name = "spine";
  a.nodes[1].parent = 0;
  a.nodes[1].translation = {0, 1, 0};
  a.nodes[1].rotation = glm::dquat(0.0, 1.0, 0.0, 0.0);
  a.nodes[2].name = "hand";
  a.nodes[2].parent = 1;
  glm::dmat4 hand(1.0);
  hand[0][0] = 2, hand[1][1] = 0.5, hand[3] = glm::dvec4(0.25, 0.125, -1, 1);
  a.nodes[2].matrix = hand;
  a.nodes[3].name = "body";
  a.nodes[3].skin = 0;
  a.nodes[4].name = "face";
  a.nodes[4].translation = {0.1, 0.2, 0.3};  // doubles: written with 17 digits
  a.nodes[4].weights = {0.25, 0.1};
  a.nodes[5].name = "face copy";
  a.nodes[5].parent = 4;
  a.nodes[5].rotation = glm::dquat(0.5, -0.5, 0.5, -0.5);
  LoadedSkin skin;
  skin.name = "rig";
  skin.joints = {0, 1, 2};
  skin.inverseBind = {glm::dmat4(1.0), glm::dmat4(1.0), glm::dmat4(1.0)};
  skin.inverseBind[1][3] = glm::dvec4(0, -1, 0, 1);
  skin.inverseBind[2][0][0] = 0.5;
  for (int k = 0; k < 257; ++k) {
    LoadedNode& bone = a.nodes[std::size_t(6 + k)];
    bone.name = "bone " + std::to_string(k);
    bone.parent = 2;
    bone.translation = {0, 0.0625 * k, 0};
    skin.joints.push_back(6 + k);
    glm::dmat4 ib(1.0);
    ib[3] = glm::dvec4(0, -0.0625 * k, 0, 1);
    skin.inverseBind.push_back(ib);
  }
  a.skins = {skin};

  // Depth first from the roots 0, 3, 4, as the loader places them.
  a.instances = {{0, glm::dmat4(1.0), "body", 3},
                 {1, glm::dmat4(1.0), "body", 3},
                 {2, glm::dmat4(1.0), "face", 4},
                 {2, glm::dmat4(1.0), "face copy", 5}};
  const std::vector<glm::dmat4> worlds = nodeWorlds(a, {});
  for (LoadedInstance& in : a.instances) in.world = worlds[std::size_t(in.nodeIndex)];

  LoadedAnimation walk;
  walk.name = "Walk";
  walk.samplers.push_back(sampler(Interpolation::kStep, {0, 0.5, 1}, {0, 0, 0, 0.25, 0, 0, 0.5, 0.5, 0}, 3));
  walk.samplers.push_back(sampler(Interpolation::kLinear, {0, 1}, {0, 0, 0, 1, 0, 0, 1, 0}, 4));
  walk.samplers.push_back(
      sampler(Interpolation::kCubicSpline, {0.25, 1.5}, {0, 0, 0, 1, 1, 1, 0.5, 0.5, 0.5, -1, 0, 0, 2, 2, 2, 0, 0, 0}, 3));
  walk.samplers.push_back(sampler(Interpolation::kLinear, {0, 0.5, 1}, {0, 0, 1, 0.5, 0, 0}, 2));
  walk.samplers.push_back(sampler(Interpolation::kCubicSpline, {0, 1},
                                  {0, 0, 0.125, 0, 0.5, 0.5, 0.5, 0.5, 0, 0, -0.125, 0, 0, 0, 0.25, 0, 0, 0, 1, 0, 0.25, 0, 0, 0}, 4));
  walk.channels = {{1, ChannelPath::kTranslation, 0},
                   {1, ChannelPath::kRotation, 1},
                   {1, ChannelPath::kScale, 2},
                   {4, ChannelPath::kWeights, 3},
                   {0, ChannelPath::kRotation, 4}};
  walk.start = 0, walk.end = 1.5;
  LoadedAnimation blink;
  blink.name = "Blink";
  blink.samplers.push_back(sampler(Interpolation::kStep, {0.125, 0.375}, {1, 0, 0, 1}, 2));
  blink.channels = {{5, ChannelPath::kWeights, 0}};
  blink.start = 0.125, blink.end = 0.375;
  a.animations = {walk, blink};
  return a;
}

void expectSameTexture(const std::optional<LoadedTexture>& want, const std::optional<LoadedTexture>& got, const std::string& what) {
  ASSERT_EQ(want.has_value(), got.has_value()) << what;
  if (!want) return;
  EXPECT_EQ(want->encoded, got->encoded) << what;
  EXPECT_EQ(want->mime, got->mime) << what;
  EXPECT_EQ(want->image->width, got->image->width) << what;
  EXPECT_EQ(want->image->height, got->image->height) << what;
  EXPECT_EQ(want->image->data, got->image->data) << what;
}

void expectSameAsset(const LoadedAsset& want, const LoadedAsset& got) {
  EXPECT_TRUE(got.warnings.empty()) << got.warnings.front();
  ASSERT_EQ(want.parts.size(), got.parts.size());
  for (std::size_t i = 0; i < want.parts.size(); ++i) {
    SCOPED_TRACE("part " + std::to_string(i));
    const LoadedPart &w = want.parts[i], &g = got.parts[i];
    EXPECT_EQ(w.name, g.name);
    EXPECT_EQ(w.mesh.positions, g.mesh.positions);
    EXPECT_EQ(w.mesh.normals, g.mesh.normals);
    EXPECT_EQ(w.mesh.texcoords, g.mesh.texcoords);
    EXPECT_EQ(w.mesh.indices, g.mesh.indices);
    EXPECT_EQ(w.material, g.material);
    EXPECT_EQ(w.normals, g.normals);
    EXPECT_EQ(w.tangents, g.tangents);
    EXPECT_EQ(w.hasTexcoords, g.hasTexcoords);
    EXPECT_EQ(w.repairedNormals, g.repairedNormals);
    ASSERT_EQ(w.deformer.influences.size(), g.deformer.influences.size());
    for (std::size_t s = 0; s < w.deformer.influences.size(); ++s) {
      EXPECT_EQ(w.deformer.influences[s].joints, g.deformer.influences[s].joints) << "set " << s;
      EXPECT_EQ(w.deformer.influences[s].weights, g.deformer.influences[s].weights) << "set " << s;
    }
    ASSERT_EQ(w.deformer.targets.size(), g.deformer.targets.size());
    for (std::size_t k = 0; k < w.deformer.targets.size(); ++k) {
      EXPECT_EQ(w.deformer.targets[k].positions, g.deformer.targets[k].positions) << "target " << k;
      EXPECT_EQ(w.deformer.targets[k].normals, g.deformer.targets[k].normals) << "target " << k;
      EXPECT_EQ(w.deformer.targets[k].tangents, g.deformer.targets[k].tangents) << "target " << k;
    }
    EXPECT_EQ(w.morphWeights, g.morphWeights);
  }
  ASSERT_EQ(want.materials.size(), got.materials.size());
  for (std::size_t i = 0; i < want.materials.size(); ++i) {
    const LoadedMaterial &w = want.materials[i], &g = got.materials[i];
    EXPECT_EQ(w.name, g.name);
    EXPECT_EQ(w.normalScale, g.normalScale);
    EXPECT_EQ(w.baseColorFactor, g.baseColorFactor);
    expectSameTexture(w.normalMap, g.normalMap, w.name + " normal map");
    expectSameTexture(w.baseColor, g.baseColor, w.name + " base colour");
  }
  ASSERT_EQ(want.instances.size(), got.instances.size());
  for (std::size_t i = 0; i < want.instances.size(); ++i) {
    const LoadedInstance &w = want.instances[i], &g = got.instances[i];
    EXPECT_EQ(w.part, g.part) << "instance " << i;
    EXPECT_EQ(w.world, g.world) << "instance " << i;
    EXPECT_EQ(w.node, g.node) << "instance " << i;
    EXPECT_EQ(w.nodeIndex, g.nodeIndex) << "instance " << i;
  }
  ASSERT_EQ(want.nodes.size(), got.nodes.size());
  for (std::size_t i = 0; i < want.nodes.size(); ++i) {
    const LoadedNode &w = want.nodes[i], &g = got.nodes[i];
    EXPECT_EQ(w.name, g.name) << "node " << i;
    EXPECT_EQ(w.parent, g.parent) << "node " << i;
    EXPECT_EQ(w.matrix, g.matrix) << "node " << i;
    EXPECT_EQ(w.translation, g.translation) << "node " << i;
    EXPECT_EQ(w.rotation, g.rotation) << "node " << i;
    EXPECT_EQ(w.scale, g.scale) << "node " << i;
    EXPECT_EQ(w.weights, g.weights) << "node " << i;
    EXPECT_EQ(w.skin, g.skin) << "node " << i;
  }
  ASSERT_EQ(want.skins.size(), got.skins.size());
  for (std::size_t i = 0; i < want.skins.size(); ++i) {
    EXPECT_EQ(want.skins[i].name, got.skins[i].name);
    EXPECT_EQ(want.skins[i].joints, got.skins[i].joints);
    EXPECT_EQ(want.skins[i].inverseBind, got.skins[i].inverseBind);
  }
  ASSERT_EQ(want.animations.size(), got.animations.size());
  for (std::size_t i = 0; i < want.animations.size(); ++i) {
    const LoadedAnimation &w = want.animations[i], &g = got.animations[i];
    EXPECT_EQ(w.name, g.name);
    ASSERT_EQ(w.samplers.size(), g.samplers.size());
    for (std::size_t s = 0; s < w.samplers.size(); ++s) {
      EXPECT_EQ(w.samplers[s].interpolation, g.samplers[s].interpolation) << w.name << " sampler " << s;
      EXPECT_EQ(w.samplers[s].times, g.samplers[s].times) << w.name << " sampler " << s;
      EXPECT_EQ(w.samplers[s].values, g.samplers[s].values) << w.name << " sampler " << s;
      EXPECT_EQ(w.samplers[s].width, g.samplers[s].width) << w.name << " sampler " << s;
    }
    ASSERT_EQ(w.channels.size(), g.channels.size());
    for (std::size_t c = 0; c < w.channels.size(); ++c) {
      EXPECT_EQ(w.channels[c].node, g.channels[c].node) << w.name << " channel " << c;
      EXPECT_EQ(w.channels[c].path, g.channels[c].path) << w.name << " channel " << c;
      EXPECT_EQ(w.channels[c].sampler, g.channels[c].sampler) << w.name << " channel " << c;
    }
    EXPECT_EQ(w.start, g.start);
    EXPECT_EQ(w.end, g.end);
  }
}

TEST(IoMotionWriter, GltfTextRoundTrips) {
  const LoadedAsset a = motionAsset();
  const std::string text = gltfText(a);
  // Joint sets narrowed as far as they go; defaults and all-zero weights left out.
  EXPECT_NE(text.find("\"componentType\":5121,\"count\":4,\"type\":\"VEC4\""), std::string::npos);
  EXPECT_NE(text.find("\"componentType\":5123,\"count\":4,\"type\":\"VEC4\""), std::string::npos);
  EXPECT_NE(text.find("\"weights\":[0.5,0]"), std::string::npos);
  EXPECT_NE(text.find("\"interpolation\":\"CUBICSPLINE\""), std::string::npos);
  auto back = parseGltf("motion.gltf", text, false, "");
  ASSERT_TRUE(back.isOk()) << back.status().message;
  expectSameAsset(a, back.value());
  // Written again, the same bytes.
  EXPECT_EQ(gltfText(back.value()), text);
}

TEST(IoMotionWriter, GlbRoundTrips) {
  const LoadedAsset a = motionAsset();
  auto glb = glbBytes(a);
  ASSERT_TRUE(glb.isOk()) << glb.status().message;
  auto back = parseGltf("motion.glb", glb.value(), true, "");
  ASSERT_TRUE(back.isOk()) << back.status().message;
  expectSameAsset(a, back.value());
  EXPECT_EQ(back->format, "glb");
}

TEST(IoMotionWriter, PoseOfTheCopyEqualsThePoseOfTheOriginal) {
  const LoadedAsset a = motionAsset();
  auto back = parseGltf("motion.gltf", gltfText(a), false, "");
  ASSERT_TRUE(back.isOk()) << back.status().message;
  for (double t : {0.0, 0.3, 0.75, 1.2}) {
    const PoseRequest r{0, t};
    EXPECT_EQ(nodeWorlds(a, r), nodeWorlds(back.value(), r)) << t;
    auto want = poseAsset(a, r), got = poseAsset(back.value(), r);
    ASSERT_TRUE(want.isOk() && got.isOk());
    ASSERT_EQ(want->parts.size(), got->parts.size());
    for (std::size_t i = 0; i < want->parts.size(); ++i) {
      EXPECT_EQ(want->parts[i].mesh.positions, got->parts[i].mesh.positions) << t << " part " << i;
      EXPECT_EQ(want->parts[i].mesh.normals, got->parts[i].mesh.normals) << t << " part " << i;
      EXPECT_EQ(want->parts[i].tangents, got->parts[i].tangents) << t << " part " << i;
    }
  }
}

// An instance that names no node gets a root node of its own, with its world matrix; a
// part nothing draws is left out.
TEST(IoMotionWriter, InstanceWithoutNodeGetsARootNode) {
  LoadedAsset a;
  a.parts = {quad("drawn", {0, 0, 0}, {0, 0, 0}, -1), quad("placed", {1, 0, 0}, {0, 0, 0}, -1), quad("unused", {2, 0, 0}, {0, 0, 0}, -1)};
  a.nodes.resize(1);
  a.nodes[0].name = "n";
  a.nodes[0].scale = {2, 2, 2};
  glm::dmat4 world(1.0);
  world[3] = glm::dvec4(0.5, 0.25, 0, 1);
  a.instances = {{0, glm::dmat4(1.0), "n", 0}, {1, world, "", -1}};
  auto back = parseGltf("m.gltf", gltfText(a), false, "");
  ASSERT_TRUE(back.isOk()) << back.status().message;
  ASSERT_EQ(back->parts.size(), 2u);
  EXPECT_EQ(back->parts[1].name, "placed");
  ASSERT_EQ(back->nodes.size(), 2u);
  EXPECT_EQ(back->nodes[1].name, "placed");
  EXPECT_EQ(back->nodes[1].matrix, world);
  ASSERT_EQ(back->instances.size(), 2u);
  EXPECT_EQ(back->instances[0].world, glm::dmat4(glm::dmat3(2.0)));
  EXPECT_EQ(back->instances[1].world, world);
  EXPECT_EQ(back->instances[1].nodeIndex, 1);
}

// Without nodes the layout is the static one: skins and morph targets of the parts are
// not written, byte for byte what the same parts without them give.
TEST(IoMotionWriter, NodelessAssetIgnoresDeformers) {
  LoadedAsset a = motionAsset();
  a.nodes.clear(), a.skins.clear(), a.animations.clear(), a.instances.clear();
  LoadedAsset plain = a;
  for (LoadedPart& p : plain.parts) p.deformer = {}, p.morphWeights.clear(), p.tangents.reset();
  EXPECT_EQ(gltfText(a), gltfText(plain));
  EXPECT_EQ(glbBytes(a).value(), glbBytes(plain).value());
  EXPECT_EQ(gltfText(a).find("\"skins\""), std::string::npos);
  EXPECT_EQ(gltfText(a).find("\"targets\""), std::string::npos);
}

}  // namespace
}  // namespace gsb::io
