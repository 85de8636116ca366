// gsbump core: the CPU tangents of an attribute method, chosen by its registry row's
// `upload` (core/path.h). The one place that maps an upload kind to its generator, for the
// renderer's vertex data, the bench's tangent error and the tangent export alike.
#pragma once

#include <vector>

#include <gsbump/core/deformation.h>
#include <gsbump/core/mesh.h>
#include <gsbump/core/path.h>
#include <gsbump/core/status.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>

namespace gsb {

struct MethodTangents {
  bool perCorner = false;           // 3 per triangle in index order (de-indexed), else one per vertex
  std::vector<glm::vec4> tangents;  // xyz, w = handedness
  std::vector<glm::vec3> normals;   // per corner: the unit normal each frame is built around; empty where
                                    // the frame is built around the vertex normal as stored (per vertex, naive)
  std::vector<int> flags;           // FrameFlag bits, one per tangent (empty for the analytic frame)
};

// Whether a per-corner generator also fills MethodTangents::normals (the renderer needs
// them; the tangent export writes the mesh's own normals and skips them).
enum class CornerNormals { kWanted, kSkipped };

// kCornerTangents, robust: fastCornerTangents (core/fast_tangents.h: float32, the same
// flags and w as cornerTangents, xyz within fastCornerTangentBound of it, the bound the
// error budget adds for the cpu side, verify/error_budget.h), normals (when wanted) exactly
// cornerTangents' (cornerNormalsOf) if any corner took the face normal or none, else none:
// every frame is then built around its vertex normal made unit, which the vertex shader
// normalises itself; naive: cornerTangents (double, Lengyel as published, no normals).
// kVertexTangents: smoothVertexTangents; kAnalyticTangents: torusAnalyticTangents (torus
// required); kCornerUpTangents: cornerUpTangents; kCornerMikkTangents: mikkTangents
// (around the stored vertex normals, no normals; flags kFlagMikkDefault where it gave the
// reference's default frame). kIndexedNoTangent, or kAnalyticTangents without a torus, is
// kUsage naming the method.
Result<MethodTangents> attributeTangents(const Method& method, const Mesh& mesh, Formulation formulation, const TorusParams* torus,
                                         CornerNormals cornerNormals = CornerNormals::kWanted);

// kCarriedMikkTangents, the skinned engine's tangents: mikkTangents of the bind shape
// `bind` (the mesh as stored, per corner, with kFlagMikkDefault where MikkTSpace gave its
// default frame), each corner's tangent then carried as the engine carries a stored
// tangent: morphed by the targets' TANGENT deltas (a target without them leaves it as it
// is), turned by its vertex's skin matrix (core/deformation.h carriedTangent), then by
// `placement`'s 3x3, w mirrored with a placement of negative determinant. Not normalised:
// the vertex stage orthonormalises it against the deformed normal (lengyelFrame). With no
// deformer or pose only the placement carries it. attributeTangents on a mesh alone gives
// the bind shape's own frames (as for a mesh at rest).
// `bindTangents`, when given, is mikkTangents(bind) already computed (per corner), and
// `bindFlags` its flags: what an engine bakes once and keeps.
MethodTangents carriedMikkTangents(const Mesh& bind, const Deformer* deformer, const DrawPose* pose, const glm::mat4& placement,
                                   const MethodTangents* bindTangents = nullptr);

// The unit normal each corner's robust Lengyel frame is built around, bit-equal to the
// `normals` of cornerTangents(mesh, kRobust): the vertex normal made unit in double and
// rounded to float, and for the triangles whose `flags` (cornerTangents' per corner) say
// face-normal or unperturbed, the reference's own per-triangle result.
void cornerNormalsOf(const Mesh& mesh, const std::vector<int>& flags, std::vector<glm::vec3>& normals);

// Large buffers. The first touch of fresh memory in 4 KiB pages costs about 7 ms per MB
// on the virtual machines this project is built and measured on (48 MB zero-filled: 370
// ms; 30 ms backed by 2 MiB pages), more than computing a million triangles' tangents.
// adviseHugePages asks the kernel (Linux: madvise MADV_HUGEPAGE, honoured where
// transparent huge pages are in "madvise" or "always" mode) to back [data, data + bytes)
// with huge pages; call it before the first write. A no-op elsewhere, for small ranges,
// or if the kernel refuses.
void adviseHugePages(const void* data, std::size_t bytes);
// v.resize(n) with the new storage advised first (reserve, adviseHugePages, resize).
template <class T>
void resizeFresh(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  v.resize(n);
}

}  // namespace gsb
