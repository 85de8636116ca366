#include "scene/displacement.h"

#include <cmath>
#include <string>

namespace gsb {

// Every line below has a line of the same name in shaders/lib/displace.glsl; keep the
// operations and their order identical (the GPU's results are compared to the bit).
float sampleHeight(const ImageF& height, glm::vec2 uv) {
  const float x = uv.x * float(height.width) - 0.5f;
  const float y = uv.y * float(height.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y);
  const float fx = x - x0, fy = y - y0;
  const int i = int(x0), j = int(y0);
  const float h00 = height.wrapped(i, j, 0), h10 = height.wrapped(i + 1, j, 0);
  const float h01 = height.wrapped(i, j + 1, 0), h11 = height.wrapped(i + 1, j + 1, 0);
  const float h0 = h00 + fx * (h10 - h00);
  const float h1 = h01 + fx * (h11 - h01);
  return h0 + fy * (h1 - h0);
}

glm::vec3 displacedPosition(glm::vec3 p, glm::vec3 n, glm::vec2 uv, const ImageF& height, float amount) {
  const float d = amount * sampleHeight(height, uv);
  return {p.x + n.x * d, p.y + n.y * d, p.z + n.z * d};
}

glm::vec3 faceNormal(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
  const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
  return {e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
}

Mesh displaceMesh(const Mesh& base, const Displacement& d) {
  Mesh m;
  const std::size_t corners = base.indices.size();
  m.positions.resize(corners);
  m.normals.resize(corners);
  m.texcoords.resize(corners);
  m.indices.resize(corners);
  std::vector<glm::vec3> moved(base.vertexCount());
  for (std::size_t v = 0; v < base.vertexCount(); ++v)
    moved[v] = displacedPosition(base.positions[v], base.normals[v], base.texcoords[v], *d.height, d.amount);
  for (std::size_t t = 0; t + 2 < corners; t += 3) {
    const glm::vec3 n = faceNormal(moved[base.indices[t]], moved[base.indices[t + 1]], moved[base.indices[t + 2]]);
    for (std::size_t c = t; c < t + 3; ++c) {
      m.positions[c] = moved[base.indices[c]];
      m.normals[c] = n;
      m.texcoords[c] = base.texcoords[base.indices[c]];
      m.indices[c] = std::uint32_t(c);
    }
  }
  return m;
}

Status validateDisplacement(const Displacement& d) {
  if (!std::isfinite(d.amount)) return makeError(ErrorCode::kUsage, "--displace: the amount must be a finite number");
  const ImageF* h = d.height.get();
  if (!h || h->channels != 1 || h->width < 1 || h->height < 1 || h->width > 16384 || h->height > 16384 ||
      h->data.size() != std::size_t(h->width) * std::size_t(h->height))
    return makeError(ErrorCode::kInvalidInput, "--displace: the height map must be one channel, 1..16384 texels a side");
  for (float v : h->data)
    if (!std::isfinite(v)) return makeError(ErrorCode::kInvalidInput, "--displace: the height map holds a non-finite value");
  return Status::ok();
}

}  // namespace gsb
