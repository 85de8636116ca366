#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <gsbump/core/method_tangents.h>
#include <gsbump/core/placement.h>
#include <gsbump/core/shared_defs.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>
#include "render/compute_setup.h"
#include "render/filled_buffer.h"
#include "render/gl_program.h"
#include "render/vertex_layout.h"
#include "scene/displacement.h"
#include "verify/shading.h"

namespace gsb {
namespace {

// One mesh as the path's vertex stage wants it: `vertexCount` records that `write` puts
// straight into the vertex buffer (FilledBuffer), and the triangle indices, or none where
// the mesh is de-indexed (corner k is vertex k, drawn as arrays). `held` keeps alive what
// `write` and `indices` read beyond the scene: a CPU-displaced or placed surface, the
// method's tangents.
struct MeshUpload {
  std::size_t vertexCount = 0;
  std::function<void(Vertex* out, std::size_t begin, std::size_t end)> write;
  std::span<const std::uint32_t> indices;
  bool deindexed = false;
  std::shared_ptr<const void> held;
};

// What an upload reads: the surface (the scene's own mesh or `scratch`) and its tangents.
struct UploadSource {
  Mesh scratch;
  MethodTangents tangents;
};

// Visibility pass: de-indexed, the tangent slot carries (one-hot barycentric, triangle).
MeshUpload visibilityMesh(const Mesh& m) {
  MeshUpload up;
  up.vertexCount = m.indices.size(), up.deindexed = true;
  up.write = [&m](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint32_t v = m.indices[c];
      glm::vec4 corner(0.0f, 0.0f, 0.0f, float(c / 3));
      corner[int(c % 3)] = 1.0f;
      out[c] = {m.positions[v], m.normals[v], m.texcoords[v], corner};
    }
  };
  return up;
}

// Whether the path's vertex stage displaces and places the scene's own mesh (the gs
// paths), or the path uploads the surface the CPU displaced and placed (surfaceMesh).
bool gpuSurface(Path path, const Draw& draw) { return usesGeometryStage(path) && draw.bump; }

// What the method's registry row allows of `setup`: a naive formulation, a fault.
Status setupAllowed(Path path, const SetupOptions& setup) {
  const Method& m = method(path);
  if (setup.fault != Fault::kNone && !m.faults)
    return makeError(ErrorCode::kUsage, "faults are injected into the gs path only, not '" + std::string(m.name) + "'");
  if (setup.formulation == Formulation::kNaive && !m.naive)
    return makeError(ErrorCode::kUsage, "method '" + std::string(m.name) + "' has no naive formulation (robust only)");
  if (setup.gsStage && (m.stage != SetupStage::kGeometry || (setup.gsStage & ~std::uint32_t(kGsStageAll))))
    return makeError(ErrorCode::kUsage,
                     "geometry-stage interface variants apply to the geometry-stage methods only, not '" + std::string(m.name) + "'");
  return Status::ok();
}

// The frame of a draw without bump mapping, the same on every path (flatFrame,
// core/tangent_frame.h).
MeshUpload flatMesh(const Mesh& m) {
  MeshUpload up;
  up.vertexCount = m.vertexCount(), up.indices = m.indices;
  up.write = [&m](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      const FlatCorner<float> f = flatFrame<float>(m.normals[v]);
      out[v] = {m.positions[v], f.normal, m.texcoords[v], f.tangent};
    }
  };
  return up;
}

// The mesh's vertices without tangents (the slot zero), indexed.
MeshUpload untangentedMesh(const Mesh& m) {
  MeshUpload up;
  up.vertexCount = m.vertexCount(), up.indices = m.indices;
  up.write = [&m](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) out[v] = {m.positions[v], m.normals[v], m.texcoords[v], glm::vec4(0)};
  };
  return up;
}

// The scene's own mesh, indexed, without tangents: what the gs paths' vertex stage and the
// compute method's setup read (they displace and place it themselves).
MeshUpload ownMesh(const Scene& scene, const Draw& draw) { return untangentedMesh(scene.meshes[std::size_t(draw.mesh)]); }

// Whether the path's setup reads the height map on the GPU (the gs paths' vertex stage, the
// compute method's setup).
bool displacesOnGpu(Path path) { return usesGeometryStage(path) || method(path).stage == SetupStage::kCompute; }

