// gsbump io: exported tangents (`gsbump tangents`), the CSV format and the glTF copy.
// docs/formats.md describes both files.
#pragma once

#include <string>
#include <vector>

#include "io/asset.h"

namespace gsb::io {

// Tangents of one method for every part of an asset: per vertex (cpu-smooth) or per
// triangle corner, 3 per triangle in index order (cpu, gs, gs-kilgard).
struct TangentSet {
  std::string method;
  bool perCorner = true;
  std::vector<std::vector<glm::vec4>> tangents;  // [part][vertex or corner], xyz unit, w = +-1
  std::vector<std::vector<int>> flags;           // [part][...], FrameFlag bits (0 where a method has none)
};

// xyz normalised (zero stays zero) and w reduced to its sign (+1 for 0 and NaN), so
// that every method's output is a valid glTF TANGENT. Applied before writing.
glm::vec4 tangentForExport(glm::vec4 t);

// The CSV: a header line, then one row per vertex or corner.
std::string tangentCsv(const LoadedAsset& asset, const TangentSet& set);

struct TangentRow {
  int part = 0;
  bool corner = false;
  std::size_t index = 0, vertex = 0;
  glm::vec4 tangent{0.0f};
  int flags = 0;
};
// Strict parse of tangentCsv's output (kInvalidInput naming the line on any deviation).
Result<std::vector<TangentRow>> parseTangentCsv(const std::string& text);

// The asset with TANGENT: per-vertex methods keep the vertices; per-corner ones unweld
// every triangle into three vertices (indices 0, 1, 2, ...), since a corner tangent
// differs between the triangles that share a vertex.
LoadedAsset assetWithTangents(const LoadedAsset& asset, const TangentSet& set,
                              std::vector<std::optional<std::vector<glm::vec4>>>* tangents);

}  // namespace gsb::io
