#include "verify/shading.h"

namespace gsb {

ObjectSpacePoints objectSpacePoints(const Scene& scene, const Draw& draw) {
  const glm::mat4 toObject = glm::inverse(draw.model);
  ObjectSpacePoints p;
  p.eye = glm::vec3(toObject * glm::vec4(scene.camera.eye, 1.0f));
  for (std::size_t k = 0; k < scene.lights.size() && k < std::size_t(kMaxLights); ++k)
    p.lights[k] = glm::vec3(toObject * glm::vec4(scene.lights[k].position, 1.0f));
  return p;
}

}  // namespace gsb
