// gsbump bake: rays against the high-poly mesh, cast by Embree (Debian's libembree-dev,
// Intel's ray-tracing kernels: a BVH built once, then single rays from many threads).
//
// The rule for which hit wins (docs/bake.md): from the low surface point p, one ray along
// the low normal n and one along -n, each from distance 0 to maxDistance; the hit nearer to
// p wins, the one along +n (outside) on a tie. Both faces of a high triangle count.
#pragma once

#include <memory>
#include <string>

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>
#include <gsbump/core/status.h>

namespace gsb {

struct RayHit {
  bool found = false;
  double distance = 0;     // |hit - p|
  bool outside = false;    // found along +n
  glm::dvec3 normal{0.0};  // the high mesh's interpolated vertex normal there, unit
  std::uint32_t triangle = 0;
};

class RayCaster {
 public:
  // `high`: world-space triangles with a normal per vertex (validated by the loader).
  // Embree's own failure (device or BVH) is kInternal with its message.
  static Result<std::unique_ptr<RayCaster>> build(const Mesh& high);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // The winning hit by the rule above; thread-safe.
  RayHit cast(const glm::dvec3& p, const glm::dvec3& n, double maxDistance) const;

 private:
  struct Impl;
  explicit RayCaster(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace gsb
