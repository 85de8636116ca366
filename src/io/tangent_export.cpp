#include <gsbump/io/tangent_export.h>

#include <gsbump/core/method_tangents.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace gsb::io {

glm::vec4 tangentForExport(glm::vec4 t) {
  const glm::dvec3 v(glm::vec3(t.x, t.y, t.z));
  const double len = glm::length(v);  // double: no overflow or underflow from float components
  const glm::vec3 xyz = len > 0 && std::isfinite(len) ? glm::vec3(v / len) : glm::vec3(1, 0, 0);
  return {xyz, t.w < 0 ? -1.0f : 1.0f};
}

glm::vec4 fallbackTangent(glm::vec3 n) {
  glm::vec3 b1, b2;
  duffBasis<float>(n, b1, b2);
  return tangentForExport(glm::vec4(b1, 1.0f));
}

ExportedCorner exportedCorner(const float* r, const CaptureLayout& layout) {
  const auto v3 = [r](std::size_t at) { return glm::vec3(r[at], r[at + 1], r[at + 2]); };
  const glm::vec3 t = v3(layout.t), b = v3(layout.b), n = v3(layout.n);
  return {glm::vec4(t, glm::dot(glm::cross(n, t), b) < 0 ? -1.0f : 1.0f), int(r[layout.flags])};
}

Result<TangentSet> cpuTangents(const FlatAsset& flat, const Method& method) {
  TangentSet set;
  set.method = std::string(method.name);
  for (std::size_t p = 0; p < flat.placed.size(); ++p) {
    std::vector<glm::vec4> t;
    std::vector<int> f;
    if (flat.asset.parts[p].hasTexcoords) {
      // MikkTSpace uses the normals as stored, so it runs on the mesh as written (unit
      // normals), which is what a reader that runs it on the file sees.
      const Mesh& mesh = method.upload == Upload::kCornerMikkTangents ? flat.asset.parts[p].mesh : flat.placed[p];
      Result<MethodTangents> mt = attributeTangents(method, mesh, Formulation::kRobust, nullptr, CornerNormals::kSkipped);
      if (!mt.isOk()) return makeError(ErrorCode::kUsage, "tangents: " + mt.status().message);
      t = std::move(mt->tangents);
      f = std::move(mt->flags);
    }
    set.tangents.push_back(std::move(t));
    set.flags.push_back(std::move(f));
  }
  set.perCorner = method.upload != Upload::kVertexTangents;
  set.weldEqual = method.upload == Upload::kCornerMikkTangents;
  return set;
}

Status finalizeTangents(const FlatAsset& flat, TangentSet& set) {
  const std::size_t parts = flat.asset.parts.size();
  set.tangents.resize(parts);
  set.flags.resize(parts);
  for (std::size_t p = 0; p < parts; ++p) {
    const LoadedPart& part = flat.asset.parts[p];
    const Mesh& m = part.mesh;
    const std::size_t rows = set.perCorner ? m.indices.size() : m.positions.size();
    std::vector<glm::vec4>& t = set.tangents[p];
    std::vector<int>& f = set.flags[p];
    if (!part.hasTexcoords) {
      t.assign(rows, glm::vec4(0.0f));
      f.assign(rows, kNoTexcoordFlags);
    } else if (t.size() != rows) {
      return makeError(ErrorCode::kInternal, set.method + " gave " + std::to_string(t.size()) + " tangents for part " + std::to_string(p) +
                                                 ", which needs " + std::to_string(rows));
    }
    f.resize(rows, 0);
    for (std::size_t i = 0; i < rows; ++i) {
      const std::uint32_t v = set.perCorner ? m.indices[i] : std::uint32_t(i);
      const glm::vec3 n = m.normals[v];
      const glm::vec3 xyz(t[i]);
      const double len = glm::length(glm::dvec3(xyz));
      if (!part.hasTexcoords) {
        t[i] = fallbackTangent(n);
      } else if (!(len > 0) || !std::isfinite(len)) {
        t[i] = fallbackTangent(n);
        f[i] |= kFlagBasisFromNormal;
      } else {
        t[i] = tangentForExport(t[i]);
      }
      if (v < flat.normalFlags[p].size()) f[i] |= flat.normalFlags[p][v];
    }
  }
  return Status::ok();
}

std::string tangentCsv(const LoadedAsset& a, const TangentSet& set) {
  std::string out = "part,kind,index,vertex,tx,ty,tz,w,flags\n";
  char line[256];
  for (std::size_t p = 0; p < set.tangents.size() && p < a.parts.size(); ++p) {
    const Mesh& m = a.parts[p].mesh;
    for (std::size_t i = 0; i < set.tangents[p].size(); ++i) {
      const glm::vec4 t = tangentForExport(set.tangents[p][i]);
      const std::size_t vertex = set.perCorner ? m.indices[i] : i;
      const int f = p < set.flags.size() && i < set.flags[p].size() ? set.flags[p][i] : 0;
      std::snprintf(line, sizeof line, "%zu,%s,%zu,%zu,%.9g,%.9g,%.9g,%.9g,%d\n", p, set.perCorner ? "corner" : "vertex", i, vertex,
                    double(t.x), double(t.y), double(t.z), double(t.w), f);
      out += line;
    }
  }
  return out;
}

