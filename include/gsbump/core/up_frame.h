// gsbump core: the lecture's 'tangent = up' frame, the C++ twin of shaders/lib/up_frame.glsl
// (methods `up`, in the geometry stage, and `cpu-up`, per triangle corner in double,
// uploaded as attributes). Same function names, arguments and order of operations.
//
// The slide's rule:  T0 = up;  B' = normalize(cross(T0, N));  T = normalize(cross(N, B'))
// i.e. T is up made orthogonal to N (Gram-Schmidt by two cross products).
//
// Choices:
// - up = +Y (0, 1, 0), as on the slide. Where |cross(up, N)| <= kCollapseEps (N within
//   2^-10 rad of +-Y, the battery's "tangent-up-parallel" case) the rule has no direction:
//   the second axis +X (1, 0, 0) stands in, flagged kFlagUpParallel. Since
//   |cross(Y, N)|^2 + |cross(X, N)|^2 = 1 + N.z^2 >= 1 for unit N, the second axis is then
//   at least sqrt(1 - 2^-20) from parallel: no third case.
// - Handedness follows the texcoords, as on every other method: B = w * cross(N, T) with
//   w = sign(dot(N, cross(dP/ds, dP/dt))) (robustNormal's w), so a mirrored chart flips B
//   and shades like gs does. The slide's B' = cross(up, N) = -cross(N, T) is the w = -1
//   frame of an unmirrored chart; it is used only to build T. Where the UVs are unusable
//   (kFlagUvDegenerate or kFlagAreaDegenerate) w = +1.
// - The normal the frame is built around is robustNormal's (vertex normal, else face
//   normal, else the identity frame, flagged), as gs and gs-kilgard.
// - T does not follow dP/ds: the normal map's tangent-plane components are rotated about N
//   by the angle between dP/ds and up's projection. That is a convention difference
//   against gs (compare reports `up:gs` as expected), never an error; the frame check
//   compares `up` with this twin (FrameConvention::kUp).
//
// Float32 budget of the GPU frame against this twin in double (docs/equivalence.md, "up"):
// cross(Y, N) = (N.z, 0, -N.x) is exact given N, so the only amplified error is N's own
// (kUpNormalUlps) by 1/sinUp, sinUp = |cross(axis, N)| >= kCollapseEps; the normalisations
// and the two remaining cross products add kUpFrameOps: see verify/error_budget.h.
#pragma once

#include <span>
#include <vector>

#include <gsbump/core/mesh.h>
#include <gsbump/core/mesh_view.h>
#include <gsbump/core/status.h>
#include <gsbump/core/tangent_frame.h>

namespace gsb {

// kUpAxis = (0, 1, 0), kUpSecondAxis = (1, 0, 0) and kFlagUpParallel: core/shared_defs.h
// (shaders/shared.defs), the same values as the GLSL's.

// The unit tangent of the rule around a unit normal n: T = normalize(cross(n,
// normalize(cross(axis, n)))), axis = up, or the second axis (flags |= kFlagUpParallel)
// where |cross(up, n)|^2 <= kCollapseEps^2. GLSL: upTangent().
template <class T>
Vec3<T> upTangent(Vec3<T> n, int& flags) {
  const T eps2 = T(kCollapseEps * kCollapseEps);
  const Vec3<T> up{T(kUpAxis[0]), T(kUpAxis[1]), T(kUpAxis[2])};
  const Vec3<T> second{T(kUpSecondAxis[0]), T(kUpSecondAxis[1]), T(kUpSecondAxis[2])};
  Vec3<T> b = glm::cross(up, n);
  const bool parallel = !(glm::dot(b, b) > eps2);
  if (parallel) {
    b = glm::cross(second, n);
    flags |= kFlagUpParallel;
  }
  b = normalizeMirror<T>(b);
  return normalizeMirror<T>(glm::cross(n, b));
}

// One corner's frame, as robustTangent's (tangent with w, the normal it is built around,
// the flags; rows are lengyelFrame(normal, tangent)). `nIn` is the vertex normal as stored
// (any length), `tri` the triangle's robustTriangle (for the face-normal fallback and the
// handedness). GLSL: upFrame().
template <class T>
RobustCorner<T> upFrame(Vec3<T> nIn, const RobustTriangle<T>& tri) {
  RobustCorner<T> c;
  const RobustNormal<T> cnorm = robustNormal<T>(nIn, tri);
  c.flags = cnorm.flags;
  if (!cnorm.haveNormal) {
    c.tangent = Vec4<T>(1, 0, 0, 1);
    c.normal = Vec3<T>(0, 0, 1);
    return c;
  }
  const T w = cnorm.uvOk ? cnorm.w : T(1);
  const Vec3<T> t = upTangent<T>(cnorm.n, c.flags);
  c.tangent = Vec4<T>(t, w);
  c.normal = cnorm.n;
  return c;
}

// The slide as written, without the fallback (NaN where N is parallel to up): kept to
// show in the stability report what the fallback buys. CPU only.
glm::dvec3 upTangentNaive(glm::dvec3 n);

// The `cpu-up` method: per triangle corner (3 per triangle, in index order), upFrame in
// double, rounded once to float. `normals` (if not null) receives the unit normal each
// corner's frame is built around, `flags` the FrameFlag bits per corner.
std::vector<glm::vec4> cornerUpTangents(const Mesh& mesh, std::vector<glm::vec3>* normals = nullptr, std::vector<int>* flags = nullptr);

// cornerUpTangents on the caller's own arrays, into the caller's buffers: the same code,
// so the same bits as on a Mesh holding the same floats. Note the order: out, flags,
// normals (as the other MeshView generators), not the Mesh overload's normals, flags.
//   view     checkMeshView's preconditions (positions, normals and texcoords all read:
//            the texcoords for the handedness and the degenerate-UV test);
//   out      exactly 3 * view.triangleCount() entries (corner c of triangle i at 3i + c);
//   flags    empty, or 3 * triangleCount() entries: FrameFlag bits per corner;
//   normals  empty, or 3 * triangleCount() entries: the unit normal of each corner's frame.
// Returns kInvalidInput, naming the first failed precondition, before writing anything:
//   "cornerUpTangents: mesh view: ...", "cornerUpTangents: out has N tangents, not 3 *
//   triangleCount = M", "... flags has N entries, not 0 or M (one per tangent)", the same
//   for normals.
// Threads: single-threaded, no shared state. Memory: none beyond the outputs.
[[nodiscard]] Status cornerUpTangents(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags = {},
                                      std::span<glm::vec3> normals = {});

}  // namespace gsb
