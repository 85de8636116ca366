// The motion fixtures (motion_fixtures.h): each file make_motion_fixtures writes loads
// back through loadMesh with no warnings and the expected counts and data; the skins
// bind at rest and bend as the animations say; the tangents, normals and morph deltas
// agree with the triangles' own UV gradients; the normal maps are unit normals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/image_decode.h>
#include <gsbump/io/pose.h>
#include "motion_fixtures.h"
#include "scene/mesh_scene.h"

namespace gsb::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct TempDir {
  std::filesystem::path dir;
  TempDir() {
    dir = std::filesystem::temp_directory_path() /
          ("gsbump-motion-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::string file(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  }
};

struct Expected {
  io::LoadedAsset (*make)();
  std::size_t joints, targets;
  std::vector<std::string> animations;
  std::vector<Interpolation> interpolations;
  bool tangents, tangentDeltas;
};

io::LoadedAsset morphWith() { return morphPlane(true); }
io::LoadedAsset morphWithout() { return morphPlane(false); }

const std::map<std::string, Expected>& expectations() {
  static const std::map<std::string, Expected> e = {
      {"tube.gltf",
       {skinnedTube,
        2,
        0,
        {"Bend", "BendStep", "BendCubic"},
        {Interpolation::kLinear, Interpolation::kStep, Interpolation::kCubicSpline},
        true,
        false}},
      {"tube.glb",
       {skinnedTube,
        2,
        0,
        {"Bend", "BendStep", "BendCubic"},
        {Interpolation::kLinear, Interpolation::kStep, Interpolation::kCubicSpline},
        true,
        false}},
      {"mirrored.gltf", {mirroredSkinned, 2, 0, {"Bend"}, {Interpolation::kLinear}, true, false}},
      {"morph_tangents.gltf", {morphWith, 0, 2, {"Morph"}, {Interpolation::kLinear}, true, true}},
      {"morph_no_tangents.gltf", {morphWithout, 0, 2, {"Morph"}, {Interpolation::kLinear}, false, false}},
  };
  return e;
}

TEST(MotionFixtures, EveryFileLoadsBackWithTheExpectedCounts) {
  auto files = fixtureFiles();
  ASSERT_TRUE(files.isOk()) << files.status().message;
  ASSERT_EQ(files->size(), expectations().size());
  TempDir t;
  for (const FixtureFile& f : files.value()) {
    SCOPED_TRACE(f.name);
    ASSERT_EQ(expectations().count(f.name), 1u);
    const Expected& e = expectations().at(f.name);
    const io::LoadedAsset want = e.make();
    auto got = io::loadMesh(t.file(f.name, f.bytes));
    ASSERT_TRUE(got.isOk()) << got.status().message;
    for (const std::string& w : got->warnings) ADD_FAILURE() << w;
    EXPECT_EQ(got->format, f.name.ends_with(".glb") ? "glb" : "gltf");
    ASSERT_EQ(got->parts.size(), 1u);
    ASSERT_EQ(got->instances.size(), 1u);
    EXPECT_EQ(got->instances[0].nodeIndex, 0);
    EXPECT_EQ(got->nodes.size(), want.nodes.size());
    EXPECT_EQ(got->skins.size(), e.joints ? 1u : 0u);
    if (e.joints) {
      EXPECT_EQ(got->skins[0].joints.size(), e.joints);
      EXPECT_EQ(got->nodes[0].skin, 0);
    }
    const io::LoadedPart &g = got->parts[0], &w = want.parts[0];
    EXPECT_EQ(g.deformer.influences.size(), e.joints ? 1u : 0u);
    ASSERT_EQ(g.deformer.targets.size(), e.targets);
    for (const MorphTarget& mt : g.deformer.targets) {
      EXPECT_EQ(mt.positions.size(), g.mesh.positions.size());
      EXPECT_EQ(mt.normals.size(), g.mesh.positions.size());
      EXPECT_EQ(mt.tangents.size(), e.tangentDeltas ? g.mesh.positions.size() : 0u);
    }
    EXPECT_EQ(g.tangents.has_value(), e.tangents);
    ASSERT_EQ(got->animations.size(), e.animations.size());
    for (std::size_t k = 0; k < e.animations.size(); ++k) {
      const io::LoadedAnimation& an = got->animations[k];
      EXPECT_EQ(an.name, e.animations[k]);
      ASSERT_EQ(an.channels.size(), 1u);
      ASSERT_EQ(an.samplers.size(), 1u);
      EXPECT_EQ(an.samplers[0].interpolation, e.interpolations[k]);
      EXPECT_EQ(an.samplers[0].width, e.targets ? int(e.targets) : 4);
      EXPECT_EQ(an.channels[0].path, e.targets ? ChannelPath::kWeights : ChannelPath::kRotation);
      EXPECT_EQ(an.start, 0.0);
      EXPECT_EQ(an.end, 1.0);
    }
    // The data as made: positions, normals, indices, tangents, weights and deltas bit for
    // bit; texcoords within the rounding of 1 - (1 - v).
    EXPECT_EQ(g.mesh.positions, w.mesh.positions);
    EXPECT_EQ(g.mesh.normals, w.mesh.normals);
    EXPECT_EQ(g.mesh.indices, w.mesh.indices);
    EXPECT_EQ(g.tangents, w.tangents);
    ASSERT_EQ(g.mesh.texcoords.size(), w.mesh.texcoords.size());
    for (std::size_t v = 0; v < g.mesh.texcoords.size(); ++v) {
      EXPECT_EQ(g.mesh.texcoords[v].x, w.mesh.texcoords[v].x) << v;
      EXPECT_NEAR(g.mesh.texcoords[v].y, w.mesh.texcoords[v].y, 1e-7) << v;
    }
    for (std::size_t s = 0; s < w.deformer.influences.size(); ++s) {
      EXPECT_EQ(g.deformer.influences[s].joints, w.deformer.influences[s].joints);
      EXPECT_EQ(g.deformer.influences[s].weights, w.deformer.influences[s].weights);
    }
    for (std::size_t k = 0; k < w.deformer.targets.size(); ++k) {
      EXPECT_EQ(g.deformer.targets[k].positions, w.deformer.targets[k].positions);
      EXPECT_EQ(g.deformer.targets[k].normals, w.deformer.targets[k].normals);
      EXPECT_EQ(g.deformer.targets[k].tangents, w.deformer.targets[k].tangents);
    }
    ASSERT_EQ(got->materials.size(), 1u);
    ASSERT_TRUE(got->materials[0].normalMap);
    EXPECT_EQ(got->materials[0].normalMap->image->data, want.materials[0].normalMap->image->data);
    EXPECT_EQ(got->materials[0].normalMap->mime, "image/png");
  }
}

TEST(MotionFixtures, NormalMapsAreUnitNormalsAndThePngDecodesToTheImage) {
  for (const io::LoadedTexture& t : {bumpsNormalMap(), bricksNormalMap()}) {
    auto decoded = io::decodeImage("fixture", "normal map", t.encoded);
    ASSERT_TRUE(decoded.isOk()) << decoded.status().message;
    EXPECT_EQ(decoded->image->data, t.image->data);
    EXPECT_EQ(t.image->width, 128);
    int tilted = 0;
    for (int y = 0; y < t.image->height; ++y)
      for (int x = 0; x < t.image->width; ++x) {
        const glm::u8vec4 c = t.image->at(x, y);
        const glm::dvec3 n = glm::dvec3(c.r, c.g, c.b) / 127.5 - 1.0;
        ASSERT_NEAR(glm::length(n), 1.0, 0.015) << x << "," << y;
        ASSERT_GT(n.z, 0.5);
        if (n.z < 0.95) ++tilted;
      }
    EXPECT_GT(tilted, 128 * 128 / 10);  // a pattern, not a flat map
  }
}

// The triangle's tangent from its UV gradient (dP/du projected off the normal `n`) and
// its handedness: sign of dot(cross(n, T), dP/dv).
struct UvFrame {
  glm::dvec3 t;
  double w;
};
UvFrame uvFrame(const glm::dvec3 p[3], const glm::dvec2 uv[3], const glm::dvec3& n) {
  const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
  const double det = d1.x * d2.y - d2.x * d1.y;
  const glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
  const glm::dvec3 t = glm::normalize(dpdu - n * glm::dot(n, dpdu));
  return {t, glm::dot(glm::cross(n, t), dpdv) < 0 ? -1.0 : 1.0};
}

// Per corner: the vertex tangent within `minDot` of its triangle's UV tangent with the
// same handedness, the vertex normal within `minDot` of the face normal, and the face
// counter-clockwise about it. Returns the smallest tangent dot seen.
double checkFrames(const std::vector<glm::vec3>& pos, const std::vector<glm::vec3>& nor, const std::vector<glm::vec2>& tex,
                   const std::vector<glm::vec4>* tan, const std::vector<std::uint32_t>& idx, double minDot) {
  double least = 1;
  for (std::size_t f = 0; f + 2 < idx.size(); f += 3) {
    glm::dvec3 p[3];
    glm::dvec2 uv[3];
    for (int c = 0; c < 3; ++c) p[c] = pos[idx[f + std::size_t(c)]], uv[c] = tex[idx[f + std::size_t(c)]];
    const glm::dvec3 face = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = idx[f + std::size_t(c)];
      const glm::dvec3 n = glm::normalize(glm::dvec3(nor[v]));
      EXPECT_GT(glm::dot(n, face), minDot) << "triangle " << f / 3 << " corner " << c;
      if (!tan) continue;
      const UvFrame uf = uvFrame(p, uv, n);
      const glm::dvec3 t = glm::normalize(glm::dvec3((*tan)[v]));
      least = std::min(least, glm::dot(t, uf.t));
      EXPECT_GT(glm::dot(t, uf.t), minDot) << "triangle " << f / 3 << " corner " << c;
      EXPECT_EQ(double((*tan)[v].w), uf.w) << "triangle " << f / 3 << " corner " << c;
    }
  }
  return least;
}

TEST(MotionFixtures, TangentsAndNormalsAgreeWithTheTriangles) {
  for (const io::LoadedAsset& a : {skinnedTube(), mirroredSkinned(), morphPlane(true), morphPlane(false)}) {
    SCOPED_TRACE(a.file);
    const io::LoadedPart& p = a.parts[0];
    const Mesh& m = p.mesh;
    checkFrames(m.positions, m.normals, m.texcoords, p.tangents ? &*p.tangents : nullptr, m.indices, 0.99);
  }
}

// Each morph target at full weight (the other at zero) is a surface whose normals and,
// with tangent deltas, tangents agree with its triangles: the deltas lead to the morphed
// shape's own frames.
TEST(MotionFixtures, MorphDeltasLeadToTheMorphedSurfacesFrames) {
  const io::LoadedAsset a = morphPlane(true);
  const io::LoadedPart& p = a.parts[0];
  for (std::size_t k = 0; k < p.deformer.targets.size(); ++k) {
    SCOPED_TRACE("target " + std::to_string(k));
    const MorphTarget& mt = p.deformer.targets[k];
    std::vector<glm::vec3> pos = p.mesh.positions, nor = p.mesh.normals;
    std::vector<glm::vec4> tan = *p.tangents;
    for (std::size_t v = 0; v < pos.size(); ++v) {
      pos[v] += mt.positions[v], nor[v] += mt.normals[v];
      tan[v] += glm::vec4(mt.tangents[v], 0.0f);
      EXPECT_NEAR(glm::length(nor[v]), 1.0, 1e-6);  // the delta is to the unit normal
      EXPECT_NEAR(glm::length(glm::vec3(tan[v])), 1.0, 1e-6);
      EXPECT_NEAR(glm::dot(nor[v], glm::vec3(tan[v])), 0.0, 1e-6);
    }
    const double least = checkFrames(pos, nor, p.mesh.texcoords, &tan, p.mesh.indices, 0.97);
    EXPECT_GT(least, 0.97);
  }
  // The deltas without tangents are the same POSITION and NORMAL deltas.
  const io::LoadedAsset b = morphPlane(false);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(b.parts[0].deformer.targets[k].positions, p.deformer.targets[k].positions);
    EXPECT_EQ(b.parts[0].deformer.targets[k].normals, p.deformer.targets[k].normals);
  }
}

