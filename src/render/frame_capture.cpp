// gsbump render: frame capture, what a method's setup emits for every triangle corner:
// the geometry stage's by transform feedback with rasterisation off (streamCapture), the
// compute setup's from the record it writes beside its buffers (streamComputed), decoded
// whole by captureFrames.
#include "render/renderer.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <gsbump/core/path.h>
#include <gsbump/core/shared_defs.h>
#include "render/compute_pass.h"
#include "render/draw_uniforms.h"
#include "render/gl_program.h"
#include "render/mesh_upload.h"
#include "render/scene_textures.h"

namespace gsb {
namespace {

// Triangles per chunk of a frame capture (streamCapture, streamComputed): the record
// buffer stays small on million-triangle meshes (65,536 * 3 corners * the record's floats).
constexpr std::size_t kCaptureChunk = 65536;

// `corners` capture records (shaders/shared.defs' layout) as CapturedCorner, appended to `draw`.
void decodeCapture(const float* raw, std::size_t corners, int lights, std::vector<CapturedCorner>& draw) {
  const CaptureLayout layout = captureLayout(std::size_t(lights));
  for (std::size_t c = 0; c < corners; ++c) {
    const float* f = raw + c * layout.floats;
    const auto v3 = [&](std::size_t at) { return glm::vec3(f[at], f[at + 1], f[at + 2]); };
    CapturedCorner& out = draw.emplace_back();
    out.t = v3(layout.t), out.b = v3(layout.b), out.n = v3(layout.n), out.viewTs = v3(layout.viewTs);
    for (int k = 0; k < lights; ++k) out.lightTs[std::size_t(k)] = v3(layout.lightTs + 3 * std::size_t(k));
    out.flags = int(f[layout.flags]);
    out.position = v3(layout.position);
  }
}

}  // namespace

Result<std::vector<std::vector<CapturedCorner>>> Renderer::captureFrames(const Scene& scene, Path path, const SetupOptions& setup) {
  const int lights = int(scene.lights.size());
  std::vector<std::vector<CapturedCorner>> out(scene.draws.size());
  const auto decode = [&](std::size_t d, std::size_t first, const float* records, std::size_t count) {
    if (first == 0) out[d].reserve(scene.meshes[std::size_t(scene.draws[d].mesh)].indices.size());
    decodeCapture(records, count, lights, out[d]);
    return Status::ok();
  };
  if (Status st = streamCapture(scene, path, decode, setup); !st) return st;
  return out;
}

Status Renderer::streamCapture(const Scene& scene, Path path, const CaptureSink& sink, const SetupOptions& setup) {
  if (Status st = setupAllowed(path, setup); !st) return st;
  if (!method(path).capture) {
    std::string captured;
    for (const Method& m : kMethods)
      if (m.capture) captured += (captured.empty() ? "" : ", ") + std::string(m.name);
    return makeError(ErrorCode::kUsage, "frame capture reads the geometry stage or the compute setup: " + captured + " only, not '" +
                                            std::string(pathName(path)) + "'");
  }
  if (method(path).stage == SetupStage::kCompute) return streamComputed(scene, setup, sink);
  VariantKey key = variantFor(scene, path, setup);
  key.capture = true;
  Result<const Program*> prog = programs_.get(key);
  if (!prog.isOk()) return prog.status();
  const Program& p = *prog.value();
  const int lights = int(scene.lights.size());
  const CaptureLayout layout = captureLayout(std::size_t(lights));  // lib/capture_record.glsl, from shaders/shared.defs
  const std::size_t floatsPerCorner = layout.floats;
  const SceneTextures textures(scene, true);  // the height map, when the vertex stage displaces
  // A complete framebuffer must be bound even with rasterisation off: a surfaceless
  // context has no default framebuffer, and Mesa then skips the draw silently.
  FloatTarget target(1, 1, GL_RGBA32F);
  beginPass(target, 1, 1, p);
  glEnable(GL_RASTERIZER_DISCARD);
  const glm::mat4 viewProj = viewProjection(scene, 1, 1);
  setSceneUniforms(p, scene);
  GLuint query = 0;
  glCreateQueries(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, 1, &query);
  Status status = Status::ok();
  for (std::size_t di = 0; di < scene.draws.size() && status; ++di) {
    const Draw& d = scene.draws[di];
    if (!d.bump) continue;  // no geometry stage for it on any path: nothing to capture
    const Mesh& m = scene.meshes[std::size_t(d.mesh)];
    const std::unique_ptr<DeformBuffers> deform = deformBuffersFor(scene, d, gpuSurface(path, d));
    setDrawUniforms(p, scene, d, viewProj, true, deform.get());
    textures.bind(d.material);
    // Captured in chunks, so that the feedback buffer stays small on million-triangle
    // meshes; each chunk is handed to the sink from a mapping of the buffer, not a copy.
    constexpr std::size_t kChunk = kCaptureChunk;
    const std::size_t chunkTris = std::min(kChunk, m.triangleCount());
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    glNamedBufferStorage(buffer, GLsizeiptr(std::max<std::size_t>(3 * chunkTris * floatsPerCorner, 1) * sizeof(float)), nullptr,
                         GL_MAP_READ_BIT);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, kBindingCaptureBuffer, buffer);
    {
      const GpuMesh mesh(meshFor(scene, d, path, setup.formulation), false);
      for (std::size_t first = 0; first < m.triangleCount() && status; first += kChunk) {
        const std::size_t count = std::min(kChunk, m.triangleCount() - first);
        glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query);
        glBeginTransformFeedback(GL_TRIANGLES);
        mesh.drawTriangles(first, count);
        glEndTransformFeedback();
        glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
        GLuint n = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
        if (n != count) {
          status = makeError(ErrorCode::kGlError, "frame capture wrote " + std::to_string(first + n) + " triangles, expected " +
                                                      std::to_string(m.triangleCount()));
          break;
        }
        const GLsizeiptr bytes = GLsizeiptr(3 * count * floatsPerCorner * sizeof(float));
        const auto* records = static_cast<const float*>(glMapNamedBufferRange(buffer, 0, bytes, GL_MAP_READ_BIT));
        if (!records) {
          status = makeError(ErrorCode::kGlError, "frame capture: the feedback buffer could not be mapped");
          break;
        }
        status = sink(di, 3 * first, records, 3 * count);
        glUnmapNamedBuffer(buffer);
      }
    }
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, kBindingCaptureBuffer, 0);
    glDeleteBuffers(1, &buffer);
  }
  glDeleteQueries(1, &query);
  glDisable(GL_RASTERIZER_DISCARD);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  if (Status st = debug_.take("frame capture"); !st) return st;
  return status;
}

