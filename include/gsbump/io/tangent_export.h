// gsbump io: exported tangents (`gsbump tangents`), the CSV format and the glTF copy.
// docs/formats.md describes both files. The export works on the asset flattened to
// world space (io/flatten.h): one exported part per instance.
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/path.h>
#include <gsbump/core/shared_defs.h>
#include <gsbump/core/status.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/io/asset.h>
#include <gsbump/io/flatten.h>

namespace gsb::io {

// Tangents of one method for every part of an asset: per vertex (cpu-smooth) or per
// triangle corner, 3 per triangle in index order (cpu, gs, gs-kilgard).
struct TangentSet {
  std::string method;
  bool perCorner = true;
  // Per corner, but the glTF copy merges the corners of one input vertex whose exported
  // tangents are equal (mikktspace: vertices split only where MikkTSpace splits them).
  bool weldEqual = false;
  std::vector<std::vector<glm::vec4>> tangents;  // [part][vertex or corner], xyz unit, w = +-1
  std::vector<std::vector<int>> flags;           // [part][...], FrameFlag bits (0 where a method has none)
};

// xyz normalised (in double, rounded once to float) and w reduced to its sign (+1 for 0
// and NaN), so that every method's output is a valid glTF TANGENT. A zero-length or
// non-finite xyz becomes (1, 0, 0): never zero (the export replaces such tangents by
// the flagged fallback first, finalizeTangents). Applied before writing.
glm::vec4 tangentForExport(glm::vec4 t);

// The export's fallback frame around the unit normal n, wherever a part has no texcoords
// or a method gave a zero or non-finite tangent: Duff et al.'s b1 (duffBasis, the
// basis-from-normal frame of the robust setup, core/tangent_frame.h), which is unit and
// perpendicular to n, with w = +1.
glm::vec4 fallbackTangent(glm::vec3 n);
// The flags of the rows of a part without texcoords: uv-degenerate + basis-from-normal.
constexpr int kNoTexcoordFlags = kFlagUvDegenerate | kFlagBasisFromNormal;

// One corner of a frame capture (a record of captureLayout(lights), shaders/shared.defs, as
// Renderer::streamCapture hands it over) as the export keeps it: the captured tangent, w
// its handedness as glTF defines it (bitangent = cross(normal, tangent) * w: -1 where the
// captured bitangent points against cross(n, t), else +1), and the FrameFlag bits.
struct ExportedCorner {
  glm::vec4 tangent{0.0f};
  int flags = 0;
};
ExportedCorner exportedCorner(const float* record, const CaptureLayout& layout);

// An attribute method's tangents (attributeTangents, core/method_tangents.h, robust): cpu
// per corner, cpu-smooth per vertex with its flags, cpu-up per corner, on the flat asset's
// placed meshes, the very meshes the attribute paths shade; mikktspace per corner on the
// meshes as written (normals normalised: MikkTSpace uses normals as stored, so these are the
// tangents a reader computes from the file). Parts without texcoords are
// left empty (finalizeTangents fills them). A method with no CPU generator for a file
// (a GPU method, analytic) is kUsage.
Result<TangentSet> cpuTangents(const FlatAsset& flat, const Method& method);

// Makes `set` what the export writes, row by row against the flat asset's normals: a part
// without texcoords gets fallbackTangent everywhere with kNoTexcoordFlags; a zero or
// non-finite tangent becomes fallbackTangent with kFlagBasisFromNormal added; a vertex
// whose normal was replaced (FlatAsset::normalFlags) adds kFlagFaceNormal; every tangent
// then goes through tangentForExport. kInternal when a part with texcoords has the wrong
// number of rows.
Status finalizeTangents(const FlatAsset& flat, TangentSet& set);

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

// The asset to write with TANGENT: per-vertex methods keep the vertices; per-corner ones
// unweld every triangle into three vertices (indices 0, 1, 2, ...), since a corner tangent
// differs between the triangles that share a vertex; weldEqual ones keep one vertex per
// (input vertex, exported tangent bits), in order of first use. The tangents, one per
// vertex of each part of the copy, go to `tangents` (what gltf_writer writes as TANGENT),
// and only there: the copy's LoadedPart::tangents stay empty, so they are held once.
LoadedAsset assetWithTangents(const LoadedAsset& asset, const TangentSet& set,
                              std::vector<std::optional<std::vector<glm::vec4>>>* tangents);

}  // namespace gsb::io
