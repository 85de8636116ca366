// gsbump core (internal): the entry checks of every generator that takes a MeshView
// (core/fast_tangents.h, core/tangent_frame.h, core/up_frame.h, the C API): the view's
// own preconditions (checkMeshView), then the size of each output span. Each failure is
// kInvalidInput with a message that starts with the generator's name, e.g.
//   "fastCornerTangents: out has 5 tangents, not 3 * triangleCount = 6"
//   "cornerTangents: flags has 4 entries, not 0 or 6 (one per tangent)"
//   "smoothVertexTangents: mesh view: normals is null"
#pragma once

#include <cstddef>
#include <string>

#include <gsbump/core/mesh_view.h>
#include <gsbump/core/status.h>

namespace gsb {

// What a generator writes one tangent for.
enum class TangentsPer { kCorner, kVertex };

// The number of tangents a generator writes for the view: 3 * triangleCount() per corner,
// vertexCount per vertex.
inline std::size_t tangentCountOf(const MeshView& view, TangentsPer per) {
  return per == TangentsPer::kCorner ? 3 * view.triangleCount() : view.vertexCount;
}

inline Status checkGeneratorArgs(const char* fn, const MeshView& view, TangentsPer per, std::size_t outSize, std::size_t flagsSize,
                                 std::size_t normalsSize = 0) {
  if (Status s = checkMeshView(view); !s) return makeError(s.code, std::string(fn) + ": " + s.message);
  const std::size_t want = tangentCountOf(view, per);
  if (outSize != want)
    return makeError(ErrorCode::kInvalidInput, std::string(fn) + ": out has " + std::to_string(outSize) + " tangents, not " +
                                                   (per == TangentsPer::kCorner ? "3 * triangleCount = " : "vertexCount = ") +
                                                   std::to_string(want));
  const auto optional = [&](std::size_t got, const char* name) {
    if (got == 0 || got == want) return Status::ok();
    return makeError(ErrorCode::kInvalidInput, std::string(fn) + ": " + name + " has " + std::to_string(got) + " entries, not 0 or " +
                                                   std::to_string(want) + " (one per tangent)");
  };
  if (Status s = optional(flagsSize, "flags"); !s) return s;
  return optional(normalsSize, "normals");
}

}  // namespace gsb
