// A glTF node scene on the GPU: a quad mesh placed by three nodes (translated; mirrored
// and stretched; under a rotated parent) lands where the world matrices say, in one
// shared mesh (two: the mirrored node draws the reversed-winding copy), keeps
// counter-clockwise front faces on the mirrored node while its handedness flips, and
// passes every equivalence check.
#include <gtest/gtest.h>

#include <cmath>

#include <gsbump/core/placement.h>
#include <gsbump/io/gltf_loader.h>
#include "../io/gltf_fixtures.h"
#include "check/comparison.h"
#include "gpu_fixture.h"
#include "scene/mesh_scene.h"

namespace gsb {
namespace {

io::MeshScene nodeScene() {
  fixtures::GltfBuilder g;
  const std::string prim = fixtures::quadPrimitive(g);
  const double s = std::sqrt(0.5);
  const std::string nodes =
      "{\"name\":\"left\",\"mesh\":0,\"translation\":[-2,0,0]},"
      "{\"name\":\"mirror\",\"mesh\":0,\"translation\":[2,0,0],\"scale\":[-1,2,1]},"
      "{\"name\":\"parent\",\"rotation\":[" +
      std::to_string(s) + ",0,0," + std::to_string(s) +
      "],\"children\":[3]},"
      "{\"name\":\"child\",\"mesh\":0,\"translation\":[0,0,1]}";
  const std::string json = g.json("\"meshes\":[{\"primitives\":[" + prim + "]}],\"nodes\":[" + nodes +
                                  "],\"scene\":0,\"scenes\":[{\"nodes\":[0,1,2]}]");
  auto a = io::parseGltf("nodes.gltf", json, false, "");
  EXPECT_TRUE(a.isOk()) << a.status().message;
  auto ms = io::sceneFromAsset(std::make_shared<const io::LoadedAsset>(std::move(a.value())), {});
  EXPECT_TRUE(ms.isOk()) << ms.status().message;
  return std::move(ms.value());
}

double handedness(const CapturedCorner& c) { return glm::dot(glm::cross(c.t, c.b), c.n) < 0 ? -1.0 : 1.0; }

TEST_F(GpuTest, GltfNodesLandWhereTheirWorldMatricesSay) {
  const io::MeshScene ms = nodeScene();
  const Scene& s = ms.scene;
  ASSERT_EQ(s.draws.size(), 3u);
  EXPECT_EQ(s.draws[0].mesh, s.draws[2].mesh);  // shared
  EXPECT_NE(s.draws[1].mesh, s.draws[0].mesh);  // the mirrored node's reversed copy
  EXPECT_EQ(s.meshes.size(), 2u);
  auto cap = renderer_->captureFrames(s, Path::kGs);
  ASSERT_TRUE(cap.isOk()) << cap.status().message;
  const std::vector<io::LoadedInstance> inst = io::instancesOf(*ms.asset);
  for (std::size_t d = 0; d < s.draws.size(); ++d) {
    const Mesh& m = s.meshes[std::size_t(s.draws[d].mesh)];
    ASSERT_EQ(cap.value()[d].size(), m.indices.size());
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
      const glm::vec3 p = m.positions[m.indices[c]];
      const glm::vec3 got = cap.value()[d][c].position;
      EXPECT_EQ(got, placedPosition(p, s.draws[d].placement)) << "draw " << d << " corner " << c;
      const glm::dvec3 world(inst[d].world * glm::dvec4(glm::dvec3(p), 1.0));
      EXPECT_LT(glm::length(glm::dvec3(got) - world), 1e-5) << "draw " << d << " corner " << c;
    }
  }
  // (1,1,0) of the quad: left (-1,1,0); mirror (1,2,0); child: (1,1,1) rotated 90 degrees about +X -> (1,-1,1).
  const auto corner = [&](std::size_t d, glm::vec3 p) { return placedPosition(p, s.draws[d].placement); };
  EXPECT_LT(glm::distance(corner(0, {1, 1, 0}), glm::vec3(-1, 1, 0)), 1e-6f);
  EXPECT_LT(glm::distance(corner(1, {1, 1, 0}), glm::vec3(1, 2, 0)), 1e-6f);
  EXPECT_LT(glm::distance(corner(2, {1, 1, 0}), glm::vec3(1, -1, 1)), 1e-6f);
}

TEST_F(GpuTest, MirroredGltfNodeKeepsFrontFacesAndFlipsHandedness) {
  const io::MeshScene ms = nodeScene();
  auto cap = renderer_->captureFrames(ms.scene, Path::kGs);
  ASSERT_TRUE(cap.isOk()) << cap.status().message;
  for (std::size_t d = 0; d < 3; ++d) {
    const std::vector<CapturedCorner>& c = cap.value()[d];
    for (std::size_t t = 0; t + 2 < c.size(); t += 3) {
      const glm::vec3 face = glm::cross(c[t + 1].position - c[t].position, c[t + 2].position - c[t].position);
      for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(face, c[t + std::size_t(k)].n), 0.0f) << "draw " << d << " triangle " << t / 3;
    }
    for (const CapturedCorner& corner : c) EXPECT_EQ(handedness(corner), d == 1 ? -1.0 : 1.0) << "draw " << d;
  }
}

TEST_F(GpuTest, GltfNodeScenePassesTheEquivalenceChecks) {
  const io::MeshScene ms = nodeScene();
  auto r = runComparison(*renderer_, ms.scene, 96, 96, {});
  ASSERT_TRUE(r.isOk()) << r.status().message;
  EXPECT_TRUE(r->pass());
  for (const char* check : {"frames:gs", "frames:gs-kilgard", "pixels:gs:cpu", "pixels:gs:reference"}) {
    const BudgetCheck* c = findCheck(r.value(), check);
    ASSERT_NE(c, nullptr) << check;
    EXPECT_TRUE(c->pass()) << check;
  }
}

}  // namespace
}  // namespace gsb
