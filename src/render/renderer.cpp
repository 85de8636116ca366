// gsbump render: the renderer's core: create, prepare (the pass's program, textures, meshes
// and shadow map), PreparedPass's draw (the shadow pass, then every draw) and readback,
// render, and the visibility pass of the CPU reference. The stages it calls: what each
// method uploads (render/mesh_upload.h), the textures (render/scene_textures.h), the
// uniforms (render/draw_uniforms.h), the compute method's setups (render/compute_pass.h);
// frame capture is render/frame_capture.cpp.
#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include <gsbump/core/path.h>
#include "render/compute_pass.h"
#include "render/draw_uniforms.h"
#include "render/gl_program.h"
#include "render/mesh_upload.h"
#include "render/scene_textures.h"

namespace gsb {
namespace {

std::string glString(GLenum e) {
  const GLubyte* s = glGetString(e);
  return s ? reinterpret_cast<const char*>(s) : "(null)";
}

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create(GetProcAddressFn getProc, bool debugOutput) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(getProc));
  if (version == 0) return makeError(ErrorCode::kContextFailed, "could not load OpenGL entry points through the context");
  if (GLAD_VERSION_MAJOR(version) < 4 || (GLAD_VERSION_MAJOR(version) == 4 && GLAD_VERSION_MINOR(version) < 5))
    return makeError(ErrorCode::kContextFailed, "the context offers OpenGL " + std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                                                    std::to_string(GLAD_VERSION_MINOR(version)) + "; gsbump needs 4.5 core");
  std::unique_ptr<Renderer> r(new Renderer());
  r->info_ = {glString(GL_VENDOR), glString(GL_RENDERER), glString(GL_VERSION)};
  if (debugOutput) r->debug_.install();
  if (Status st = r->debug_.take("renderer setup"); !st) return st;
  return r;
}

Renderer::~Renderer() = default;

Status Renderer::checkSize(int width, int height) const {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize)
    return makeError(ErrorCode::kUsage, "size " + std::to_string(width) + "x" + std::to_string(height) +
                                            " is outside this context's limit 1.." + std::to_string(maxSize));
  return Status::ok();
}

struct PreparedPass::Impl {
  const Scene* scene = nullptr;
  const Program* program = nullptr;
  int width = 0, height = 0;
  std::unique_ptr<FloatTarget> target;
  std::unique_ptr<SceneTextures> textures;
  // Draws without bump mapping use `flatProgram` (the attribute variant without the
  // normal map), whatever the path.
  const Program* flatProgram = nullptr;
  std::vector<std::unique_ptr<GpuMesh>> owned;          // the gs paths share one per mesh, the others have one per draw
  std::vector<const GpuMesh*> meshes;                   // one per draw
  std::vector<bool> onGpu;                              // per draw: gpuSurface()
  std::vector<std::unique_ptr<DeformBuffers>> deforms;  // per draw: where its vertex stage deforms it, else null
  glm::mat4 viewProj{1.0f};
  const Program* shadowProgram = nullptr;  // set when the scene asks for shadows
  std::unique_ptr<ShadowMap> shadow;
  std::unique_ptr<ComputePass> compute;  // the compute method's setups, null for other paths
  void drawShadowPass() const;
};

