#include "bake/bake_frames.h"

#include <gsbump/core/frame_kernel.h>
#include <gsbump/core/method_tangents.h>

namespace gsb {
namespace {

bool hasCornerRows(const Method& m) { return m.stage != SetupStage::kFragment; }

}  // namespace

std::string bakeableMethodList() {
  std::string s;
  for (const Method& m : kMethods)
    if (hasCornerRows(m)) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

Status bakeableMethod(const Scene& scene, const Method& m) {
  if (!hasCornerRows(m))
    return makeError(ErrorCode::kUsage, "--method: " + std::string(m.name) +
                                            " builds its frame per pixel from screen-space derivatives: it has no frame to bake a "
                                            "map in (methods with one: " +
                                            bakeableMethodList() + ")");
  if (Status st = pathAvailable(scene, m.id); !st) return makeError(ErrorCode::kUsage, "--method: " + st.message);
  return Status::ok();
}

std::vector<BakeTriangle> bakeTriangles(const Scene& surface, const Method& m, Formulation formulation, std::vector<int>* draws) {
  std::vector<BakeTriangle> out;
  for (std::size_t d = 0; d < surface.draws.size(); ++d) {
    const Draw& draw = surface.draws[d];
    if (!draw.bump) continue;
    const Mesh& mesh = surface.meshes[std::size_t(draw.mesh)];
    const glm::dmat4 model(draw.model);
    const glm::dmat3 turn(model);  // rigid: rotation times a uniform scale
    MethodTangents generated;
    const FrameKernel* kernel = frameKernelOf(m.convention);
    const bool attribute = m.stage == SetupStage::kAttribute;
    if (attribute) {
      Result<MethodTangents> t = attributeTangents(m, mesh, formulation, surface.torus ? &*surface.torus : nullptr);
      if (!t.isOk()) unsupportedCombination("bakeTriangles: the attribute generator refused a method bakeableMethod accepted");
      generated = std::move(t.value());
    } else if (kernel == nullptr) {
      unsupportedCombination("bakeTriangles: a method without corner frames");
    }
    for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
      BakeTriangle b;
      glm::dvec3 p[3];
      glm::dvec2 uv[3];
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t v = mesh.indices[3 * tri + std::size_t(i)];
        p[i] = glm::dvec3(mesh.positions[v]);
        uv[i] = glm::dvec2(mesh.texcoords[v]);
        b.p[i] = glm::dvec3(model * glm::dvec4(p[i], 1.0));
        b.uv[i] = uv[i];
        b.n[i] = unitOr(turn * glm::dvec3(mesh.normals[v]), glm::dvec3(0, 0, 1));
      }
      if (attribute) {
        for (int i = 0; i < 3; ++i) {
          const std::size_t corner = 3 * tri + std::size_t(i), v = mesh.indices[corner];
          const std::size_t at = generated.perCorner ? corner : v;
          const glm::dvec3 stored = generated.normals.empty() ? glm::dvec3(mesh.normals[v]) : glm::dvec3(generated.normals[corner]);
          const FrameRows<double> r = lengyelFrame<double>(unitOr(stored, glm::dvec3(0, 0, 1)), glm::dvec4(generated.tangents[at]));
          b.rows[i] = {turn * r.t, turn * r.b, turn * r.n};
        }
      } else {
        const KernelTriangle<double> kt = kernel->triangle<double>(formulation, p[0], p[1], p[2], uv[0], uv[1], uv[2]);
        for (int i = 0; i < 3; ++i) {
          const KernelCorner<double> kc = kernel->corner<double>(glm::dvec3(mesh.normals[mesh.indices[3 * tri + std::size_t(i)]]), kt);
          b.rows[i] = {turn * kc.rows.t, turn * kc.rows.b, turn * kc.rows.n};
        }
      }
      out.push_back(b);
      if (draws) draws->push_back(int(d));
    }
  }
  return out;
}

}  // namespace gsb
