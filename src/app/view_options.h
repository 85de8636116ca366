// gsbump app: the view options `gsbump render` and `gsbump demo` share: a camera orbiting
// the scene camera's target (--orbit) and the position of the scene's first light
// (--light), parsed from the command line and applied to a built scene. The demo's controls
// change the same options (DemoState::view3d, app/demo.h).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include <gsbump/core/status.h>
#include "app/args.h"
#include "scene/scene.h"

namespace gsb {

// A camera on a sphere around the scene camera's target. Yaw turns about the camera's
// up vector from the scene camera's own direction (yaw 0), pitch is the elevation above
// the plane normal to up, in degrees; distance in scene units.
struct Orbit {
  float yawDeg = 0, pitchDeg = 0, distance = 1;
};
constexpr float kMaxPitchDeg = 89.0f;

Orbit defaultOrbit(const Camera& base);  // the scene camera itself: yaw 0, its elevation and distance
Camera orbitCamera(const Camera& base, const Orbit& orbit);

// --orbit YAW,PITCH,DIST and --light X,Y,Z (world position of the scene's first light).
struct ViewOptions {
  std::optional<Orbit> orbit;
  std::optional<glm::vec3> light;
};
Result<ViewOptions> viewOptionsOf(const Args& args);  // kUsage naming the option on bad values
void applyView(Scene& scene, const ViewOptions& view);

}  // namespace gsb