// Light 0's depth from the same surface the pass shades (the same GpuMesh objects).
void PreparedPass::Impl::drawShadowPass() const {
  const Impl& i = *this;
  const Program& p = *i.shadowProgram;
  glBindFramebuffer(GL_FRAMEBUFFER, i.shadow->fbo());
  glViewport(0, 0, ShadowMap::kSize, ShadowMap::kSize);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  // Slope-scaled bias against self-shadowing acne of lit surfaces; a lit flat surface
  // must shade exactly as without shadows (tests/gpu/displacement_test.cpp).
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  glUseProgram(p.id);
  const glm::mat4 lightViewProj = shadowViewProjection(*i.scene);
  for (std::size_t d = 0; d < i.scene->draws.size(); ++d) {
    const Draw& draw = i.scene->draws[d];
    glUniformMatrix4fv(p.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(lightViewProj * draw.model));
    setSurfaceUniforms(p, *i.scene, draw, i.onGpu[d], i.deforms[d].get());
    i.textures->bind(draw.material);
    i.meshes[d]->draw();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

PreparedPass::PreparedPass() : impl_(std::make_unique<Impl>()) {}
PreparedPass::~PreparedPass() = default;

void PreparedPass::draw() const {
  const Impl& i = *impl_;
  if (i.compute) i.compute->rerunChangedSetups(*i.textures);
  if (i.shadowProgram) i.drawShadowPass();
  beginPass(*i.target, i.width, i.height, *i.program);
  if (i.shadow) i.shadow->bind();
  for (const Program* p : {i.program, i.flatProgram}) {
    if (!p) continue;
    glUseProgram(p->id);
    setSceneUniforms(*p, *i.scene);
    for (std::size_t d = 0; d < i.scene->draws.size(); ++d) {
      const Draw& draw = i.scene->draws[d];
      if ((p == i.flatProgram) == draw.bump) continue;
      setDrawUniforms(*p, *i.scene, draw, i.viewProj, i.onGpu[d], i.deforms[d].get());
      i.textures->bind(draw.material);
      i.meshes[d]->draw();
    }
  }
}

double PreparedPass::timedDraw() const {
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  draw();
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::size_t PreparedPass::computeRuns() const { return impl_->compute ? impl_->compute->runs() : 0; }

std::vector<ComputedCorner> PreparedPass::computedCorners(std::size_t draw) const {
  return impl_->compute ? impl_->compute->corners(draw) : std::vector<ComputedCorner>();
}

ImageF PreparedPass::read() const {
  ImageF out(impl_->width, impl_->height, 4);
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->target->fbo());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, impl_->width, impl_->height, GL_RGBA, GL_FLOAT, out.data.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

Result<std::unique_ptr<PreparedPass>> Renderer::prepare(const Scene& scene, Path path, int width, int height, const SetupOptions& setup) {
  if (Status st = pathAvailable(scene, path); !st) return st;
  if (Status st = setupAllowed(path, setup); !st) return st;
  if (Status st = checkSize(width, height); !st) return st;
  Result<const Program*> prog = programs_.get(variantFor(scene, path, setup));
  if (!prog.isOk()) return prog.status();
  std::unique_ptr<PreparedPass> pass(new PreparedPass());
  PreparedPass::Impl& i = *pass->impl_;
  i.scene = &scene, i.program = prog.value(), i.width = width, i.height = height;
  i.target = std::make_unique<FloatTarget>(width, height, GL_RGBA32F);
  if (!i.target->complete()) return makeError(ErrorCode::kGlError, "RGBA32F framebuffer is incomplete");
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  i.textures = std::make_unique<SceneTextures>(scene, displacesOnGpu(path));
  glFinish();
  pass->sharedMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  Result<std::unique_ptr<ComputePass>> compute = ComputePass::forPath(programs_, scene, path, setup);
  if (!compute.isOk()) return compute.status();
  i.compute = std::move(compute.value());
  if (scene.features & kFeatureShadow) {
    const std::uint32_t surface = usesGeometryStage(path) ? (scene.features & (kFeatureDisplace | kFeaturePlacement | kFeatureDeform)) : 0u;
    Result<const Program*> sp = programs_.get({Setup::kShadowDepth, surface});
    if (!sp.isOk()) return sp.status();
    i.shadowProgram = sp.value();
    i.shadow = std::make_unique<ShadowMap>();
    if (!i.shadow->complete()) return makeError(ErrorCode::kGlError, "shadow-map framebuffer is incomplete");
  }
  std::map<int, const GpuMesh*> shared;  // by mesh index: the gs paths' placement is a uniform
  for (const Draw& d : scene.draws) {
    i.onGpu.push_back(gpuSurface(path, d));
    i.deforms.push_back(deformBuffersFor(scene, d, i.onGpu.back()));
    if (!d.bump && !i.flatProgram) {
      Result<const Program*> fp = programs_.get({Setup::kAttribute, drawFeatures(scene, d)});
      if (!fp.isOk()) return fp.status();
      i.flatProgram = fp.value();
    }
    // compute: a draw with bump mapping draws its setup's buffers (the setups run below, once
    // every draw's buffers exist)
    if (const GpuMesh* computed = i.compute ? i.compute->addDraw(d) : nullptr) {
      i.meshes.push_back(computed);
      continue;
    }
    if (i.onGpu.back())
      if (auto it = shared.find(d.mesh); it != shared.end()) {
        i.meshes.push_back(it->second);
        continue;
      }
    i.owned.push_back(std::make_unique<GpuMesh>(meshFor(scene, d, path, setup.formulation), usesTangentAttribute(path) || !d.bump));
    i.meshes.push_back(i.owned.back().get());
    if (i.onGpu.back()) shared[d.mesh] = i.meshes.back();
  }
  if (i.compute) pass->computeMs = i.compute->runSetups(*i.textures);
  glFinish();
  pass->setupMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  i.viewProj = viewProjection(scene, width, height);
  if (Status st = debug_.take("prepare"); !st) return st;
  return pass;
}

Result<ImageF> Renderer::render(const Scene& scene, Path path, int width, int height, const SetupOptions& setup) {
  Result<std::unique_ptr<PreparedPass>> pass = prepare(scene, path, width, height, setup);
  if (!pass.isOk()) return pass.status();
  pass.value()->draw();
  ImageF out = pass.value()->read();
  glUseProgram(0);
  if (Status st = debug_.take("render"); !st) return st;
  return out;
}

Result<VisibilityBuffer> Renderer::renderVisibility(const Scene& scene, int width, int height) {
  if (Status st = checkSize(width, height); !st) return st;
  for (const Mesh& m : scene.meshes)
    if (m.triangleCount() > (1u << 24))
      return makeError(ErrorCode::kUsage, "the visibility buffer holds triangle indices up to 2^24 per draw");
  Result<const Program*> prog = programs_.get({Setup::kVisibility, scene.features});
  if (!prog.isOk()) return prog.status();
  const Program& p = *prog.value();
  FloatTarget target(width, height, GL_RGBA32F);
  if (!target.complete()) return makeError(ErrorCode::kGlError, "RGBA32F framebuffer is incomplete");
  beginPass(target, width, height, p);
  glClearColor(0, 0, 0, 0);  // draw + 1 == 0: background
  glClear(GL_COLOR_BUFFER_BIT);
  const glm::mat4 viewProj = viewProjection(scene, width, height);
  for (std::size_t di = 0; di < scene.draws.size(); ++di) {
    const Draw& d = scene.draws[di];
    glUniformMatrix4fv(p.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(viewProj * d.model));
    glUniform1f(p.uniform("u_drawPlusOne"), float(di + 1));
    Mesh scratch;
    const GpuMesh mesh(visibilityMesh(surfaceMesh(scene, d, scratch)), true);
    mesh.draw();
  }
  VisibilityBuffer vis;
  vis.width = width, vis.height = height;
  vis.texels.resize(std::size_t(width) * height);
  GLint subpixelBits = 0;
  glGetIntegerv(GL_SUBPIXEL_BITS, &subpixelBits);
  // GL requires at least 4 (OpenGL 4.5 table 23.63); a driver that says less is taken at 4.
  vis.edgeBand = 2.0 * std::ldexp(1.0, -std::max(4, int(subpixelBits)));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, vis.texels.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  if (Status st = debug_.take("visibility pass"); !st) return st;
  return vis;
}

}  // namespace gsb