MeshUpload meshFor(const Scene& scene, const Draw& draw, Path path, Formulation formulation) {
  if (gpuSurface(path, draw)) return ownMesh(scene, draw);
  auto source = std::make_shared<UploadSource>();
  const Mesh& m = surfaceMesh(scene, draw, source->scratch);
  MeshUpload up = !draw.bump ? flatMesh(m) : untangentedMesh(m);
  up.held = source;
  if (!draw.bump || method(path).upload == Upload::kIndexedNoTangent) return up;  // the derivative path: the frame is built per pixel
  // The method's CPU generator (its row's upload). Per corner: de-indexed, every triangle
  // corner carries its own triangle's frame and the normal that frame was built around.
  Result<MethodTangents> t = attributeTangents(method(path), m, formulation, scene.torus ? &*scene.torus : nullptr);
  if (!t.isOk()) unsupportedCombination("meshFor: " + t.status().message + " (pathAvailable admits no such scene)");
  source->tangents = std::move(t.value());
  const MethodTangents& mt = source->tangents;
  up.deindexed = mt.perCorner;
  up.vertexCount = mt.perCorner ? m.indices.size() : m.vertexCount();
  if (mt.perCorner) up.indices = {};
  up.write = [&m, &mt](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t v = mt.perCorner ? m.indices[k] : std::uint32_t(k);
      out[k] = {m.positions[v], mt.normals.empty() ? m.normals[v] : mt.normals[k], m.texcoords[v], mt.tangents[k]};
    }
  };
  return up;
}

// The mesh's vertex buffer, written in place.
FilledBuffer vertexBuffer(const MeshUpload& up, BufferStore store) {
  return FilledBuffer(
      up.vertexCount, sizeof(Vertex),
      [&up](void* out, std::size_t begin, std::size_t end) { up.write(static_cast<Vertex*>(out), begin, end); }, store);
}

FilledBuffer indexBuffer(std::span<const std::uint32_t> indices, BufferStore store) {
  return filledBuffer<std::uint32_t>(
      indices.size(), [indices](std::size_t k) { return indices[k]; }, store);
}

}  // namespace

class GpuMesh {
 public:
  // Indexed where `up` has indices, else drawn as arrays (corner k is vertex k).
  GpuMesh(const MeshUpload& up, bool withTangent)
      : count_(GLsizei(up.deindexed ? up.vertexCount : up.indices.size())), store_(contextBufferStore()), vbo_(vertexBuffer(up, store_)) {
    if (!up.deindexed) ibo_.emplace(indexBuffer(up.indices, store_));
    setLayout(vbo_->id(), ibo_ ? ibo_->id() : 0, withTangent);
  }
  // Draws `vbo` (Vertex records, `count` of them, as arrays), a buffer it does not own: the
  // compute method's, written by its setup (render/compute_setup.h).
  GpuMesh(GLuint vbo, std::size_t count, bool withTangent) : count_(GLsizei(count)) { setLayout(vbo, 0, withTangent); }
  ~GpuMesh() { glDeleteVertexArrays(1, &vao_); }
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void draw() const { drawTriangles(0, std::size_t(count_) / 3); }
  void drawTriangles(std::size_t first, std::size_t count) const {
    glBindVertexArray(vao_);
    if (indexed_)
      glDrawElements(GL_TRIANGLES, GLsizei(3 * count), GL_UNSIGNED_INT, reinterpret_cast<const void*>(3 * first * sizeof(std::uint32_t)));
    else glDrawArrays(GL_TRIANGLES, GLint(3 * first), GLsizei(3 * count));
  }

