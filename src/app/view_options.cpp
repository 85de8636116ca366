// gsbump app: the view options of render and demo (app/view_options.h).
#include "app/view_options.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace gsb {
namespace {

struct OrbitBasis {
  glm::vec3 up, forward, side;  // forward: the scene camera's direction from the target, in the plane normal to up
};

OrbitBasis basisOf(const Camera& c) {
  OrbitBasis b;
  b.up = glm::normalize(c.up);
  glm::vec3 d = c.eye - c.target;
  glm::vec3 h = d - b.up * glm::dot(d, b.up);
  if (glm::dot(h, h) < 1e-12f * std::max(glm::dot(d, d), 1e-30f)) {
    // Looking along up: any direction normal to it will do.
    h = std::abs(b.up.x) < 0.9f ? glm::cross(b.up, glm::vec3(1, 0, 0)) : glm::cross(b.up, glm::vec3(0, 1, 0));
  }
  b.forward = glm::normalize(h);
  b.side = glm::cross(b.up, b.forward);
  return b;
}

}  // namespace

Orbit defaultOrbit(const Camera& base) {
  const OrbitBasis b = basisOf(base);
  const glm::vec3 d = base.eye - base.target;
  const float dist = glm::length(d);
  const float s = std::clamp(glm::dot(d, b.up) / dist, -1.0f, 1.0f);
  return {0.0f, std::clamp(glm::degrees(std::asin(s)), -kMaxPitchDeg, kMaxPitchDeg), dist};
}

Camera orbitCamera(const Camera& base, const Orbit& o) {
  const OrbitBasis b = basisOf(base);
  const float yaw = glm::radians(o.yawDeg), pitch = glm::radians(o.pitchDeg);
  const glm::vec3 dir = std::cos(pitch) * (std::cos(yaw) * b.forward + std::sin(yaw) * b.side) + std::sin(pitch) * b.up;
  Camera c = base;
  c.eye = base.target + o.distance * dir;
  return c;
}

Result<ViewOptions> viewOptionsOf(const Args& args) {
  ViewOptions v;
  if (auto o = args.get("orbit")) {
    auto t = parseFloatTriple("orbit", *o);
    if (!t.isOk())
      return makeError(ErrorCode::kUsage, "--orbit: '" + *o + "' is malformed (expected YAW,PITCH,DIST in degrees and scene units)");
    const glm::vec3 x = t.value();
    if (std::abs(x.y) > kMaxPitchDeg)
      return makeError(ErrorCode::kUsage, "--orbit: pitch " + std::to_string(x.y) + " is outside -89..89 degrees");
    if (!(x.z > 0.0f)) return makeError(ErrorCode::kUsage, "--orbit: distance must be > 0");
    v.orbit = Orbit{x.x, x.y, x.z};
  }
  if (auto l = args.get("light")) {
    auto t = parseFloatTriple("light", *l);
    if (!t.isOk()) return t.status();
    v.light = t.value();
  }
  return v;
}

void applyView(Scene& scene, const ViewOptions& view) {
  if (view.orbit) scene.camera = orbitCamera(scene.camera, *view.orbit);
  if (view.light && !scene.lights.empty()) scene.lights[0].position = *view.light;
}

}  // namespace gsb
