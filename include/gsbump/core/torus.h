// gsbump core: the torus of the lecture (Cg Tutorial sec. 8.4), with its analytic frame.
//
// Parametric in (s,t) in [0,1]^2, S = 2*pi*s, Q = 2*pi*t, major radius M, tube radius N:
//   P(s,t) = ((M + N cos Q) cos S, (M + N cos Q) sin S, N sin Q)
//   dP/ds  = 2*pi*(M + N cos Q) * (-sin S, cos S, 0)
//   dP/dt  = 2*pi*N * (-sin Q cos S, -sin Q sin S, cos Q)
//   normal = (cos S cos Q, sin S cos Q, sin Q), outward.
// The torus lies in the z = 0 plane, centred at the origin.
//
// Texture coordinates are (u,v) = (uScale*s, vScale*t). The tangent frame is taken
// with respect to the coordinates actually used: dP/du = dP/ds / uScale. With the
// Cg Tutorial's chart (-6s, 2t) the chart is mirrored and the handedness is -1.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>

namespace gsb {

struct TorusParams {
  double majorRadius = 1.0;
  double tubeRadius = 0.4;
  int tessS = 64;  // segments around the ring (s)
  int tessT = 32;  // segments around the tube (t)
  double uScale = -6.0;
  double vScale = 2.0;
};

glm::dvec3 torusPosition(const TorusParams& p, double s, double t);
glm::dvec3 torusDerivativeS(const TorusParams& p, double s, double t);  // dP/ds
glm::dvec3 torusDerivativeT(const TorusParams& p, double s, double t);  // dP/dt
glm::dvec3 torusNormal(const TorusParams& p, double s, double t);

// Unit T = dP/du/|dP/du|, unit B = dP/dv/|dP/dv|, N, and handedness w = +-1 with
// B = w * cross(N, T) (exact, since the parametrization is orthogonal).
struct AnalyticFrame {
  glm::dvec3 t, b, n;
  double w;
};
AnalyticFrame torusFrame(const TorusParams& p, double s, double t);

// (tessS+1) x (tessT+1) vertices (the seams are duplicated so texcoords stay
// continuous), 2*tessS*tessT triangles. Normals are the analytic ones.
Mesh makeTorus(const TorusParams& p);

// Analytic tangent (xyz, w) for every vertex of makeTorus(p), same order.
std::vector<glm::vec4> torusAnalyticTangents(const TorusParams& p);

}  // namespace gsb