 private:
  void setLayout(GLuint vbo, GLuint ibo, bool withTangent) {
    glCreateVertexArrays(1, &vao_);
    const GLuint vao = vao_;
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
    indexed_ = ibo != 0;
    if (indexed_) glVertexArrayElementBuffer(vao, ibo);
    const auto attrib = [&](GLuint loc, GLint n, std::size_t offset, bool on) {
      if (on) {
        glEnableVertexArrayAttrib(vao, loc);
        glVertexArrayAttribFormat(vao, loc, n, GL_FLOAT, GL_FALSE, GLuint(offset));
        glVertexArrayAttribBinding(vao, loc, 0);
      } else {
        glDisableVertexArrayAttrib(vao, loc);
      }
    };
    attrib(kAttribPosition, 3, offsetof(Vertex, position), true);
    attrib(kAttribNormal, 3, offsetof(Vertex, normal), true);
    attrib(kAttribTexcoord, 2, offsetof(Vertex, texcoord), true);
    attrib(kAttribTangent, 4, offsetof(Vertex, tangent), withTangent);
  }
  GLsizei count_;
  BufferStore store_ = BufferStore::kMapped;
  std::optional<FilledBuffer> vbo_, ibo_;  // none where the buffers are another's (compute)
  GLuint vao_ = 0;
  bool indexed_ = false;
};

