#include <gsbump/io/asset.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include <gsbump/io/errors.h>

namespace gsb::io {
namespace {

template <int N>
bool finite(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// A position as a hash key: its bits, with -0 folded into +0 (NaN keys never match
// anything but themselves, which is all repairNormals needs).
struct PositionKey {
  std::uint32_t bits[3];
  explicit PositionKey(const glm::vec3& p) {
    for (int i = 0; i < 3; ++i) {
      const float f = p[i] == 0.0f ? 0.0f : p[i];
      std::memcpy(&bits[i], &f, 4);
    }
  }
  bool operator==(const PositionKey& o) const { return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2]; }
};
struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    return std::hash<std::uint64_t>()((std::uint64_t(k.bits[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(k.bits[1]) << 21) ^
                                      (std::uint64_t(k.bits[2]) * 0xC2B2AE3D27D4EB4Full));
  }
};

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

void repairNormals(LoadedPart& part) {
  Mesh& m = part.mesh;
  if (m.normals.size() != m.positions.size()) return;  // validateAsset reports it
  std::vector<std::uint32_t> bad;
  for (std::size_t v = 0; v < m.normals.size(); ++v) {
    const glm::dvec3 n(m.normals[v]);
    const double len = glm::length(n);  // in double: no overflow or underflow from float components
    if (finite(m.normals[v]) && len > 0) m.normals[v] = glm::vec3(n / len);
    else bad.push_back(std::uint32_t(v));
  }
  if (bad.empty()) return;
  // The triangles around each repaired vertex: those touching its position.
  std::unordered_map<PositionKey, std::size_t, PositionKeyHash> groupOf;
  for (std::uint32_t v : bad) groupOf.try_emplace(PositionKey(m.positions[v]), groupOf.size());
  std::vector<glm::dvec3> sum(groupOf.size(), glm::dvec3(0.0)), first(groupOf.size(), glm::dvec3(0.0));
  const std::size_t n = m.positions.size();
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    if (i0 >= n || i1 >= n || i2 >= n) continue;  // validateAsset reports it
    std::size_t g[3];
    int k = 0;
    for (std::uint32_t i : {i0, i1, i2}) {
      auto it = groupOf.find(PositionKey(m.positions[i]));
      if (it != groupOf.end() && std::find(g, g + k, it->second) == g + k) g[k++] = it->second;
    }
    if (k == 0) continue;
    const glm::dvec3 p0(m.positions[i0]), p1(m.positions[i1]), p2(m.positions[i2]);
    const glm::dvec3 f = glm::cross(p1 - p0, p2 - p0);  // |f| = twice the area: an area-weighted sum
    const double len = glm::length(f);
    if (!(len > 0) || !std::isfinite(len)) continue;
    for (int j = 0; j < k; ++j) {
      sum[g[j]] += f;
      if (first[g[j]] == glm::dvec3(0.0)) first[g[j]] = f / len;
    }
  }
  for (std::uint32_t v : bad) {
    const std::size_t gi = groupOf.at(PositionKey(m.positions[v]));
    const double len = glm::length(sum[gi]);
    if (len > 0 && std::isfinite(len)) m.normals[v] = glm::vec3(sum[gi] / len);
    else if (first[gi] != glm::dvec3(0.0)) m.normals[v] = glm::vec3(first[gi]);
    else m.normals[v] = glm::vec3(0, 0, 1);
  }
  std::vector<std::uint32_t>& r = part.repairedNormals;
  r.insert(r.end(), bad.begin(), bad.end());
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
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
      return badInput(a.file, BadInput::kAbsurdCount,
                      part + " has " + std::to_string(n) + " vertices and " + std::to_string(m.indices.size()) +
                          " indices; the limits are " + std::to_string(kMaxVertices) + " and " + std::to_string(kMaxIndices));
    if (m.normals.size() != n || m.texcoords.size() != n)
      return makeError(ErrorCode::kInternal, a.file + ": " + part + ": attribute counts differ");
    if (m.indices.size() % 3 != 0)
      return badInput(a.file, BadInput::kNotTriangles, part + ": " + std::to_string(m.indices.size()) + " indices is not a multiple of 3");
    for (std::size_t i = 0; i < m.indices.size(); ++i)
      if (m.indices[i] >= n)
        return badInput(a.file, BadInput::kIndexRange,
                        part + ": index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) + " but there are " +
                            std::to_string(n) + " vertices");
    for (std::size_t v = 0; v < n; ++v) {
      const char* bad = !finite(m.positions[v])   ? "position"
                        : !finite(m.normals[v])   ? "normal"
                        : !finite(m.texcoords[v]) ? "texcoord"
                                                  : nullptr;
      if (bad) return badInput(a.file, BadInput::kNonFinite, part + ": vertex " + std::to_string(v) + " " + bad + " is NaN or Inf");
    }
    for (std::uint32_t v : p.repairedNormals)
      if (v >= n) return makeError(ErrorCode::kInternal, a.file + ": " + part + ": repaired normal index out of range");
    if (p.tangents) {
      if (p.tangents->size() != n) return makeError(ErrorCode::kInternal, a.file + ": " + part + ": tangent count differs");
      for (std::size_t v = 0; v < n; ++v) {
        const glm::vec4& t = (*p.tangents)[v];
        if (!finite(t)) return badInput(a.file, BadInput::kNonFinite, part + ": vertex " + std::to_string(v) + " tangent is NaN or Inf");
        if (t.w != 1.0f && t.w != -1.0f)
          return badInput(a.file, BadInput::kBadTangent,
                          part + ": vertex " + std::to_string(v) + " tangent w is " + std::to_string(t.w) + ", not +1 or -1");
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
