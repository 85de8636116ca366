// gsbump render: the uniforms of a pass: those shared by every draw (lights, ambient), the
// vertex stage's surface (displacement, placement), those of one draw (matrices, object-space
// eye and lights, material), and beginPass, which binds a target and its program.
#pragma once

#include <glm/glm.hpp>

#include "render/deform_buffers.h"
#include "render/gl.h"
#include "render/gl_program.h"
#include "render/program_cache.h"
#include "scene/scene.h"

namespace gsb {

// A vec3 uniform, where the variant kept it.
void setVec3(GLint loc, glm::vec3 v);

// Uniforms shared by every draw of a pass, then those of one draw (only those the
// variant kept: a location of -1 is a feature the scene left out).
void setSceneUniforms(const Program& p, const Scene& scene);

// The vertex stage's surface uniforms: the draw's displacement and placement when it
// draws the scene's own mesh (`onGpu`), else none (0 and the identity are exact).
// Under GSB_DEFORM also the draw's pose, from `deform` (render/deform_buffers.h; null or
// not `onGpu`: nothing deforms).
void setSurfaceUniforms(const Program& p, const Scene& scene, const Draw& d, bool onGpu, const DeformBuffers* deform = nullptr);

void setDrawUniforms(const Program& p, const Scene& scene, const Draw& d, const glm::mat4& viewProj, bool onGpu,
                     const DeformBuffers* deform = nullptr);

// Binds `target` at width x height, clears it to kClearColor and depth 1, depth test on,
// no culling, `p` current.
void beginPass(const FloatTarget& target, int width, int height, const Program& p);

}  // namespace gsb