// The compute method's frames: its setup program with the capture record (GSB_CAPTURE), one
// record per corner written beside the corner buffers by the same invocation, handed to the
// sink whole from a mapping of its buffer.
Status Renderer::streamComputed(const Scene& scene, const SetupOptions& setup, const CaptureSink& sink) {
  Result<const Program*> prog = programs_.get(computeKey(scene, setup, true));
  if (!prog.isOk()) return prog.status();
  const int lights = int(scene.lights.size());
  const std::size_t floats = captureLayout(std::size_t(lights)).floats;
  const SceneTextures textures(scene, true);  // the height map, when the setup displaces
  Status status = Status::ok();
  for (std::size_t di = 0; di < scene.draws.size() && status; ++di) {
    const Draw& d = scene.draws[di];
    if (!d.bump) continue;  // no setup for it: nothing to capture
    ComputedDraw cd(ownMesh(scene, d), scene, d);
    // In chunks of kCaptureChunk triangles, as the geometry stage's capture: one small
    // record buffer, each chunk handed to the sink from a mapping of it.
    const std::size_t triangles = cd.setup.triangles();
    const std::size_t chunkTris = std::min(kCaptureChunk, triangles);
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    glNamedBufferStorage(buffer, GLsizeiptr(std::max<std::size_t>(3 * chunkTris, 1) * floats * sizeof(float)), nullptr, GL_MAP_READ_BIT);
    textures.bind(d.material);
    for (std::size_t first = 0; first < triangles && status; first += kCaptureChunk) {
      const std::size_t count = std::min(kCaptureChunk, triangles - first);
      cd.run(*prog.value(), scene, d, buffer, first, count);
      const auto* records = static_cast<const float*>(
          glMapNamedBufferRange(buffer, 0, GLsizeiptr(3 * count * floats * sizeof(float)), GL_MAP_READ_BIT));
      status = records ? sink(di, 3 * first, records, 3 * count)
                       : makeError(ErrorCode::kGlError, "frame capture: the record buffer could not be mapped");
      if (records) glUnmapNamedBuffer(buffer);
    }
    glDeleteBuffers(1, &buffer);
  }
  glUseProgram(0);
  if (Status st = debug_.take("frame capture"); !st) return st;
  return status;
}

}  // namespace gsb
