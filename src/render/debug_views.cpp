#include "render/debug_views.h"

#include <cmath>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include <gsbump/core/shared_defs.h>
#include "render/gl_program.h"
#include "render/scene_textures.h"
#include "verify/reference_shading.h"
#include "verify/shading.h"

namespace gsb {
namespace {

Result<GLuint> link(const std::vector<StageSpec>& stages, const std::string& what) {
  return buildProgram(stages, "debug view '" + what + "'");
}

Status glErrors(const char* where) {
  std::string codes;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) codes += (codes.empty() ? "" : ", ") + std::to_string(e);
  if (codes.empty()) return Status::ok();
  return makeError(ErrorCode::kGlError, std::string(where) + ": glGetError reported " + codes);
}

// Indexed P, N, uv: what passthrough.vert reads (kAttribPosition, kAttribNormal, kAttribTexcoord).
struct DebugMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
  explicit DebugMesh(const Mesh& m) {
    std::vector<float> v;
    v.reserve(m.vertexCount() * 8);
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
      const glm::vec3 p = m.positions[i], n = m.normals[i];
      const glm::vec2 t = m.texcoords[i];
      v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y});
    }
    count = GLsizei(m.indices.size());
    glCreateVertexArrays(1, &vao);
    glCreateBuffers(1, &vbo);
    glCreateBuffers(1, &ibo);
    glNamedBufferStorage(vbo, GLsizeiptr(v.size() * sizeof(float)), v.data(), 0);
    glNamedBufferStorage(ibo, GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(), 0);
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, 8 * sizeof(float));
    glVertexArrayElementBuffer(vao, ibo);
    const GLuint locations[3] = {kAttribPosition, kAttribNormal, kAttribTexcoord};
    const GLint sizes[3] = {3, 3, 2};
    const GLuint offsets[3] = {0, 3 * sizeof(float), 6 * sizeof(float)};
    for (int i = 0; i < 3; ++i) {
      glEnableVertexArrayAttrib(vao, locations[i]);
      glVertexArrayAttribFormat(vao, locations[i], sizes[i], GL_FLOAT, GL_FALSE, offsets[i]);
      glVertexArrayAttribBinding(vao, locations[i], 0);
    }
  }
  ~DebugMesh() {
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &ibo);
  }
  DebugMesh(const DebugMesh&) = delete;
  DebugMesh& operator=(const DebugMesh&) = delete;
  void draw() const {
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  }
};

}  // namespace

std::string noFrameView(Path p) {
  return "debug views: '" + std::string(pathName(p)) + "' has no per-triangle frame to show (" + std::string(method(p).summary) + ")";
}

DebugViews::~DebugViews() {
  for (auto& [k, p] : programs_) glDeleteProgram(p);
}

Result<GLuint> DebugViews::program(bool lines, FrameConvention frame, bool normalMap) {
  const int key = int(lines) | int(normalMap) << 1 | int(frame) << 2;
  if (auto it = programs_.find(key); it != programs_.end()) return it->second;
  const std::vector<std::string> common = {"GSB_LIGHT_COUNT 1"};
  std::vector<std::string> geom = common, frag = common;
  geom.push_back(frameKernelDefine(frame));
  if (normalMap) frag.push_back("GSB_NORMAL_MAP");
  Result<GLuint> p = link({{GL_VERTEX_SHADER, "passthrough.vert", common},
                           {GL_GEOMETRY_SHADER, lines ? "debug_frame_lines.geom" : "debug_frame.geom", geom},
                           {GL_FRAGMENT_SHADER, lines ? "debug_lines.frag" : "debug_view.frag", frag}},
                          lines ? "debug frame lines" : "debug view");
  if (!p.isOk()) return p.status();
  programs_[key] = p.value();
  return p.value();
}

