// gsbump render: what each method uploads (render/mesh_upload.h).
#include "render/mesh_upload.h"

#include <utility>

#include <gsbump/core/method_tangents.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>

namespace gsb {
namespace {

// What an upload reads: the surface (the scene's own mesh or `scratch`) and its tangents.
struct UploadSource {
  Mesh scratch;
  MethodTangents tangents;
};

// The frame of a draw without bump mapping, the same on every path (flatFrame,
// core/tangent_frame.h): per corner (de-indexed), each triangle's tangents from one
// reference normal, its first corner's.
MeshUpload flatMesh(const Mesh& m) {
  MeshUpload up;
  up.vertexCount = m.indices.size(), up.deindexed = true;
  up.write = [&m](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint32_t v = m.indices[c], first = m.indices[c - c % 3];
      const FlatCorner<float> f = flatFrame<float>(m.normals[v], m.normals[first]);
      out[c] = {m.positions[v], f.normal, m.texcoords[v], f.tangent};
    }
  };
  return up;
}

// The mesh's vertices without tangents (the slot zero), indexed.
MeshUpload untangentedMesh(const Mesh& m) {
  MeshUpload up;
  up.vertexCount = m.vertexCount(), up.indices = m.indices;
  up.write = [&m](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) out[v] = {m.positions[v], m.normals[v], m.texcoords[v], glm::vec4(0)};
  };
  return up;
}

}  // namespace

MeshUpload visibilityMesh(const Mesh& m) {
  MeshUpload up;
  up.vertexCount = m.indices.size(), up.deindexed = true;
  up.write = [&m](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint32_t v = m.indices[c];
      glm::vec4 corner(0.0f, 0.0f, 0.0f, float(c / 3));
      corner[int(c % 3)] = 1.0f;
      out[c] = {m.positions[v], m.normals[v], m.texcoords[v], corner};
    }
  };
  return up;
}

bool gpuSurface(Path path, const Draw& draw) { return usesGeometryStage(path) && draw.bump; }

Status setupAllowed(Path path, const SetupOptions& setup) {
  const Method& m = method(path);
  if (setup.fault != Fault::kNone && !m.faults)
    return makeError(ErrorCode::kUsage, "faults are injected into the gs path only, not '" + std::string(m.name) + "'");
  if (setup.formulation == Formulation::kNaive && !m.naive)
    return makeError(ErrorCode::kUsage, "method '" + std::string(m.name) + "' has no naive formulation (robust only)");
  if (setup.gsStage && (m.stage != SetupStage::kGeometry || (setup.gsStage & ~std::uint32_t(kGsStageAll))))
    return makeError(ErrorCode::kUsage,
                     "geometry-stage interface variants apply to the geometry-stage methods only, not '" + std::string(m.name) + "'");
  return Status::ok();
}

MeshUpload ownMesh(const Scene& scene, const Draw& draw) { return untangentedMesh(scene.meshes[std::size_t(draw.mesh)]); }

bool displacesOnGpu(Path path) { return usesGeometryStage(path) || method(path).stage == SetupStage::kCompute; }

MeshUpload meshFor(const Scene& scene, const Draw& draw, Path path, Formulation formulation) {
  if (gpuSurface(path, draw)) return ownMesh(scene, draw);
  auto source = std::make_shared<UploadSource>();
  const Mesh& m = surfaceMesh(scene, draw, source->scratch);
  MeshUpload up = !draw.bump ? flatMesh(m) : untangentedMesh(m);
  up.held = source;
  if (!draw.bump || method(path).upload == Upload::kIndexedNoTangent) return up;  // the derivative path: the frame is built per pixel
  // The method's CPU generator (its row's upload). Per corner: de-indexed, every triangle
  // corner carries its own triangle's frame and the normal that frame was built around.
  // The carried frames come from the bind shape and the pose, not from the deformed surface.
  Result<MethodTangents> t = method(path).upload == Upload::kCarriedMikkTangents
                                 ? Result<MethodTangents>(carriedMikkTangents(scene.meshes[std::size_t(draw.mesh)], deformerOf(scene, draw),
                                                                              draw.pose.get(), draw.placement,
                                                                              std::size_t(draw.mesh) < scene.bindTangents.size()
                                                                                  ? scene.bindTangents[std::size_t(draw.mesh)].get()
                                                                                  : nullptr))
                                 : attributeTangents(method(path), m, formulation, scene.torus ? &*scene.torus : nullptr);
  if (!t.isOk()) unsupportedCombination("meshFor: " + t.status().message + " (pathAvailable admits no such scene)");
  source->tangents = std::move(t.value());
  const MethodTangents& mt = source->tangents;
  up.deindexed = mt.perCorner;
  up.vertexCount = mt.perCorner ? m.indices.size() : m.vertexCount();
  if (mt.perCorner) up.indices = {};
  up.write = [&m, &mt](Vertex* out, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t v = mt.perCorner ? m.indices[k] : std::uint32_t(k);
      out[k] = {m.positions[v], mt.normals.empty() ? m.normals[v] : mt.normals[k], m.texcoords[v], mt.tangents[k]};
    }
  };
  return up;
}

FilledBuffer vertexBuffer(const MeshUpload& up, BufferStore store) {
  return FilledBuffer(
      up.vertexCount, sizeof(Vertex),
      [&up](void* out, std::size_t begin, std::size_t end) { up.write(static_cast<Vertex*>(out), begin, end); }, store);
}

FilledBuffer indexBuffer(std::span<const std::uint32_t> indices, BufferStore store) {
  return filledBuffer<std::uint32_t>(
      indices.size(), [indices](std::size_t k) { return indices[k]; }, store);
}

}  // namespace gsb
