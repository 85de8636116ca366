// gsbump core: displacement mapping (the lecture's last slides), the C++ twin of
// shaders/lib/displace.glsl.
//
// Each vertex moves along its stored normal by the height map:
//   p' = p + n * (amount * h(uv))
// where h is the height map (one channel, [0,1], GL_REPEAT) filtered bilinearly by
// GL's texel-centre rule, x = u*W - 0.5, y = v*H - 0.5. Normals are then recomputed
// from the displaced surface, per triangle: the face normal cross(p1' - p0', p2' - p0'),
// unnormalised (every path normalises it again, with the robust fallbacks of
// tangent_frame.h when it vanishes).
//
// Bit-identical on both sides. The GPU runs the same operations in the same order,
// with four texelFetch of an R32F texture (exact) instead of the fixed-function
// filter (whose weights llvmpipe rounds to 8 bits), and every expression is `precise`
// in GLSL, so no multiply-add is fused. displacement.cpp is compiled with
// -ffp-contract=off (CMakeLists.txt) and never -ffast-math, so the float results of
// displacedPosition and faceNormal are the GPU's to the bit on any -march;
// tests/gpu/displacement_test.cpp asserts it from the frame capture.
//
// Preconditions: amount finite; height image 1..16384 texels a side with one channel;
// texcoords finite (checked by validateMesh).
#pragma once

#include <cstddef>
#include <memory>

#include <glm/glm.hpp>

#include <gsbump/core/image.h>
#include <gsbump/core/mesh.h>
#include <gsbump/core/status.h>

namespace gsb {

struct Displacement {
  std::shared_ptr<const ImageF> height;  // one channel in [0,1]; uploaded as R32F
  float amount = 0.0f;                   // object units per unit of height, along the vertex normal
};

// Displaced meshes are tessellated finely; above this many triangles gsbump refuses
// (the cpu path then holds 3 de-indexed corners of 48 bytes each: 576 MiB of vertices).
constexpr std::size_t kMaxDisplacedTriangles = std::size_t(1) << 22;  // 4,194,304

// GLSL: sampleHeight() in shaders/lib/displace.glsl.
float sampleHeight(const ImageF& height, glm::vec2 uv);
// GLSL: displacedPosition().
glm::vec3 displacedPosition(glm::vec3 p, glm::vec3 n, glm::vec2 uv, const ImageF& height, float amount);
// GLSL: faceNormal() (tangent_setup.geom under GSB_DISPLACE).
glm::vec3 faceNormal(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2);

// The displaced surface as the attribute paths draw it: de-indexed (3 vertices per
// triangle, in triangle order, so corner 3i+c is corner c of triangle i of `base`),
// positions displaced, normals the unnormalised face normals, texcoords unchanged.
Mesh displaceMesh(const Mesh& base, const Displacement& d);

// Checks amount and the height image; the message names the option.
Status validateDisplacement(const Displacement& d);

}  // namespace gsb