TEST(MotionFixtures, MirroredIslandsFlipHandedness) {
  const io::LoadedAsset a = mirroredSkinned();
  const std::vector<glm::vec4>& t = *a.parts[0].tangents;
  const auto plus = std::count_if(t.begin(), t.end(), [](const glm::vec4& x) { return x.w == 1.0f; });
  const auto minus = std::count_if(t.begin(), t.end(), [](const glm::vec4& x) { return x.w == -1.0f; });
  EXPECT_EQ(plus, minus);
  EXPECT_EQ(std::size_t(plus + minus), t.size());
  EXPECT_EQ(t.size(), std::size_t(2 * (kTubeAround / 2 + 1) * (kTubeAlong + 1)));
  // Both islands map onto the whole texture in u.
  float lo = 1, hi = 0;
  for (const glm::vec2& uv : a.parts[0].mesh.texcoords) lo = std::min(lo, uv.x), hi = std::max(hi, uv.x);
  EXPECT_EQ(lo, 0.0f);
  EXPECT_EQ(hi, 1.0f);
}

TEST(MotionFixtures, SkinWeightsAndBindMatrices) {
  for (const io::LoadedAsset& a : {skinnedTube(), mirroredSkinned()}) {
    SCOPED_TRACE(a.file);
    const InfluenceSet& s = a.parts[0].deformer.influences[0];
    for (std::size_t v = 0; v < s.weights.size(); ++v) {
      const glm::vec4 w = s.weights[v];
      EXPECT_NEAR(double(w.x) + w.y + w.z + w.w, 1.0, 1e-7) << v;
      for (int c = 0; c < 4; ++c)
        if (w[c] == 0.0f) {
          EXPECT_EQ(s.joints[v][c], 0u) << v;  // glTF-Validator: no joint with zero weight
        }
      const double y = a.parts[0].mesh.positions[v].y;
      EXPECT_EQ(w.x == 1.0f && s.joints[v].x == 0, y < 0.6) << v;
      EXPECT_EQ(w.x == 1.0f && s.joints[v].x == 1, y > 1.4) << v;
    }
    // Inverse bind matrices exactly invert the joints' rest worlds.
    const std::vector<glm::dmat4> worlds = io::nodeWorlds(a, {});
    for (std::size_t j = 0; j < a.skins[0].joints.size(); ++j)
      EXPECT_EQ(worlds[std::size_t(a.skins[0].joints[j])] * a.skins[0].inverseBind[j], glm::dmat4(1.0)) << j;
  }
}

