// gsbump render: the GPU side of a draw's deformation (lib/deform.glsl, GSB_DEFORM): one
// mesh's skin influences and morph deltas, written once, and the draw's pose (joint
// matrices, morph weights), written each time it is bound, so a new pose costs one small
// upload and no re-upload of the mesh.
#pragma once

#include <cstddef>
#include <memory>

#include <gsbump/core/deformation.h>
#include "render/gl.h"
#include "render/program_cache.h"
#include "scene/scene.h"

namespace gsb {

class DeformBuffers {
 public:
  DeformBuffers(const Deformer& d, std::size_t vertices);
  ~DeformBuffers();
  DeformBuffers(const DeformBuffers&) = delete;
  DeformBuffers& operator=(const DeformBuffers&) = delete;

  // Writes `pose` into the pose buffer, binds both buffers and sets the uniforms of `p`.
  void bind(const Program& p, const DrawPose& pose) const;
  // A draw that is not deformed under a GSB_DEFORM variant: no sets, no targets.
  static void bindNone(const Program& p);

 private:
  GLuint mesh_ = 0, pose_ = 0;
  int sets_ = 0, targets_ = 0;
  unsigned vertices_ = 0, morphBase_ = 0;
  std::vector<bool> hasPosition_, hasNormal_;
};

// The draw's buffers where its vertex stage deforms it (a pose, a deformer, `onGpu`), else null.
std::unique_ptr<DeformBuffers> deformBuffersFor(const Scene& scene, const Draw& d, bool onGpu);

}  // namespace gsb
