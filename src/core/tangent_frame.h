// gsbump core: per-triangle tangent frames, the C++ twin of shaders/lib/tangent_frame.glsl.
//
// Notation (as in Lengyel 2001 and REFERENCES): P = position, (s,t) = texcoord,
// e1 = P1-P0, e2 = P2-P0, (s1,t1) = uv1-uv0, (s2,t2) = uv2-uv0,
// det = s1*t2 - s2*t1 (twice the signed UV area).
//
// Every function below exists twice, here and in the GLSL file, with the same name,
// the same arguments and the same order of operations, so the CPU path (double) and
// the geometry shader (float32) evaluate the same expression. The templates also run
// in float, which the error-budget tests use to emulate the shader.
//
// Handedness: w = +1 when (T, B, N) with B = dP/dt is right-handed, i.e.
// dot(cross(N, dP/ds), dP/dt) >= 0; the shader rebuilds B = w * cross(N, T).
// The boundary case dot == 0 gives w = +1 (pinned by a unit test).
//
// Preconditions: det != 0 and N not parallel to dP/ds. Degenerate triangles are
// outside this foundation's contract (they produce non-finite frames); the robust
// chain is a separate, named formulation.
#pragma once

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh.h"

namespace gsb {

template <class T> using Vec2 = glm::vec<2, T, glm::defaultp>;
template <class T> using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using Vec4 = glm::vec<4, T, glm::defaultp>;

// GLSL normalize(v) = v * inversesqrt(dot(v, v)).
template <class T>
Vec3<T> normalizeMirror(Vec3<T> v) {
  return v * (T(1) / std::sqrt(glm::dot(v, v)));
}

// dP/ds and dP/dt of one triangle: Lengyel's 2x2 solve in edge-difference form.
// GLSL: lengyelTriangle().
template <class T>
struct TriangleDerivatives {
  Vec3<T> sdir;  // dP/ds
  Vec3<T> tdir;  // dP/dt
  T det;
};

template <class T>
TriangleDerivatives<T> lengyelTriangle(Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  const Vec3<T> e1 = p1 - p0;
  const Vec3<T> e2 = p2 - p0;
  const T s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  const T s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  const T det = s1 * t2 - s2 * t1;
  const T r = T(1) / det;
  TriangleDerivatives<T> d;
  d.sdir = (t2 * e1 - t1 * e2) * r;
  d.tdir = (s1 * e2 - s2 * e1) * r;
  d.det = det;
  return d;
}

// Per-vertex tangent (xyz) and handedness (w) from the triangle's dP/ds, dP/dt and the
// vertex normal n (unit): Gram-Schmidt T = normalize(sdir - n*dot(n,sdir)).
// GLSL: lengyelTangent().
template <class T>
Vec4<T> lengyelTangent(Vec3<T> n, Vec3<T> sdir, Vec3<T> tdir) {
  const Vec3<T> t = normalizeMirror<T>(sdir - n * glm::dot(n, sdir));
  const T w = glm::dot(glm::cross(n, sdir), tdir) < T(0) ? T(-1) : T(1);
  return Vec4<T>(t, w);
}

// Kilgard's normalised texture-coordinate gradient directions, edge-difference form:
// C = -(t2*e1 - t1*e2) = -det * dP/ds, D = s1*e2 - s2*e1 = det * dP/dt.
// GLSL: kilgardGradients().
template <class T>
struct KilgardGradients {
  Vec3<T> cn;  // normalize(C)
  Vec3<T> dn;  // normalize(D)
};

template <class T>
KilgardGradients<T> kilgardGradients(Vec3<T> p0, Vec3<T> p1, Vec3<T> p2, Vec2<T> w0, Vec2<T> w1, Vec2<T> w2) {
  const Vec3<T> e1 = p1 - p0;
  const Vec3<T> e2 = p2 - p0;
  const T s1 = w1.x - w0.x, t1 = w1.y - w0.y;
  const T s2 = w2.x - w0.x, t2 = w2.y - w0.y;
  const Vec3<T> c = -(t2 * e1 - t1 * e2);
  const Vec3<T> d = s1 * e2 - s2 * e1;
  return {normalizeMirror<T>(c), normalizeMirror<T>(d)};
}

// Kilgard's per-vertex rows: T_i = cross(Dn, N_i) (direction of grad s in the tangent
// plane), B_i = cross(Cn, N_i) (direction of grad t). A cotangent frame: it equals
// Lengyel's (T, B) only for orthogonal UVs and N_i = face normal.
// GLSL: kilgardFrame().
template <class T>
struct FrameRows {
  Vec3<T> t, b, n;
};

template <class T>
FrameRows<T> kilgardFrame(Vec3<T> n, Vec3<T> cn, Vec3<T> dn) {
  return {glm::cross(dn, n), glm::cross(cn, n), n};
}

// Lengyel frame rows from a tangent with handedness: B = w * cross(N, T).
// GLSL: lengyelFrame().
template <class T>
FrameRows<T> lengyelFrame(Vec3<T> n, Vec4<T> tangent) {
  const Vec3<T> t = Vec3<T>(tangent);
  return {t, tangent.w * glm::cross(n, t), n};
}

// Rotates an object-space vector into the frame: (dot(T,v), dot(B,v), dot(N,v)).
// GLSL: toTangentSpace().
template <class T>
Vec3<T> toTangentSpace(const FrameRows<T>& f, Vec3<T> v) {
  return Vec3<T>(glm::dot(f.t, v), glm::dot(f.b, v), glm::dot(f.n, v));
}

// ------------------------------------------------------------ mesh-level helpers

// Corner c (0..2) of triangle tri, in double.
struct CornerD {
  glm::dvec3 p, n;
  glm::dvec2 uv;
};
CornerD cornerOf(const Mesh& mesh, std::size_t tri, int c);

// The `cpu` path: per triangle corner (3 per triangle, in index order), Lengyel's
// triangle frame orthonormalised against that corner's normal, computed in double and
// rounded once to float.
std::vector<glm::vec4> cornerTangents(const Mesh& mesh);

// The `cpu-smooth` path: classic per-vertex Lengyel. dP/ds and dP/dt are summed over
// the triangles sharing a vertex, then Gram-Schmidt and w = sign(dot(cross(N,tan1),tan2)).
std::vector<glm::vec4> smoothVertexTangents(const Mesh& mesh);

// 2-norm condition number of the UV Jacobian [[s1, s2], [t1, t2]] of a triangle
// (1 for an isotropic mapping, infinite for det = 0).
double uvJacobianCondition(const Mesh& mesh, std::size_t tri);

// Angle in degrees between Lengyel's tangent and Kilgard's T_i at every corner, and
// between the bitangents: how far the two conventions disagree on this mesh.
struct ConventionDifference {
  double maxTangentDeg = 0, meanTangentDeg = 0;
  double maxBitangentDeg = 0, meanBitangentDeg = 0;
};
ConventionDifference kilgardVersusLengyel(const Mesh& mesh);

double angleDegrees(glm::dvec3 a, glm::dvec3 b);

}  // namespace gsb
