#include "io/asset.h"

#include <cmath>

#include "io/errors.h"

namespace gsb::io {
namespace {

template <int N>
bool finite(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

std::size_t LoadedAsset::triangleCount() const {
  std::size_t n = 0;
  for (const LoadedPart& p : parts) n += p.mesh.triangleCount();
  return n;
}

bool LoadedAsset::hasAuthoredTangents() const {
  for (const LoadedPart& p : parts)
    if (p.tangents) return true;
  return false;
}

std::vector<LoadedInstance> instancesOf(const LoadedAsset& asset) {
  if (!asset.instances.empty()) return asset.instances;
  std::vector<LoadedInstance> out;
  for (std::size_t i = 0; i < asset.parts.size(); ++i) out.push_back({int(i), glm::dmat4(1.0), ""});
  return out;
}

std::vector<glm::vec3> computeSmoothNormals(const Mesh& mesh) {
  // Sum of cross(e1, e2) over the incident triangles: |cross| is twice the area, so the
  // sum is area-weighted (Gouraud's average with area weights).
  std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
  std::vector<glm::dvec3> first(mesh.positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const glm::dvec3 p0(mesh.positions[i0]), p1(mesh.positions[i1]), p2(mesh.positions[i2]);
    const glm::dvec3 f = glm::cross(p1 - p0, p2 - p0);
    for (std::uint32_t i : {i0, i1, i2}) {
      sum[i] += f;
      if (first[i] == glm::dvec3(0.0)) first[i] = f;
    }
  }
  std::vector<glm::vec3> n(mesh.positions.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double len = glm::length(sum[i]), lenFirst = glm::length(first[i]);
    if (len > 0 && std::isfinite(len)) n[i] = glm::vec3(sum[i] / len);
    else if (lenFirst > 0 && std::isfinite(lenFirst)) n[i] = glm::vec3(first[i] / lenFirst);
    else n[i] = glm::vec3(0, 0, 1);
  }
  return n;
}

Status validateAsset(const LoadedAsset& a) {
  if (a.parts.empty()) return badInput(a.file, BadInput::kEmpty, "no triangles");
  for (std::size_t pi = 0; pi < a.parts.size(); ++pi) {
    const LoadedPart& p = a.parts[pi];
    const Mesh& m = p.mesh;
    const std::string part = "part " + std::to_string(pi) + (p.name.empty() ? "" : " ('" + p.name + "')");
    const std::size_t n = m.positions.size();
    if (n == 0 || m.indices.empty()) return badInput(a.file, BadInput::kEmpty, part + " has no triangles");
    if (n > kMaxVertices || m.indices.size() > kMaxIndices)
      return badInput(a.file, BadInput::kAbsurdCount, part + " has " + std::to_string(n) + " vertices and " +
                                                          std::to_string(m.indices.size()) + " indices; the limits are " +
                                                          std::to_string(kMaxVertices) + " and " + std::to_string(kMaxIndices));
    if (m.normals.size() != n || m.texcoords.size() != n)
      return makeError(ErrorCode::kInternal, a.file + ": " + part + ": attribute counts differ");
    if (m.indices.size() % 3 != 0)
      return badInput(a.file, BadInput::kNotTriangles, part + ": " + std::to_string(m.indices.size()) + " indices is not a multiple of 3");
    for (std::size_t i = 0; i < m.indices.size(); ++i)
      if (m.indices[i] >= n)
        return badInput(a.file, BadInput::kIndexRange, part + ": index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) +
                                                           " but there are " + std::to_string(n) + " vertices");
    for (std::size_t v = 0; v < n; ++v) {
      const char* bad = !finite(m.positions[v]) ? "position" : !finite(m.normals[v]) ? "normal" : !finite(m.texcoords[v]) ? "texcoord" : nullptr;
      if (bad) return badInput(a.file, BadInput::kNonFinite, part + ": vertex " + std::to_string(v) + " " + bad + " is NaN or Inf");
    }
    if (p.tangents) {
      if (p.tangents->size() != n) return makeError(ErrorCode::kInternal, a.file + ": " + part + ": tangent count differs");
      for (std::size_t v = 0; v < n; ++v) {
        const glm::vec4& t = (*p.tangents)[v];
        if (!finite(t)) return badInput(a.file, BadInput::kNonFinite, part + ": vertex " + std::to_string(v) + " tangent is NaN or Inf");
        if (t.w != 1.0f && t.w != -1.0f)
          return badInput(a.file, BadInput::kBadTangent, part + ": vertex " + std::to_string(v) + " tangent w is " + std::to_string(t.w) + ", not +1 or -1");
      }
    }
    if (p.material >= int(a.materials.size()) || p.material < -1)
      return makeError(ErrorCode::kInternal, a.file + ": " + part + ": material index out of range");
  }
  for (const LoadedMaterial& mat : a.materials)
    for (const std::optional<LoadedTexture>* t : {&mat.normalMap, &mat.baseColor}) {
      if (!*t) continue;
      const ImageRGBA8& img = *(*t)->image;
      if (img.width < 1 || img.height < 1 || img.width > kMaxTextureSide || img.height > kMaxTextureSide ||
          img.data.size() != std::size_t(img.width) * std::size_t(img.height) * 4)
        return makeError(ErrorCode::kInternal, a.file + ": material '" + mat.name + "': texture malformed after decoding");
    }
  return Status::ok();
}

}  // namespace gsb::io