Result<ImageF> DebugViews::render(const Scene& scene, DebugView view, Path framePath, int width, int height) {
  // The views build their frames from the scene's meshes as they are: a placed scene is
  // shown through its CPU-placed surface (the same floats the gs vertex stage makes).
  if (scene.features & kFeaturePlacement) return render(surfaceScene(scene), view, framePath, width, height);
  const std::optional<Path> shown = method(framePath).frameShownAs;
  if (!shown) return makeError(ErrorCode::kUsage, noFrameView(framePath));
  const FrameConvention frame = method(*shown).convention;  // a geometry-stage method's (frameShownAs, core/path.h)
  const bool normalMap = (scene.features & kFeatureNormalMap) != 0;
  Result<GLuint> surface = program(false, frame, normalMap);
  if (!surface.isOk()) return surface.status();
  Result<GLuint> lines = view == DebugView::kTangentFrames ? program(true, frame, normalMap) : Result<GLuint>(GLuint(0));
  if (!lines.isOk()) return lines.status();
  FloatTarget target(width, height, GL_RGBA32F);
  if (!target.complete()) return makeError(ErrorCode::kGlError, "debug view: RGBA32F framebuffer is incomplete");
  // The shading passes' textures and sampling state (bilinear, no mipmaps, repeat).
  std::vector<std::unique_ptr<GpuTexture>> textures;
  for (const Material& m : scene.materials)
    textures.push_back(normalMap && m.normalMap ? std::make_unique<GpuTexture>(*m.normalMap) : nullptr);
  std::vector<std::unique_ptr<DebugMesh>> meshes;
  for (const Mesh& m : scene.meshes) meshes.push_back(std::make_unique<DebugMesh>(m));

  glBindFramebuffer(GL_FRAMEBUFFER, target.fbo());
  glViewport(0, 0, width, height);
  if (view == DebugView::kFallbackMask) glClearColor(0, 0, 0, 0);
  else glClearColor(kClearColor.r, kClearColor.g, kClearColor.b, kClearColor.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const glm::mat4 viewProj = viewProjection(scene, width, height);
  const int mode = view == DebugView::kNormalMap ? 0 : view == DebugView::kHandedness ? 1 : view == DebugView::kFallbackMask ? 2 : 3;
  // The surface pass, then (frames) the lines over it: the surface is pushed back a
  // little so that lines lying on it pass the depth test.
  if (view == DebugView::kTangentFrames) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
  }
  glUseProgram(surface.value());
  glUniform1i(glGetUniformLocation(surface.value(), "u_mode"), mode);
  for (const Draw& d : scene.draws) {
    glUniformMatrix4fv(glGetUniformLocation(surface.value(), "u_mvp"), 1, GL_FALSE, glm::value_ptr(viewProj * d.model));
    const ObjectSpacePoints pts = objectSpacePoints(scene, d);
    glUniform3fv(glGetUniformLocation(surface.value(), "u_lightPosObj0"), 1, glm::value_ptr(pts.lights[0]));
    if (textures[std::size_t(d.material)]) glBindTextureUnit(kUnitNormalMap, textures[std::size_t(d.material)]->id());
    meshes[std::size_t(d.mesh)]->draw();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (view == DebugView::kTangentFrames) {
    glUseProgram(lines.value());
    glDepthFunc(GL_LEQUAL);
    const GLint scale = glGetUniformLocation(lines.value(), "u_lineScale");
    glUniform1f(scale, 0.9f);
    for (const Draw& d : scene.draws) {
      glUniformMatrix4fv(glGetUniformLocation(lines.value(), "u_mvp"), 1, GL_FALSE, glm::value_ptr(viewProj * d.model));
      meshes[std::size_t(d.mesh)]->draw();
    }
  }
  ImageF out(width, height, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, out.data.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  if (Status st = glErrors("debug view"); !st) return st;
  return out;
}

FallbackOverlay fallbackOverlay(const ImageF& shaded, const ImageF& mask) {
  FallbackOverlay o;
  o.image = ImageF(shaded.width, shaded.height, 4);
  const std::size_t n = std::size_t(shaded.width) * shaded.height;
  for (std::size_t p = 0; p < n; ++p) {
    const float* s = &shaded.data[4 * p];
    const float* m = &mask.data[4 * p];
    float* d = &o.image.data[4 * p];
    const bool finite = std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]) && std::isfinite(s[3]);
    if (!finite) {
      d[0] = 1, d[1] = 0, d[2] = 1;
      ++o.nonFinitePixels;
    } else if (m[3] > 0.5f) {
      d[0] = m[0], d[1] = m[1], d[2] = m[2];
      ++o.flaggedPixels;
    } else {
      const float luma = 0.2126f * s[0] + 0.7152f * s[1] + 0.0722f * s[2];
      d[0] = d[1] = d[2] = 0.45f * luma;
    }
    d[3] = 1;
  }
  return o;
}

// ------------------------------------------------------------------ the built-in font
// 3x5 pixels per glyph: five octal digits, the top row first, each digit a row of three
// pixels (4 = left, 2 = middle, 1 = right). Printable ASCII from ' ' to '~'; lower case
// letters reuse the upper case glyphs.
namespace {
const char* const kFont[95] = {
    "00000", "22202", "55000", "57575", "36362", "51245", "25257", "22000",  //  !"#$%&'
    "12221", "42224", "05250", "02720", "00024", "00700", "00002", "11244",  // ()*+,-./
    "75557", "26227", "71747", "71717", "55711", "74717", "74757", "71111",  // 01234567
    "75757", "75717", "02020", "02024", "12421", "07070", "42124", "71202",  // 89:;<=>?
    "25543", "25755", "65656", "34443", "65556", "74647", "74644", "34553",  // @ABCDEFG
    "55755", "72227", "11153", "55655", "44447", "57555", "65555", "25552",  // HIJKLMNO
    "65644", "25573", "65655", "34216", "72222", "55557", "55552", "55575",  // PQRSTUVW
    "55255", "55222", "71247", "64446", "44211", "31113", "25000", "00007",  // XYZ[\]^_
    "42000", "25755", "65656", "34443", "65556", "74647", "74644", "34553",  // `abcdefg
    "55755", "72227", "11153", "55655", "44447", "57555", "65555", "25552",  // hijklmno
    "65644", "25573", "65655", "34216", "72222", "55557", "55552", "55575",  // pqrstuvw
    "55255", "55222", "71247", "32623", "22222", "62326", "03600",           // xyz{|}~
};
}  // namespace

