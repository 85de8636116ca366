// gsbump_integrate MESH OUT.png
//
// How an engine adopts gsbump's geometry-shader tangent setup: this program owns its GL context
// (EGL, headless), its buffers, its programs and its draw calls; from gsbump it takes only the
// mesh loader (gsbump::io) and the setup shaders (gsb::setupStageSource, the kit installed
// under share/gsbump/shaders). It draws MESH at 256x256 with the camera, light and material that
// `gsbump render --mesh MESH --path gs --size 256x256` uses by default, and writes OUT.png.
//
// What it leaves out, and says so: parts placed by a glTF node other than the identity, a
// material without a normal map (gsbump render draws its brick map there), normalTexture.scale
// other than 1, base-colour textures. It refuses such a file with exit 2 rather than draw a
// different picture.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <gsbump/core/shader_kit.h>
#include <gsbump/core/shared_defs.h>
#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/obj_loader.h>

namespace {

int fail(const std::string& what, int code = 1) {
  std::fprintf(stderr, "gsbump_integrate: %s\n", what.c_str());
  return code;
}

// A headless GL 4.5 core context: Mesa's surfaceless platform where EGL has it, else the default display.
bool makeContext(std::string& error) {
  EGLDisplay display = EGL_NO_DISPLAY;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (clientExtensions && std::string(clientExtensions).find("EGL_MESA_platform_surfaceless") != std::string::npos && getPlatformDisplay)
    display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) return error = "no EGL display", false;
  if (!eglBindAPI(EGL_OPENGL_API)) return error = "eglBindAPI(EGL_OPENGL_API) failed", false;
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0) {
    // Mesa's surfaceless platform has no configs; a context without one draws into framebuffer objects.
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!extensions || std::string(extensions).find("EGL_KHR_no_config_context") == std::string::npos)
      return error = "no EGL config for desktop GL", false;
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint contextAttribs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (context == EGL_NO_CONTEXT) return error = "no GL 4.5 core context", false;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) return error = "eglMakeCurrent without a surface failed", false;
  return true;
}

GLuint compile(GLenum type, const gsb::StageSource& source, std::string& error) {
  std::vector<const char*> strings;
  for (const std::string& s : source.strings) strings.push_back(s.c_str());
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, GLsizei(strings.size()), strings.data(), nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = source.files[0] + ": " + log;  // source-string n of the log is source.files[n]
    return 0;
  }
  return shader;
}