Result<std::vector<TangentRow>> parseTangentCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "part,kind,index,vertex,tx,ty,tz,w,flags")
    return makeError(ErrorCode::kInvalidInput, "tangent CSV: line 1 is not the header 'part,kind,index,vertex,tx,ty,tz,w,flags'");
  std::vector<TangentRow> rows;
  for (std::size_t no = 2; std::getline(in, line); ++no) {
    TangentRow r;
    char kind[16] = {0};
    float x, y, z, w;
    int consumed = 0;
    if (std::sscanf(line.c_str(), "%d,%15[a-z],%zu,%zu,%f,%f,%f,%f,%d%n", &r.part, kind, &r.index, &r.vertex, &x, &y, &z, &w, &r.flags,
                    &consumed) != 9 ||
        std::size_t(consumed) != line.size() || (std::string(kind) != "corner" && std::string(kind) != "vertex"))
      return makeError(ErrorCode::kInvalidInput, "tangent CSV: line " + std::to_string(no) + " is malformed");
    r.corner = std::string(kind) == "corner";
    r.tangent = {x, y, z, w};
    rows.push_back(r);
  }
  return rows;
}

LoadedAsset assetWithTangents(const LoadedAsset& a, const TangentSet& set, std::vector<std::optional<std::vector<glm::vec4>>>* tangents) {
  LoadedAsset out;
  out.file = a.file;
  out.format = "gltf";
  out.materials = a.materials;
  tangents->clear();
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const LoadedPart& src = a.parts[p];
    LoadedPart part;
    part.name = src.name;
    part.material = src.material;
    part.normals = src.normals;
    part.hasTexcoords = src.hasTexcoords;
    std::vector<glm::vec4> t;
    if (set.perCorner && set.weldEqual && p < set.tangents.size()) {
      // One vertex per (input vertex, exported tangent): equal bits merge. The copies of
      // one input vertex form a list (first[v], then next[]), a few entries long.
      const Mesh& m = src.mesh;
      constexpr std::uint32_t kNone = 0xffffffffu;
      std::vector<std::uint32_t> first(m.positions.size(), kNone), next;
      part.mesh.indices.reserve(m.indices.size());
      for (std::size_t c = 0; c < m.indices.size(); ++c) {
        const std::uint32_t v = m.indices[c];
        const glm::vec4 tc = tangentForExport(set.tangents[p][c]);
        std::uint32_t at = first[v], last = kNone;
        while (at != kNone && std::memcmp(&t[at], &tc, sizeof tc) != 0) last = at, at = next[at];
        if (at == kNone) {
          at = std::uint32_t(part.mesh.positions.size());
          (last == kNone ? first[v] : next[last]) = at;
          next.push_back(kNone);
          part.mesh.positions.push_back(m.positions[v]);
          part.mesh.normals.push_back(m.normals[v]);
          part.mesh.texcoords.push_back(m.texcoords[v]);
          t.push_back(tc);
        }
        part.mesh.indices.push_back(at);
      }
      tangents->push_back(std::move(t));
      out.parts.push_back(std::move(part));
      continue;
    }
    if (set.perCorner) {
      const Mesh& m = src.mesh;
      part.mesh.positions.reserve(m.indices.size());
      part.mesh.normals.reserve(m.indices.size());
      part.mesh.texcoords.reserve(m.indices.size());
      part.mesh.indices.reserve(m.indices.size());
      adviseHugePages(part.mesh.positions.data(), m.indices.size() * sizeof(glm::vec3));
      adviseHugePages(part.mesh.normals.data(), m.indices.size() * sizeof(glm::vec3));
      adviseHugePages(part.mesh.texcoords.data(), m.indices.size() * sizeof(glm::vec2));
      adviseHugePages(part.mesh.indices.data(), m.indices.size() * sizeof(std::uint32_t));
      for (std::size_t c = 0; c < m.indices.size(); ++c) {
        const std::uint32_t v = m.indices[c];
        part.mesh.positions.push_back(m.positions[v]);
        part.mesh.normals.push_back(m.normals[v]);
        part.mesh.texcoords.push_back(m.texcoords[v]);
        part.mesh.indices.push_back(std::uint32_t(c));
      }
    } else {
      part.mesh = src.mesh;
    }
    if (p < set.tangents.size()) {
      t.reserve(set.tangents[p].size());
      adviseHugePages(t.data(), set.tangents[p].size() * sizeof(glm::vec4));
      for (const glm::vec4& v : set.tangents[p]) t.push_back(tangentForExport(v));
    }
    tangents->push_back(std::move(t));
    out.parts.push_back(std::move(part));
  }
  return out;
}

}  // namespace gsb::io