const char* glyphRows(char c) {
  if (c < ' ' || c > '~') c = '?';
  return kFont[c - ' '];
}

// ------------------------------------------------------------------ the window presenter
ScreenPresenter::~ScreenPresenter() {
  if (imageProgram_) glDeleteProgram(imageProgram_);
  if (overlayProgram_) glDeleteProgram(overlayProgram_);
  if (texture_) glDeleteTextures(1, &texture_);
  if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
  if (overlayVao_) glDeleteVertexArrays(1, &overlayVao_);
  if (overlayVbo_) glDeleteBuffers(1, &overlayVbo_);
}

Status ScreenPresenter::init() {
  Result<GLuint> img = link({{GL_VERTEX_SHADER, "debug_present.vert", {}}, {GL_FRAGMENT_SHADER, "debug_present.frag", {}}}, "present");
  if (!img.isOk()) return img.status();
  imageProgram_ = img.value();
  Result<GLuint> ov = link({{GL_VERTEX_SHADER, "debug_overlay.vert", {}}, {GL_FRAGMENT_SHADER, "debug_overlay.frag", {}}}, "overlay");
  if (!ov.isOk()) return ov.status();
  overlayProgram_ = ov.value();
  glCreateVertexArrays(1, &emptyVao_);
  glCreateVertexArrays(1, &overlayVao_);
  glCreateBuffers(1, &overlayVbo_);
  glVertexArrayVertexBuffer(overlayVao_, 0, overlayVbo_, 0, 6 * sizeof(float));
  glEnableVertexArrayAttrib(overlayVao_, 0);
  glVertexArrayAttribFormat(overlayVao_, 0, 2, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(overlayVao_, 0, 0);
  glEnableVertexArrayAttrib(overlayVao_, 1);
  glVertexArrayAttribFormat(overlayVao_, 1, 4, GL_FLOAT, GL_FALSE, 2 * sizeof(float));
  glVertexArrayAttribBinding(overlayVao_, 1, 0);
  return glErrors("presenter setup");
}

void ScreenPresenter::drawImage(const ImageF& image, int fbWidth, int fbHeight) {
  if (!texture_ || texWidth_ != image.width || texHeight_ != image.height) {
    if (texture_) glDeleteTextures(1, &texture_);
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_RGBA32F, image.width, image.height);
    glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(texture_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    texWidth_ = image.width, texHeight_ = image.height;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture_, 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, image.data.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbWidth, fbHeight);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(imageProgram_);
  glBindTextureUnit(kUnitPresentImage, texture_);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glUseProgram(0);
}

void ScreenPresenter::drawText(const std::vector<std::string>& lines, int fbWidth, int fbHeight, int scale) {
  if (lines.empty()) return;
  std::vector<float> v;
  const auto quad = [&](float x0, float y0, float x1, float y1, glm::vec4 c) {
    const float pts[6][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
    for (const auto& p : pts) v.insert(v.end(), {p[0], p[1], c.r, c.g, c.b, c.a});
  };
  const float cellW = float((kGlyphWidth + 1) * scale), cellH = float((kGlyphHeight + 2) * scale), pad = float(2 * scale);
  std::size_t longest = 0;
  for (const std::string& l : lines) longest = std::max(longest, l.size());
  quad(0, 0, pad * 2 + cellW * float(longest), pad * 2 + cellH * float(lines.size()), {0.0f, 0.0f, 0.0f, 0.6f});
  for (std::size_t row = 0; row < lines.size(); ++row)
    for (std::size_t col = 0; col < lines[row].size(); ++col) {
      const char* g = glyphRows(lines[row][col]);
      const float ox = pad + cellW * float(col), oy = pad + cellH * float(row);
      for (int y = 0; y < kGlyphHeight; ++y)
        for (int x = 0; x < kGlyphWidth; ++x)
          if ((g[y] - '0') & (4 >> x))
            quad(ox + float(x * scale), oy + float(y * scale), ox + float((x + 1) * scale), oy + float((y + 1) * scale),
                 {1.0f, 1.0f, 0.85f, 1.0f});
    }
  glNamedBufferData(overlayVbo_, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbWidth, fbHeight);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(overlayProgram_);
  glUniform2f(glGetUniformLocation(overlayProgram_, "u_viewport"), float(fbWidth), float(fbHeight));
  glBindVertexArray(overlayVao_);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(v.size() / 6));
  glDisable(GL_BLEND);
  glUseProgram(0);
}

ImageF ScreenPresenter::readBackBuffer(int fbWidth, int fbHeight) const {
  ImageF out(fbWidth, fbHeight, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, fbWidth, fbHeight, GL_RGBA, GL_FLOAT, out.data.data());
  return out;
}

}  // namespace gsb