// The setup program of method gs for these feature bits: the kit's three stages, as gsbump builds them.
GLuint setupProgram(std::uint32_t features, std::string& error) {
  const GLuint program = glCreateProgram();
  const std::pair<gsb::ShaderStage, GLenum> stages[] = {{gsb::ShaderStage::kVertex, GL_VERTEX_SHADER},
                                                        {gsb::ShaderStage::kGeometry, GL_GEOMETRY_SHADER},
                                                        {gsb::ShaderStage::kFragment, GL_FRAGMENT_SHADER}};
  for (const auto& [stage, type] : stages) {
    gsb::Result<gsb::StageSource> source = gsb::setupStageSource(gsb::Path::kGs, stage, features);
    if (!source.isOk()) return error = source.status().message, 0;
    const GLuint shader = compile(type, source.value(), error);
    if (!shader) return 0;
    glAttachShader(program, shader);
  }
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) return error = "link failed", 0;
  return program;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: gsbump_integrate MESH OUT.png", 2);
  const std::string file = argv[1];
  const std::string ext = file.size() > 4 ? file.substr(file.size() - 4) : "";
  gsb::Result<gsb::io::LoadedAsset> asset = ext == ".obj" ? gsb::io::loadObj(file) : gsb::io::loadGltf(file);
  if (!asset.isOk()) return fail(asset.status().message, 2);
  for (const std::string& w : asset->warnings) std::fprintf(stderr, "%s\n", w.c_str());

  // What this example draws, and what it refuses rather than draw a different picture from gsbump render's.
  for (const gsb::io::LoadedInstance& inst : gsb::io::instancesOf(asset.value()))
    if (inst.world != glm::dmat4(1.0)) return fail(file + ": " + inst.node + " places its part; this example draws unplaced parts only", 2);
  for (const gsb::io::LoadedPart& p : asset->parts) {
    const gsb::io::LoadedMaterial* m = p.material >= 0 ? &asset->materials[std::size_t(p.material)] : nullptr;
    if (!p.hasTexcoords || !m || !m->normalMap || m->normalScale != 1.0f || m->baseColor)
      return fail(file + ": part '" + p.name + "' needs texcoords and a material with a normal map of scale 1 and no base texture", 2);
  }

  // gsbump render's default view of a mesh file: framed to the bounds from +Z, slightly above and to the
  // right, at 2.6 bounding radii; one light beside the camera; ambient 0.1; Blinn-Phong 0.25, shininess 32.
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const gsb::io::LoadedPart& p : asset->parts)
    for (const glm::vec3& v : p.mesh.positions) lo = glm::min(lo, glm::dvec3(v)), hi = glm::max(hi, glm::dvec3(v));
  const glm::dvec3 centre = (lo + hi) * 0.5;
  double radius = glm::length(hi - lo) * 0.5;
  if (!(radius > 0) || !std::isfinite(radius)) radius = 1;
  const glm::vec3 eye(centre + glm::normalize(glm::dvec3(0.35, 0.45, 1.0)) * (2.6 * radius));
  const glm::vec3 light(centre + glm::dvec3(1.2, 1.6, 2.4) * radius), lightColor(1.0f, 1.0f, 0.97f);
  const int width = 256, height = 256;
  const glm::mat4 viewProj = glm::perspective(glm::radians(45.0f), float(width) / float(height), float(0.05 * radius),
                                              float(10.0 * radius)) *
                             glm::lookAt(eye, glm::vec3(centre), glm::vec3(0, 1, 0));

  std::string error;
  if (!makeContext(error)) return fail(error, 3);
  const std::uint32_t features = gsb::kFeatureNormalMap | gsb::kFeatureSpecular | gsb::lightCountBits(1);
  const GLuint program = setupProgram(features, error);
  if (!program) return fail(error);

  GLuint fbo, color, depth;
  glCreateFramebuffers(1, &fbo);
  glCreateRenderbuffers(1, &color);
  glCreateRenderbuffers(1, &depth);
  glNamedRenderbufferStorage(color, GL_RGBA32F, width, height);
  glNamedRenderbufferStorage(depth, GL_DEPTH_COMPONENT24, width, height);
  glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glNamedFramebufferRenderbuffer(fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, width, height);
  glClearColor(0.02f, 0.02f, 0.03f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(program);
  // The contract of the setup stages (docs/shader-kit.md): object-space eye and lights (this model matrix
  // is the identity), the light colours, ambient, the material, the normal map on kUnitNormalMap.
  glUniformMatrix4fv(glGetUniformLocation(program, "u_mvp"), 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform3fv(glGetUniformLocation(program, "u_eyePosObj"), 1, glm::value_ptr(eye));
  glUniform3fv(glGetUniformLocation(program, "u_lightPosObj"), 1, glm::value_ptr(light));
  glUniform3fv(glGetUniformLocation(program, "u_lightColor"), 1, glm::value_ptr(lightColor));
  glUniform1f(glGetUniformLocation(program, "u_ambient"), 0.1f);
  glUniform3f(glGetUniformLocation(program, "u_specular"), 0.25f, 0.25f, 0.25f);
  glUniform1f(glGetUniformLocation(program, "u_shininess"), 32.0f);

  for (const gsb::io::LoadedPart& p : asset->parts) {
    const gsb::io::LoadedMaterial& m = asset->materials[std::size_t(p.material)];
    glUniform3fv(glGetUniformLocation(program, "u_baseTint"), 1, glm::value_ptr(glm::vec3(m.baseColorFactor)));
    // Positions, normals and texcoords only: the geometry stage builds the frame, no tangent is uploaded.
    GLuint vao, buffers[4];
    glCreateVertexArrays(1, &vao);
    glCreateBuffers(4, buffers);
    const gsb::Mesh& mesh = p.mesh;
    glNamedBufferStorage(buffers[0], GLsizeiptr(mesh.positions.size() * sizeof(glm::vec3)), mesh.positions.data(), 0);
    glNamedBufferStorage(buffers[1], GLsizeiptr(mesh.normals.size() * sizeof(glm::vec3)), mesh.normals.data(), 0);
    glNamedBufferStorage(buffers[2], GLsizeiptr(mesh.texcoords.size() * sizeof(glm::vec2)), mesh.texcoords.data(), 0);
    glNamedBufferStorage(buffers[3], GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(), 0);
    const std::pair<GLuint, GLint> attribs[] = {{gsb::kAttribPosition, 3}, {gsb::kAttribNormal, 3}, {gsb::kAttribTexcoord, 2}};
    for (int i = 0; i < 3; ++i) {
      const auto [location, size] = attribs[i];
      glVertexArrayVertexBuffer(vao, location, buffers[i], 0, GLsizei(size * sizeof(float)));
      glVertexArrayAttribFormat(vao, location, size, GL_FLOAT, GL_FALSE, 0);
      glVertexArrayAttribBinding(vao, location, location);
      glEnableVertexArrayAttrib(vao, location);
    }
    glVertexArrayElementBuffer(vao, buffers[3]);
    // The normal map as gsbump samples it: RGBA8, bilinear, no mipmaps, repeat; images are bottom row first.
    const gsb::ImageRGBA8& img = *m.normalMap->image;
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, GL_RGBA8, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.data.data());
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTextureUnit(gsb::kUnitNormalMap, texture);
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
  }
  if (GLenum e = glGetError(); e != GL_NO_ERROR) return fail("GL error " + std::to_string(e));

  // Read back in float and round to 8 bits as gsbump does (round(clamp(x) * 255)), top row first for the PNG.
  std::vector<float> pixels(std::size_t(width) * height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
  std::vector<unsigned char> png(pixels.size());
  for (int y = 0; y < height; ++y)
    for (int i = 0; i < width * 4; ++i) {
      const float v = pixels[std::size_t(height - 1 - y) * width * 4 + std::size_t(i)];
      png[std::size_t(y) * width * 4 + std::size_t(i)] = (unsigned char)std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f);
    }
  if (!stbi_write_png(argv[2], width, height, 4, png.data(), width * 4)) return fail(std::string("could not write ") + argv[2]);
  std::printf("%s: %zu parts, %zu triangles drawn with gs's geometry-stage setup into %s\n", file.c_str(), asset->parts.size(),
              asset->triangleCount(), argv[2]);
  return 0;
}
