// gsbump core: procedural height maps and the height-to-normal-map conversion.
//
// Height maps are one-channel ImageF in [0,1], tileable (GL_REPEAT). Normal maps are
// tangent-space: +x along +u, +y along +v, +z out of the surface; encoded as
// rgb = n*0.5 + 0.5, so the flat normal (0,0,1) is (0.5, 0.5, 1.0) (the "blue" of
// normal maps). The shader decodes n = rgb*2 - 1 (shaders/lib/shading.glsl,
// decodeNormal()), as does decodeNormal() here.
#pragma once

#include <cstdint>

#include <gsbump/core/image.h>

namespace gsb {

// Running bond brick: `rows` courses per tile, two bricks per course, alternate courses
// offset by half a brick; mortar lines at height 0, brick faces at 1, bevelled edges.
ImageF makeBrickHeight(int size, int rows = 4);

// Stucco: four octaves of smooth value noise, fixed seed, tileable.
ImageF makeStuccoHeight(int size, std::uint32_t seed = 7);

// Base colours matching the height maps (brick red with grey mortar; off-white stucco).
ImageF makeBrickColor(const ImageF& brickHeight);
ImageF makeStuccoColor(const ImageF& stuccoHeight);

// Central differences with wrap-around:
//   dh/dx = (h(x+1,y) - h(x-1,y)) / 2,  dh/dy = (h(x,y+1) - h(x,y-1)) / 2   (per texel)
//   n = normalize(-strength * dh/dx, -strength * dh/dy, 1)
// `strength` is the height-map relief measured in texels: a ramp rising by 1 over
// `strength` texels is a 45-degree slope. Returns a 3-channel unit-normal image.
ImageF heightToNormal(const ImageF& height, float strength);

// rgb = n*0.5 + 0.5 quantised to 8 bits, alpha 255.
ImageRGBA8 encodeNormalMap(const ImageF& normals);

// n = rgb*2 - 1 from 8-bit values (not renormalised; the shader normalises).
glm::vec3 decodeNormal(glm::u8vec4 texel);

}  // namespace gsb
