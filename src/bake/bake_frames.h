// gsbump bake: the low mesh's triangles with the frame rows a runtime method hands its
// fragment stage, corner by corner (core/normal_bake.h says how a texel's frame follows).
//
//   - gs, gs-kilgard, up, compute (a geometry or compute stage builds the frame per
//     triangle): the convention's frame kernel (core/frame_kernel.h), the C++ twin of
//     shaders/kernels/*.glsl, on the placed triangle and each corner's stored normal;
//   - cpu, cpu-smooth, cpu-up, mikktspace, mikk-carried (the frame comes as an attribute):
//     the method's CPU generator (attributeTangents, core/method_tangents.h), and the rows
//     the vertex stage builds from what is uploaded: lengyelFrame(normalize(N), tangent)
//     (shaders/attrib_tangent.vert), N the corner normal the generator hands the renderer
//     or else the vertex normal; per-vertex tangents at each corner's vertex.
// A method without corner frames (derivative: per pixel from screen-space derivatives) or
// that the scene cannot draw (analytic off the torus) is refused by bakeableMethod.
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/normal_bake.h>
#include <gsbump/core/path.h>
#include "scene/scene.h"

namespace gsb {

// Ok when `m` has a frame to bake in on `scene` (pathAvailable, then corner frames), else
// kUsage naming the method and why.
Status bakeableMethod(const Scene& scene, const Method& m);

// The methods bakeableMethod accepts where the scene allows ("gs, gs-kilgard, ...").
std::string bakeableMethodList();

// Every triangle of every bump-mapped draw of `surface` (surfaceScene: placed, identity
// placement), in draw then index order, with `m`'s corner rows and the corners' unit
// normals (the ray directions, the same for every method). `draws` gets, per triangle, the
// draw it came from.
std::vector<BakeTriangle> bakeTriangles(const Scene& surface, const Method& m, Formulation formulation, std::vector<int>* draws = nullptr);

}  // namespace gsb
