#include "io/tangent_export.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace gsb::io {

glm::vec4 tangentForExport(glm::vec4 t) {
  glm::vec3 v(t);
  const float len = glm::length(v);
  v = len > 0 && std::isfinite(len) ? v / len : glm::vec3(0.0f);
  return {v, t.w < 0 ? -1.0f : 1.0f};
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
    if (std::sscanf(line.c_str(), "%d,%15[a-z],%zu,%zu,%f,%f,%f,%f,%d%n", &r.part, kind, &r.index, &r.vertex, &x, &y, &z, &w, &r.flags, &consumed) != 9 ||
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
    std::vector<glm::vec4> t;
    if (set.perCorner) {
      const Mesh& m = src.mesh;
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
    if (p < set.tangents.size())
      for (const glm::vec4& v : set.tangents[p]) t.push_back(tangentForExport(v));
    part.tangents = t;
    tangents->push_back(std::move(t));
    out.parts.push_back(std::move(part));
  }
  return out;
}

}  // namespace gsb::io
