#include <gsbump/core/method_tangents.h>

#include <algorithm>

#include <gsbump/core/fast_tangents.h>
#include <gsbump/core/mikktspace.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/up_frame.h>

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace gsb {

void adviseHugePages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kHuge = std::size_t(2) << 20;
  if (!data || bytes < kHuge) return;
  const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice only: a refusal changes nothing
#else
  (void)data, (void)bytes;
#endif
}

void cornerNormalsOf(const Mesh& mesh, const std::vector<int>& flags, std::vector<glm::vec3>& normals) {
  // The normal robustTangent builds around: the vertex normal made unit by safeNormalize
  // in double (once per vertex, the same call the reference makes per corner), rounded to
  // float; the reference's own per-triangle code where a corner took the face normal or
  // no normal at all.
  std::vector<glm::vec3> unit;
  resizeFresh(unit, mesh.vertexCount());
  for (std::size_t v = 0; v < unit.size(); ++v) {
    glm::dvec3 n;
    if (safeNormalize<double>(glm::dvec3(mesh.normals[v]), n)) unit[v] = glm::vec3(n);
  }
  resizeFresh(normals, mesh.indices.size());
  for (std::size_t k = 0; k < mesh.indices.size(); ++k) normals[k] = unit[mesh.indices[k]];
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const std::size_t k = 3 * tri;
    if (!((flags[k] | flags[k + 1] | flags[k + 2]) & (kFlagFaceNormal | kFlagUnperturbed))) continue;
    glm::vec4 t[3];
    robustTriangleCorners(mesh, tri, t, &normals[k], nullptr);
  }
}

namespace {

// mikkTangents per corner, with kFlagMikkDefault where it gave its default frame.
MethodTangents mikkCornerTangents(const Mesh& mesh) {
  MethodTangents t;
  t.perCorner = true;
  resizeFresh(t.tangents, mesh.indices.size());
  std::vector<std::uint8_t> mikk(mesh.indices.size());
  MikkWorkspace work;
  mikkTangents(mesh, t.tangents, work, mikk);
  resizeFresh(t.flags, mikk.size());
  for (std::size_t k = 0; k < mikk.size(); ++k) t.flags[k] = (mikk[k] & kMikkDefault) ? kFlagMikkDefault : kFlagNone;
  return t;
}

}  // namespace

Result<MethodTangents> attributeTangents(const Method& method, const Mesh& mesh, Formulation formulation, const TorusParams* torus,
                                         CornerNormals cornerNormals) {
  MethodTangents t;
  switch (method.upload) {
    case Upload::kCornerTangents:
      t.perCorner = true;
      if (formulation == Formulation::kNaive) {  // Lengyel as published: the double reference only
        t.tangents = cornerTangents(mesh, formulation, nullptr, &t.flags);
        return t;  // built around the vertex normal as stored
      }
      resizeFresh(t.tangents, mesh.indices.size());
      resizeFresh(t.flags, mesh.indices.size());
      fastCornerTangents(mesh, t.tangents, t.flags);
      // Normals only where a frame is built around another normal than the vertex's (the
      // face normal, or none): elsewhere the vertex shader's normalize of the stored normal
      // is the normal the frame was built around (docs/equivalence.md, kCpuFrameUlps).
      if (cornerNormals == CornerNormals::kWanted &&
          std::any_of(t.flags.begin(), t.flags.end(), [](int f) { return (f & (kFlagFaceNormal | kFlagUnperturbed)) != 0; }))
        cornerNormalsOf(mesh, t.flags, t.normals);
      return t;
    case Upload::kCornerUpTangents:
      t.perCorner = true;
      t.tangents = cornerUpTangents(mesh, &t.normals, &t.flags);
      return t;
    case Upload::kCarriedMikkTangents: return carriedMikkTangents(mesh, nullptr, nullptr, glm::mat4(1.0f));
    case Upload::kCornerMikkTangents: return mikkCornerTangents(mesh);
    case Upload::kVertexTangents: t.tangents = smoothVertexTangents(mesh, &t.flags); return t;
    case Upload::kAnalyticTangents:
      if (!torus) break;
      t.tangents = torusAnalyticTangents(*torus);
      return t;
    case Upload::kIndexedNoTangent: break;
  }
  return makeError(ErrorCode::kUsage, "method '" + std::string(method.name) + "' has no CPU tangents for this mesh");
}

MethodTangents carriedMikkTangents(const Mesh& bind, const Deformer* deformer, const DrawPose* pose, const glm::mat4& placement,
                                   const MethodTangents* bindTangents) {
  MethodTangents t = bindTangents ? *bindTangents : mikkCornerTangents(bind);
  const bool placed = placement != glm::mat4(1.0f);
  const glm::mat3 linear(placement);
  const float mirror = glm::determinant(glm::dmat3(linear)) < 0 ? -1.0f : 1.0f;
  // carriedTangent per corner, its skin matrix made once per vertex (the same operations).
  const bool deformed = deformer && pose;
  std::vector<glm::mat3> skin;
  if (deformed && deformer->skinned()) {
    skin.resize(bind.vertexCount());
    for (std::size_t v = 0; v < skin.size(); ++v) skin[v] = glm::mat3(skinMatrix(*deformer, *pose, v));
  }
  for (std::size_t c = 0; c < t.tangents.size(); ++c) {
    glm::vec4 x = t.tangents[c];
    if (deformed) {
      const std::size_t v = bind.indices[c];
      glm::vec3 m = morphed3(glm::vec3(x), deformer->targets, pose->weights, &MorphTarget::tangents, v);
      if (!skin.empty()) m = skinnedVector(m, skin[v]);
      x = glm::vec4(m, x.w);
    }
    if (placed) x = glm::vec4(skinnedVector(glm::vec3(x), linear), x.w * mirror);
    t.tangents[c] = x;
  }
  return t;
}

}  // namespace gsb
