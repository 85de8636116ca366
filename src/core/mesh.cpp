#include <gsbump/core/mesh.h>

#include <cmath>

namespace gsb {
namespace {

template <int N>
bool finite(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

template <int N>
const char* kindOf(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (std::isnan(v[i])) return "NaN";
  return "Inf";
}

}  // namespace

Status validateMesh(const Mesh& mesh, const std::string& name) {
  const std::string what = "mesh '" + name + "': ";
  const std::size_t n = mesh.positions.size();
  if (n == 0) return makeError(ErrorCode::kInvalidInput, what + "has no vertices");
  if (mesh.normals.size() != n)
    return makeError(ErrorCode::kInvalidInput,
                     what + "has " + std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " vertices");
  if (mesh.texcoords.size() != n)
    return makeError(ErrorCode::kInvalidInput,
                     what + "has no texture coordinates for every vertex; the geometry-shader and Lengyel paths need them");
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
    return makeError(ErrorCode::kInvalidInput,
                     what + "index count " + std::to_string(mesh.indices.size()) + " is not a positive multiple of 3");
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= n)
      return makeError(ErrorCode::kInvalidInput, what + "index " + std::to_string(i) + " = " + std::to_string(mesh.indices[i]) +
                                                     " is out of range (" + std::to_string(n) + " vertices)");
  for (std::size_t v = 0; v < n; ++v) {
    const char* attr = nullptr;
    const char* kind = nullptr;
    if (!finite(mesh.positions[v])) attr = "position", kind = kindOf(mesh.positions[v]);
    else if (!finite(mesh.normals[v])) attr = "normal", kind = kindOf(mesh.normals[v]);
    else if (!finite(mesh.texcoords[v])) attr = "texcoord", kind = kindOf(mesh.texcoords[v]);
    if (attr) return makeError(ErrorCode::kNonFinite, what + "vertex " + std::to_string(v) + " " + attr + " is " + kind);
  }
  return Status::ok();
}

void appendMesh(Mesh& mesh, const Mesh& other) {
  const auto base = std::uint32_t(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
  mesh.normals.insert(mesh.normals.end(), other.normals.begin(), other.normals.end());
  mesh.texcoords.insert(mesh.texcoords.end(), other.texcoords.begin(), other.texcoords.end());
  for (std::uint32_t i : other.indices) mesh.indices.push_back(base + i);
}

Mesh makeBox(glm::vec3 h, float repeat) {
  // Each face: (corner, axisX, axisY) with cross(axisX, axisY) along the outward normal.
  struct Face {
    glm::vec3 corner, ax, ay;
  };
  const Face faces[6] = {
      {{-h.x, -h.y, h.z}, {2 * h.x, 0, 0}, {0, 2 * h.y, 0}},   // +Z
      {{h.x, -h.y, -h.z}, {-2 * h.x, 0, 0}, {0, 2 * h.y, 0}},  // -Z
      {{h.x, -h.y, h.z}, {0, 0, -2 * h.z}, {0, 2 * h.y, 0}},   // +X
      {{-h.x, -h.y, -h.z}, {0, 0, 2 * h.z}, {0, 2 * h.y, 0}},  // -X
      {{-h.x, h.y, h.z}, {2 * h.x, 0, 0}, {0, 0, -2 * h.z}},   // +Y
      {{-h.x, -h.y, -h.z}, {2 * h.x, 0, 0}, {0, 0, 2 * h.z}},  // -Y
  };
  Mesh box;
  for (const Face& f : faces)
    appendMesh(box, makeGrid(1, 1, f.corner, f.ax, f.ay, [&](float a, float b) { return glm::vec2(a, b) * repeat; }));
  return box;
}

}  // namespace gsb
