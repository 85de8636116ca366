// gsbump render: the uniforms of a pass (render/draw_uniforms.h).
#include "render/draw_uniforms.h"

#include <cstddef>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <gsbump/core/placement.h>
#include "verify/reference_shading.h"
#include "verify/shading.h"

namespace gsb {
namespace {

// Clip space [-1,1] to texture space [0,1], for the shadow-map lookup.
const glm::mat4 kClipToTexture = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));

}  // namespace

void setVec3(GLint loc, glm::vec3 v) {
  if (loc >= 0) glUniform3fv(loc, 1, glm::value_ptr(v));
}

void setSceneUniforms(const Program& p, const Scene& scene) {
  std::vector<glm::vec3> lightColors;
  for (const Light& l : scene.lights) lightColors.push_back(l.color);
  if (GLint loc = p.uniform("u_lightColor"); loc >= 0) glUniform3fv(loc, GLsizei(lightColors.size()), glm::value_ptr(lightColors[0]));
  if (GLint loc = p.uniform("u_ambient"); loc >= 0) glUniform1f(loc, scene.ambient);
}

void setSurfaceUniforms(const Program& p, const Scene& scene, const Draw& d, bool onGpu, const DeformBuffers* deform) {
  if (p.uniform("u_influenceSets") >= 0 || p.uniform("u_morphTargets") >= 0) {
    if (onGpu && deform && d.pose) deform->bind(p, *d.pose);
    else DeformBuffers::bindNone(p);
  }
  if (GLint loc = p.uniform("u_displaceAmount"); loc >= 0) glUniform1f(loc, onGpu ? scene.displacement->amount : 0.0f);
  const glm::mat4 placement = onGpu ? d.placement : glm::mat4(1.0f);
  if (GLint loc = p.uniform("u_placement"); loc >= 0) glUniformMatrix4fv(loc, 1, GL_FALSE, glm::value_ptr(placement));
  if (GLint loc = p.uniform("u_placementNormal"); loc >= 0) {
    const glm::mat3 nm = placementNormalMatrix(placement);
    glUniformMatrix3fv(loc, 1, GL_FALSE, glm::value_ptr(nm));
  }
}

void setDrawUniforms(const Program& p, const Scene& scene, const Draw& d, const glm::mat4& viewProj, bool onGpu,
                     const DeformBuffers* deform) {
  const Material& mat = scene.materials[std::size_t(d.material)];
  const glm::mat4 mvp = viewProj * d.model;
  glUniformMatrix4fv(p.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  setSurfaceUniforms(p, scene, d, onGpu, deform);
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

}  // namespace gsb
