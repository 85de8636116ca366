#include <gsbump/core/torus.h>

#include <cmath>
#include <numbers>

namespace gsb {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

glm::dvec3 torusPosition(const TorusParams& p, double s, double t) {
  const double S = kTwoPi * s, Q = kTwoPi * t;
  const double r = p.majorRadius + p.tubeRadius * std::cos(Q);
  return {r * std::cos(S), r * std::sin(S), p.tubeRadius * std::sin(Q)};
}

glm::dvec3 torusDerivativeS(const TorusParams& p, double s, double t) {
  const double S = kTwoPi * s, Q = kTwoPi * t;
  const double r = p.majorRadius + p.tubeRadius * std::cos(Q);
  return kTwoPi * r * glm::dvec3(-std::sin(S), std::cos(S), 0.0);
}

glm::dvec3 torusDerivativeT(const TorusParams& p, double s, double t) {
  const double S = kTwoPi * s, Q = kTwoPi * t;
  return kTwoPi * p.tubeRadius * glm::dvec3(-std::sin(Q) * std::cos(S), -std::sin(Q) * std::sin(S), std::cos(Q));
}

glm::dvec3 torusNormal(const TorusParams&, double s, double t) {
  const double S = kTwoPi * s, Q = kTwoPi * t;
  return {std::cos(S) * std::cos(Q), std::sin(S) * std::cos(Q), std::sin(Q)};
}

AnalyticFrame torusFrame(const TorusParams& p, double s, double t) {
  // Chain rule: P(u,v) with u = uScale*s, v = vScale*t gives dP/du = dP/ds / uScale.
  const glm::dvec3 dPdu = torusDerivativeS(p, s, t) / p.uScale;
  const glm::dvec3 dPdv = torusDerivativeT(p, s, t) / p.vScale;
  AnalyticFrame f;
  f.n = torusNormal(p, s, t);
  f.t = glm::normalize(dPdu);
  f.b = glm::normalize(dPdv);
  f.w = glm::dot(glm::cross(f.n, f.t), f.b) < 0.0 ? -1.0 : 1.0;
  return f;
}

Mesh makeTorus(const TorusParams& p) {
  Mesh m;
  for (int j = 0; j <= p.tessT; ++j) {
    for (int i = 0; i <= p.tessS; ++i) {
      const double s = double(i) / p.tessS, t = double(j) / p.tessT;
      m.positions.push_back(glm::vec3(torusPosition(p, s, t)));
      m.normals.push_back(glm::vec3(torusNormal(p, s, t)));
      m.texcoords.push_back(glm::vec2(float(p.uScale * s), float(p.vScale * t)));
    }
  }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (p.tessS + 1) + i); };
  // Counter-clockwise seen from outside: (s, t) -> (s+1, t) -> (s+1, t+1) has
  // cross(dP/ds, dP/dt) along the outward normal.
  for (int j = 0; j < p.tessT; ++j) {
    for (int i = 0; i < p.tessS; ++i) {
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

std::vector<glm::vec4> torusAnalyticTangents(const TorusParams& p) {
  std::vector<glm::vec4> out;
  for (int j = 0; j <= p.tessT; ++j) {
    for (int i = 0; i <= p.tessS; ++i) {
      const AnalyticFrame f = torusFrame(p, double(i) / p.tessS, double(j) / p.tessT);
      out.push_back(glm::vec4(glm::vec3(f.t), float(f.w)));
    }
  }
  return out;
}

}  // namespace gsb
