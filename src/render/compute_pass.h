// gsbump render: the compute method's part of a pass: per draw with bump mapping, its setup
// (render/compute_setup.h, shaders/tangent_setup.comp) and the mesh that draws the setup's
// buffers as the cpu path's; every setup runs once when the pass is prepared and again before
// a draw whose displacement or placement changed since it ran.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/status.h>
#include "render/compute_setup.h"
#include "render/deform_buffers.h"
#include "render/mesh_upload.h"
#include "render/program_cache.h"
#include "render/renderer.h"
#include "render/scene_textures.h"
#include "scene/scene.h"

namespace gsb {

// The geometry a compute setup depends on beyond the mesh: the scene's displacement and
// the draw's placement.
struct GeometryKey {
  float amount = 0;
  const ImageF* height = nullptr;
  glm::mat4 placement{1.0f};
  const DrawPose* pose = nullptr;  // a new pose is a new object: the setup runs again
  GeometryKey(const Scene& scene, const Draw& d)
      : amount(scene.displacement ? scene.displacement->amount : 0.0f),
        height(scene.displacement ? scene.displacement->height.get() : nullptr),
        placement(d.placement),
        pose(d.pose.get()) {}
  bool operator==(const GeometryKey&) const = default;
};

// One draw of the compute method: its setup, the mesh that draws the setup's buffers as the
// cpu path's, and the geometry the setup last ran with.
struct ComputedDraw {
  ComputeSetup setup;
  GpuMesh mesh;
  GeometryKey ranWith;
  std::size_t runs = 0;
  std::unique_ptr<DeformBuffers> deform;  // where the draw is deformed
  ComputedDraw(const MeshUpload& own, const Scene& scene, const Draw& d);
  // Runs `p` (kComputeFrames) for the draw; the height map, where displaced, is bound by the caller.
  // `capture`, `first`, `count`: ComputeSetup::run's.
  void run(const Program& p, const Scene& scene, const Draw& d, GLuint capture = 0, std::size_t first = 0, std::size_t count = SIZE_MAX);
};

// The compute method's setup program for `scene`: the surface bits and the light count.
VariantKey computeKey(const Scene& scene, const SetupOptions& setup, bool capture);

// The compute method's setups of one prepared pass (PreparedPass), valid while the scene lives.
class ComputePass {
 public:
  // The pass's compute part where `path` sets its frames up in a compute stage, else null;
  // the program cache's error where the setup program fails.
  static Result<std::unique_ptr<ComputePass>> forPath(ProgramCache& programs, const Scene& scene, Path path, const SetupOptions& setup);
  ComputePass(const ComputePass&) = delete;
  ComputePass& operator=(const ComputePass&) = delete;

  // Called for every draw in scene order: for a draw with bump mapping, the mesh that draws
  // its setup's buffers (the setup runs in runSetups, once every draw's buffers exist); null
  // for a draw without, which the pass uploads as every path does.
  const GpuMesh* addDraw(const Draw& d);
  // Every setup's first run, with the height map of `textures`: wall milliseconds, glFinish
  // to glFinish (llvmpipe's GL_TIME_ELAPSED reports 0 for compute dispatches).
  double runSetups(const SceneTextures& textures) const;
  // The setups whose geometry changed since they ran: run again, with the height map
  // uploaded again into `textures` where the scene now holds another. Nothing with
  // SetupOptions::computeOnce.
  void rerunChangedSetups(SceneTextures& textures) const;
  std::size_t runs() const;                                     // over all draws
  std::vector<ComputedCorner> corners(std::size_t draw) const;  // empty for a draw without bump mapping

 private:
  ComputePass() = default;
  const Scene* scene_ = nullptr;
  const Program* computeProgram_ = nullptr;              // the compute method's setup (kComputeFrames)
  std::vector<std::unique_ptr<ComputedDraw>> computed_;  // per draw, null for a draw without bump mapping
  bool computeOnce_ = false;                             // SetupOptions::computeOnce
  mutable const ImageF* heightUploaded_ = nullptr;       // the height map the pass's textures hold
};

}  // namespace gsb
