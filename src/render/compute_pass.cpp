// gsbump render: the compute method's part of a pass (render/compute_pass.h).
#include "render/compute_pass.h"

#include <chrono>

#include <glm/gtc/type_ptr.hpp>

#include "render/draw_uniforms.h"
#include "verify/shading.h"

namespace gsb {

ComputedDraw::ComputedDraw(const MeshUpload& own, const Scene& scene, const Draw& d)
    : setup(vertexBuffer(own, contextBufferStore()), indexBuffer(own.indices, contextBufferStore()), own.indices.size(),
            contextBufferStore()),
      mesh(setup.cornerVertices(), setup.cornerCount(), true),
      ranWith(scene, d),
      deform(deformBuffersFor(scene, d, true)) {}

void ComputedDraw::run(const Program& p, const Scene& scene, const Draw& d, GLuint capture, std::size_t first, std::size_t count) {
  glUseProgram(p.id);
  setSurfaceUniforms(p, scene, d, true, deform.get());
  const ObjectSpacePoints pts = objectSpacePoints(scene, d);  // for the capture record's view and light vectors
  setVec3(p.uniform("u_eyePosObj"), pts.eye);
  if (GLint loc = p.uniform("u_lightPosObj"); loc >= 0) glUniform3fv(loc, GLsizei(scene.lights.size()), glm::value_ptr(pts.lights[0]));
  setup.run(p, capture, first, count);
  ranWith = GeometryKey(scene, d);
  ++runs;
}

VariantKey computeKey(const Scene& scene, const SetupOptions& setup, bool capture) {
  const std::uint32_t bits = scene.features & (kFeatureDisplace | kFeaturePlacement | kFeatureDeform | (7u << kLightCountShift));
  return {
      Setup::kComputeFrames, bits, capture, Fault::kNone, setup.formulation == Formulation::kNaive, 0, method(Path::kCompute).convention};
}

Result<std::unique_ptr<ComputePass>> ComputePass::forPath(ProgramCache& programs, const Scene& scene, Path path,
                                                          const SetupOptions& setup) {
  if (method(path).stage != SetupStage::kCompute) return std::unique_ptr<ComputePass>();
  Result<const Program*> cp = programs.get(computeKey(scene, setup, false));
  if (!cp.isOk()) return cp.status();
  std::unique_ptr<ComputePass> c(new ComputePass());
  c->scene_ = &scene;
  c->computeProgram_ = cp.value();
  c->computeOnce_ = setup.computeOnce;
  c->heightUploaded_ = scene.displacement ? scene.displacement->height.get() : nullptr;
  return c;
}

const GpuMesh* ComputePass::addDraw(const Draw& d) {
  if (!d.bump) {
    computed_.emplace_back();
    return nullptr;
  }
  computed_.push_back(std::make_unique<ComputedDraw>(ownMesh(*scene_, d), *scene_, d));
  return &computed_.back()->mesh;
}

double ComputePass::runSetups(const SceneTextures& textures) const {
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  if (textures.height) textures.height->bind();
  for (std::size_t d = 0; d < scene_->draws.size(); ++d)
    if (computed_[d]) computed_[d]->run(*computeProgram_, *scene_, scene_->draws[d]);
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void ComputePass::rerunChangedSetups(SceneTextures& textures) const {
  if (computeOnce_) return;
  for (std::size_t d = 0; d < computed_.size(); ++d) {
    const Draw& draw = scene_->draws[d];
    if (!computed_[d] || computed_[d]->ranWith == GeometryKey(*scene_, draw)) continue;
    if (scene_->displacement && heightUploaded_ != scene_->displacement->height.get()) {
      textures.height = std::make_unique<HeightTexture>(*scene_->displacement->height);
      heightUploaded_ = scene_->displacement->height.get();
    }
    if (textures.height) textures.height->bind();
    computed_[d]->run(*computeProgram_, *scene_, draw);
  }
}

std::size_t ComputePass::runs() const {
  std::size_t n = 0;
  for (const auto& c : computed_) n += c ? c->runs : 0;
  return n;
}

std::vector<ComputedCorner> ComputePass::corners(std::size_t draw) const {
  if (draw >= computed_.size() || !computed_[draw]) return {};
  return computed_[draw]->setup.corners();
}

}  // namespace gsb