// The tube posed by each animation: at rest the bind shape; the top ring (weight 1 on the
// child joint) turned about +Z around the joint at (0, 1, 0) by the animation's angle.
TEST(MotionFixtures, TubeBendsByTheAnimationsAngle) {
  const io::LoadedAsset a = skinnedTube();
  const Mesh& rest = a.parts[0].mesh;
  struct Case {
    int animation;
    double time, degrees, tolerance;
  };
  const Case cases[] = {
      {0, 0.0, 0, 1e-6},  {0, 1.0, 120, 1e-6}, {0, 0.375, 45, 1e-6}, {0, 0.6, 72, 1e-6},   // LINEAR: slerp is uniform
      {1, 0.0, 0, 1e-6},  {1, 0.6, 60, 1e-6},  {1, 0.99, 90, 1e-6},  {1, 1.0, 120, 1e-6},  // STEP holds the key before
      {2, 0.5, 60, 1e-6}, {2, 1.0, 120, 1e-6}, {2, 0.375, 45, 1e-4}, {2, 0.6, 72, 1e-4},   // CUBICSPLINE: near the arc
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(a.animations[std::size_t(c.animation)].name + " at " + std::to_string(c.time));
    auto posed = io::poseAsset(a, {c.animation, c.time});
    ASSERT_TRUE(posed.isOk()) << posed.status().message;
    const Mesh& m = posed->parts[0].mesh;
    const double r = c.degrees * kPi / 180, cr = std::cos(r), sr = std::sin(r);
    for (std::size_t v = 0; v < rest.positions.size(); ++v) {
      const glm::dvec3 p(rest.positions[v]);
      glm::dvec3 want = p;
      if (p.y > 1.4) {
        const glm::dvec3 q = p - glm::dvec3(0, 1, 0);
        want = glm::dvec3(cr * q.x - sr * q.y, sr * q.x + cr * q.y, q.z) + glm::dvec3(0, 1, 0);
      } else if (p.y >= 0.6) {
        continue;  // blended
      }
      ASSERT_NEAR(glm::length(glm::dvec3(m.positions[v]) - want), 0.0, c.tolerance) << "vertex " << v;
    }
  }
}

TEST(MotionFixtures, MorphAnimationBlendsBothTargets) {
  const io::LoadedAsset a = morphPlane(true);
  const io::LoadedPart& p = a.parts[0];
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    auto posed = io::poseAsset(a, {0, t});
    ASSERT_TRUE(posed.isOk()) << posed.status().message;
    const float w = float(t <= 0.5 ? 2 * t : 2 - 2 * t);
    for (std::size_t v = 0; v < p.mesh.positions.size(); ++v) {
      const glm::vec3 want = p.mesh.positions[v] + w * p.deformer.targets[0].positions[v] + w * p.deformer.targets[1].positions[v];
      ASSERT_NEAR(glm::length(posed->parts[0].mesh.positions[v] - want), 0.0, 1e-6) << t << " vertex " << v;
    }
  }
}

}  // namespace
}  // namespace gsb::motion
