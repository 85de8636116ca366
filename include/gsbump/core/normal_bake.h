// gsbump core: the arithmetic of baking a tangent-space normal map for one runtime frame
// (`gsbump bake`, src/bake/baker.h drives it with Embree's rays). GL-free and ray-free, so
// tests check each step alone.
//
// Texel layout. A W x H map; texel (x, y) has its centre at uv = ((x + 0.5) / W,
// (y + 0.5) / H), row 0 at v = 0 (gsbump images are bottom row first, core/image.h), as GL
// samples it. Texcoords outside [0, 1) wrap (GL_REPEAT): a triangle at u in [1, 2) writes
// the same texels as one at [0, 1).
//
// Coverage. A texel belongs to a triangle when its centre lies inside the triangle's UV
// image, edges by the top-left rule of rasterisers (a centre on an edge shared by two
// triangles belongs to exactly one). The first triangle in order that covers a texel
// owns it; every later one that covers it again is counted as an overlap.
//
// The frame at a texel. Every method except derivative hands the fragment stage
// tangent-space vectors made per corner with that corner's frame rows (T_i, B_i, N_i) and
// interpolated: L_ts = sum_i b_i (T_i.L, B_i.L, N_i.L) for a direction L. So the fragment
// sees the matrix A = sum_i b_i [T_i B_i N_i] (columns; unnormalised, as interpolated), and
// a decoded map normal m lights as the object-space direction A m. The bake therefore
// stores m = normalize(A^-1 n_high): A m is along the high surface's normal. For an
// orthonormal A that is the familiar (T.n, B.n, N.n).
//
// Encoding. rgb = m * 0.5 + 0.5, rounded to 8 (or 16) bits; gsbump's shader decodes
// n = rgb * 2 - 1 (shaders/lib/shading.glsl decodeNormal, core/height_map.h).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/ext/vector_uint3_sized.hpp>
#include <glm/glm.hpp>

#include <gsbump/core/tangent_frame.h>

namespace gsb {

// One low-poly triangle as the bake sees it: the placed (world) corners, their normals as
// the runtime makes them unit, their texcoords and the runtime method's frame rows.
struct BakeTriangle {
  glm::dvec3 p[3];
  glm::dvec3 n[3];
  glm::dvec2 uv[3];
  FrameRows<double> rows[3];
};

// v made unit, or `fallback` where v has no finite non-zero length.
glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& fallback);

// Calls `texel(x, y, bary)` for every texel centre inside `uv`'s triangle (wrapped into the
// map, top-left rule), bary the centre's barycentrics (b0, b1, b2). A triangle of zero UV
// area covers nothing. Returns false, calling nothing, where a texcoord is not finite or the
// triangle's UV bounds span more than `maxTiles` repeats of the map in u or v (a layout no
// bake has; a guard against huge texcoords).
bool forEachCoveredTexel(const glm::dvec2 uv[3], int width, int height, int maxTiles,
                         const std::function<void(int x, int y, const glm::dvec3& bary)>& texel);

// The interpolated matrix A of the header (columns sum b_i T_i, sum b_i B_i, sum b_i N_i).
glm::dmat3 interpolatedFrame(const BakeTriangle& tri, const glm::dvec3& bary);

// What a texel stores: m = normalize(A^-1 n), n unit. False (m untouched) where A is
// singular to working precision: |det A| <= 1e-12 |T| |B| |N|.
bool frameCoordinates(const glm::dmat3& a, const glm::dvec3& n, glm::dvec3& m);

// rgb = m * 0.5 + 0.5 in [0, maxCode] (255 or 65535), rounded to nearest, clamped.
glm::u16vec3 encodeMapNormal(const glm::dvec3& m, int maxCode);
// n = rgb / maxCode * 2 - 1, as the shader decodes a texel.
glm::dvec3 decodeMapNormal(const glm::u16vec3& rgb, int maxCode);

// The 2-norm condition number of A (ratio of its extreme singular values, from the
// eigenvalues of A^T A in closed form): how much A amplifies a relative error of what it
// maps; 1 for an orthonormal frame, infinite for a singular one.
double frameCondition(const glm::dmat3& a);

// The largest angle (radians) between A m and A decode(encode(m)) for a unit m: each
// decoded component is off by at most 1/maxCode, so |decoded - m| <= delta = sqrt(3)/maxCode,
// and sin(angle) <= |A (decoded - m)| / |A m| <= kappa delta with kappa = frameCondition;
// delta also carries 4 u (u = 2^-24) for the barycentrics the baker keeps in float32
// (BakedMap::bary: each off by u relative, three corner rows of length <= 1 mixed).
// pi (no bound) where kappa delta >= 1.
double roundTripAngleBound(double kappa, int maxCode);

// Dilation. `filled[i]` marks texels with a value in `normals` (unit); each pass gives every
// unfilled texel with a filled 8-neighbour (not wrapped) the normalised mean of those
// neighbours, and marks it filled. Returns the texels filled, per pass in order.
std::vector<std::size_t> dilateNormals(int width, int height, int passes, std::vector<glm::dvec3>& normals,
                                       std::vector<std::uint8_t>& filled);

}  // namespace gsb