class GpuTexture {
 public:
  explicit GpuTexture(const ImageRGBA8& img) {
    glCreateTextures(GL_TEXTURE_2D, 1, &id_);
    glTextureStorage2D(id_, 1, GL_RGBA8, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(id_, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.data.data());
    // Bilinear, no mipmaps, repeat: the sampling rules the CPU reference reproduces.
    glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id_, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(id_, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }
  ~GpuTexture() { glDeleteTextures(1, &id_); }
  // One-channel float (the displacement height map): exact texelFetch, no filtering.
  explicit GpuTexture(const ImageF& h) {
    glCreateTextures(GL_TEXTURE_2D, 1, &id_);
    glTextureStorage2D(id_, 1, GL_R32F, h.width, h.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(id_, 0, 0, 0, h.width, h.height, GL_RED, GL_FLOAT, h.data.data());
    glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  GpuTexture(const GpuTexture&) = delete;
  GpuTexture& operator=(const GpuTexture&) = delete;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

// The displacement height map: one R32F level, read with texelFetch only
// (shaders/lib/displace.glsl weights the four texels itself), bound to unit kUnitHeightMap.
class HeightTexture {
 public:
  explicit HeightTexture(const ImageF& h) : texture_(h) {}
  void bind() const { glBindTextureUnit(kUnitHeightMap, texture_.id()); }

 private:
  GpuTexture texture_;
};

// Light 0's shadow map: a depth texture compared in the fragment stage (sampler2DShadow,
// GL_LINEAR: 2x2 percentage-closer filtering), clamped to a border of depth 1 (lit).
class ShadowMap {
 public:
  static constexpr int kSize = 2048;
  ShadowMap() {
    glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
    glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, kSize, kSize);
    glTextureParameteri(depth_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(depth_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(depth_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTextureParameteri(depth_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glTextureParameterfv(depth_, GL_TEXTURE_BORDER_COLOR, border);
    glTextureParameteri(depth_, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(depth_, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glCreateFramebuffers(1, &fbo_);
    glNamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
    glNamedFramebufferDrawBuffer(fbo_, GL_NONE);
    glNamedFramebufferReadBuffer(fbo_, GL_NONE);
  }
  ~ShadowMap() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &depth_);
  }
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;
  bool complete() const { return glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE; }
  GLuint fbo() const { return fbo_; }
  void bind() const { glBindTextureUnit(kUnitShadowMap, depth_); }

 private:
  GLuint depth_ = 0, fbo_ = 0;
};

namespace {

void setVec3(GLint loc, glm::vec3 v) {
  if (loc >= 0) glUniform3fv(loc, 1, glm::value_ptr(v));
}

std::string glString(GLenum e) {
  const GLubyte* s = glGetString(e);
  return s ? reinterpret_cast<const char*>(s) : "(null)";
}

}  // namespace

// Textures of every material, uploaded once per pass.
struct SceneTextures {
  std::vector<std::unique_ptr<GpuTexture>> normalMaps, baseColors;
  std::unique_ptr<HeightTexture> height;  // only for a vertex stage that displaces
  GLuint cube = 0;
  SceneTextures(const Scene& scene, bool displaceOnGpu) {
    if (displaceOnGpu && scene.displacement) height = std::make_unique<HeightTexture>(*scene.displacement->height);
    for (const Material& m : scene.materials) {
      normalMaps.push_back((scene.features & kFeatureNormalMap) ? std::make_unique<GpuTexture>(*m.normalMap) : nullptr);
      baseColors.push_back((scene.features & kFeatureBaseTexture) ? std::make_unique<GpuTexture>(*m.baseColor) : nullptr);
    }
    if ((scene.features & kFeatureCubeNormalize) && scene.normalizeCube) {
      const std::vector<ImageRGBA8>& faces = *scene.normalizeCube;
      glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
      glTextureStorage2D(cube, 1, GL_RGBA8, faces[0].width, faces[0].height);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      for (int f = 0; f < 6; ++f)
        glTextureSubImage3D(cube, 0, 0, 0, f, faces[0].width, faces[0].height, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                            faces[std::size_t(f)].data.data());
      glTextureParameteri(cube, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(cube, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(cube, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTextureParameteri(cube, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
  }
  ~SceneTextures() {
    if (cube) glDeleteTextures(1, &cube);
  }
  SceneTextures(const SceneTextures&) = delete;
  SceneTextures& operator=(const SceneTextures&) = delete;
  void bind(int material) const {
    if (normalMaps[std::size_t(material)]) glBindTextureUnit(kUnitNormalMap, normalMaps[std::size_t(material)]->id());
    if (baseColors[std::size_t(material)]) glBindTextureUnit(kUnitBaseColor, baseColors[std::size_t(material)]->id());
    if (cube) glBindTextureUnit(kUnitNormalizeCube, cube);
    if (height) height->bind();
  }
};

// Uniforms shared by every draw of a pass, then those of one draw (only those the
// variant kept: a location of -1 is a feature the scene left out).
namespace {

void setSceneUniforms(const Program& p, const Scene& scene) {
  std::vector<glm::vec3> lightColors;
  for (const Light& l : scene.lights) lightColors.push_back(l.color);
  if (GLint loc = p.uniform("u_lightColor"); loc >= 0) glUniform3fv(loc, GLsizei(lightColors.size()), glm::value_ptr(lightColors[0]));
  if (GLint loc = p.uniform("u_ambient"); loc >= 0) glUniform1f(loc, scene.ambient);
}

// Clip space [-1,1] to texture space [0,1], for the shadow-map lookup.
const glm::mat4 kClipToTexture = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));

// The vertex stage's surface uniforms: the draw's displacement and placement when it
// draws the scene's own mesh (`onGpu`), else none (0 and the identity are exact).
void setSurfaceUniforms(const Program& p, const Scene& scene, const Draw& d, bool onGpu) {
  if (GLint loc = p.uniform("u_displaceAmount"); loc >= 0) glUniform1f(loc, onGpu ? scene.displacement->amount : 0.0f);
  const glm::mat4 placement = onGpu ? d.placement : glm::mat4(1.0f);
  if (GLint loc = p.uniform("u_placement"); loc >= 0) glUniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(placement));
  if (GLint loc = p.uniform("u_placementNormal"); loc >= 0) {
    const glm::mat3 nm = placementNormalMatrix(placement);
    glUniformMatrix3fv(loc, 1, GL_FALSE, glm::value_ptr(nm));
  }
}

void setDrawUniforms(const Program& p, const Scene& scene, const Draw& d, const glm::mat4& viewProj, bool onGpu) {
  const Material& mat = scene.materials[std::size_t(d.material)];
  const glm::mat4 mvp = viewProj * d.model;
  glUniformMatrix4fv(p.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  setSurfaceUniforms(p, scene, d, onGpu);
  if (GLint loc = p.uniform("u_shadowMvp"); loc >= 0) {
    const glm::mat4 shadowMvp = kClipToTexture * shadowViewProjection(scene) * d.model;
    glUniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(shadowMvp));
  }
  const ObjectSpacePoints pts = objectSpacePoints(scene, d);
  setVec3(p.uniform("u_eyePosObj"), pts.eye);
  if (GLint loc = p.uniform("u_lightPosObj"); loc >= 0) glUniform3fv(loc, GLsizei(scene.lights.size()), glm::value_ptr(pts.lights[0]));
  setVec3(p.uniform("u_baseTint"), mat.baseTint);
  setVec3(p.uniform("u_specular"), mat.specular);
  if (GLint loc = p.uniform("u_shininess"); loc >= 0) glUniform1f(loc, mat.shininess);
}

void beginPass(const FloatTarget& target, int width, int height, const Program& p) {
  glBindFramebuffer(GL_FRAMEBUFFER, target.fbo());
  glViewport(0, 0, width, height);
  glClearColor(kClearColor.r, kClearColor.g, kClearColor.b, kClearColor.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glUseProgram(p.id);
}

// The geometry a compute setup depends on beyond the mesh: the scene's displacement and
// the draw's placement.
struct GeometryKey {
  float amount = 0;
  const ImageF* height = nullptr;
  glm::mat4 placement{1.0f};
  GeometryKey(const Scene& scene, const Draw& d)
      : amount(scene.displacement ? scene.displacement->amount : 0.0f),
        height(scene.displacement ? scene.displacement->height.get() : nullptr),
        placement(d.placement) {}
  bool operator==(const GeometryKey&) const = default;
};

// One draw of the compute method: its setup, the mesh that draws the setup's buffers as the
// cpu path's, and the geometry the setup last ran with.
// Triangles per chunk of a frame capture (streamCapture, streamComputed): the record
// buffer stays small on million-triangle meshes (65,536 * 3 corners * the record's floats).
constexpr std::size_t kCaptureChunk = 65536;

struct ComputedDraw {
  ComputeSetup setup;
  GpuMesh mesh;
  GeometryKey ranWith;
  std::size_t runs = 0;
  ComputedDraw(const MeshUpload& own, const Scene& scene, const Draw& d)
      : setup(vertexBuffer(own, contextBufferStore()), indexBuffer(own.indices, contextBufferStore()), own.indices.size(),
              contextBufferStore()),
        mesh(setup.cornerVertices(), setup.cornerCount(), true),
        ranWith(scene, d) {}
  // Runs `p` (kComputeFrames) for the draw; the height map, where displaced, is bound by the caller.
  // `capture`, `first`, `count`: ComputeSetup::run's.
  void run(const Program& p, const Scene& scene, const Draw& d, GLuint capture = 0, std::size_t first = 0, std::size_t count = SIZE_MAX) {
    glUseProgram(p.id);
    setSurfaceUniforms(p, scene, d, true);
    const ObjectSpacePoints pts = objectSpacePoints(scene, d);  // for the capture record's view and light vectors
    setVec3(p.uniform("u_eyePosObj"), pts.eye);
    if (GLint loc = p.uniform("u_lightPosObj"); loc >= 0) glUniform3fv(loc, GLsizei(scene.lights.size()), glm::value_ptr(pts.lights[0]));
    setup.run(p, capture, first, count);
    ranWith = GeometryKey(scene, d);
    ++runs;
  }
};

// The compute method's setup program for `scene`: the surface bits and the light count.
VariantKey computeKey(const Scene& scene, const SetupOptions& setup, bool capture) {
  const std::uint32_t bits = scene.features & (kFeatureDisplace | kFeaturePlacement | (7u << kLightCountShift));
  return {
      Setup::kComputeFrames, bits, capture, Fault::kNone, setup.formulation == Formulation::kNaive, 0, method(Path::kCompute).convention};
}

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
  std::vector<std::unique_ptr<GpuMesh>> owned;  // the gs paths share one per mesh, the others have one per draw
  std::vector<const GpuMesh*> meshes;           // one per draw
  std::vector<bool> onGpu;                      // per draw: gpuSurface()
  glm::mat4 viewProj{1.0f};
  const Program* shadowProgram = nullptr;  // set when the scene asks for shadows
  std::unique_ptr<ShadowMap> shadow;
  const Program* computeProgram = nullptr;              // the compute method's setup (kComputeFrames)
  std::vector<std::unique_ptr<ComputedDraw>> computed;  // compute: per draw, null for a draw without bump mapping
  bool computeOnce = false;                             // SetupOptions::computeOnce
  mutable const ImageF* heightUploaded = nullptr;       // the height map `textures` holds (compute)
  void drawShadowPass() const;
  void rerunChangedSetups() const;
};

// The compute method's setups whose geometry changed since they ran: run again, with the
// height map uploaded again where the scene now holds another.
void PreparedPass::Impl::rerunChangedSetups() const {
  for (std::size_t d = 0; d < computed.size(); ++d) {
    const Draw& draw = scene->draws[d];
    if (!computed[d] || computed[d]->ranWith == GeometryKey(*scene, draw)) continue;
    if (scene->displacement && heightUploaded != scene->displacement->height.get()) {
      textures->height = std::make_unique<HeightTexture>(*scene->displacement->height);
      heightUploaded = scene->displacement->height.get();
    }
    if (textures->height) textures->height->bind();
    computed[d]->run(*computeProgram, *scene, draw);
  }
}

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
    setSurfaceUniforms(p, *i.scene, draw, i.onGpu[d]);
    i.textures->bind(draw.material);
    i.meshes[d]->draw();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

PreparedPass::PreparedPass() : impl_(std::make_unique<Impl>()) {}
PreparedPass::~PreparedPass() = default;

void PreparedPass::draw() const {
  const Impl& i = *impl_;
  if (i.computeProgram && !i.computeOnce) i.rerunChangedSetups();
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
      setDrawUniforms(*p, *i.scene, draw, i.viewProj, i.onGpu[d]);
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

std::size_t PreparedPass::computeRuns() const {
  std::size_t n = 0;
  for (const auto& c : impl_->computed) n += c ? c->runs : 0;
  return n;
}

std::vector<ComputedCorner> PreparedPass::computedCorners(std::size_t draw) const {
  if (draw >= impl_->computed.size() || !impl_->computed[draw]) return {};
  return impl_->computed[draw]->setup.corners();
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
  const bool compute = method(path).stage == SetupStage::kCompute;
  if (compute) {
    Result<const Program*> cp = programs_.get(computeKey(scene, setup, false));
    if (!cp.isOk()) return cp.status();
    i.computeProgram = cp.value();
    i.computeOnce = setup.computeOnce;
    i.heightUploaded = scene.displacement ? scene.displacement->height.get() : nullptr;
  }
  if (scene.features & kFeatureShadow) {
    const std::uint32_t surface = usesGeometryStage(path) ? (scene.features & (kFeatureDisplace | kFeaturePlacement)) : 0u;
    Result<const Program*> sp = programs_.get({Setup::kShadowDepth, surface});
    if (!sp.isOk()) return sp.status();
    i.shadowProgram = sp.value();
    i.shadow = std::make_unique<ShadowMap>();
    if (!i.shadow->complete()) return makeError(ErrorCode::kGlError, "shadow-map framebuffer is incomplete");
  }
  std::map<int, const GpuMesh*> shared;  // by mesh index: the gs paths' placement is a uniform
  for (const Draw& d : scene.draws) {
    i.onGpu.push_back(gpuSurface(path, d));
    if (!d.bump && !i.flatProgram) {
      Result<const Program*> fp = programs_.get({Setup::kAttribute, drawFeatures(scene, d)});
      if (!fp.isOk()) return fp.status();
      i.flatProgram = fp.value();
    }
    if (compute && d.bump) {  // its setup runs below, once every draw's buffers exist
      i.computed.push_back(std::make_unique<ComputedDraw>(ownMesh(scene, d), scene, d));
      i.meshes.push_back(&i.computed.back()->mesh);
      continue;
    }
    if (compute) i.computed.emplace_back();
    if (i.onGpu.back())
      if (auto it = shared.find(d.mesh); it != shared.end()) {
        i.meshes.push_back(it->second);
        continue;
      }
    i.owned.push_back(std::make_unique<GpuMesh>(meshFor(scene, d, path, setup.formulation), usesTangentAttribute(path) || !d.bump));
    i.meshes.push_back(i.owned.back().get());
    if (i.onGpu.back()) shared[d.mesh] = i.meshes.back();
  }
  if (compute) {  // glFinish-bounded: llvmpipe's GL_TIME_ELAPSED reports 0 for compute dispatches
    glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    if (i.textures->height) i.textures->height->bind();
    for (std::size_t d = 0; d < scene.draws.size(); ++d)
      if (i.computed[d]) i.computed[d]->run(*i.computeProgram, scene, scene.draws[d]);
    glFinish();
    pass->computeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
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
    setDrawUniforms(p, scene, d, viewProj, true);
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
