#include <gsbump/core/deformation.h>

#include <cmath>

#include <gsbump/core/placement.h>

namespace gsb {

void jointMatricesOf(const std::vector<glm::dmat4>& jointWorld, const std::vector<glm::dmat4>& inverseBind, DrawPose& pose) {
  pose.joints.resize(jointWorld.size());
  pose.jointNormals.resize(jointWorld.size());
  for (std::size_t j = 0; j < jointWorld.size(); ++j) {
    const glm::dmat4 m = j < inverseBind.size() ? jointWorld[j] * inverseBind[j] : jointWorld[j];
    pose.joints[j] = glm::mat4(m);
    pose.jointNormals[j] = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(m))));
  }
}

glm::vec3 morphed3(glm::vec3 base, const std::vector<MorphTarget>& targets, const std::vector<float>& weights,
                   std::vector<glm::vec3> MorphTarget::*attribute, std::size_t vertex) {
  glm::vec3 a = base;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const std::vector<glm::vec3>& d = targets[k].*attribute;
    if (d.empty()) continue;
    const float w = k < weights.size() ? weights[k] : 0.0f;
    const glm::vec3 step = d[vertex] * w;
    a = a + step;
  }
  return a;
}

namespace {

// ((0 + w.x * X[j.x]) + w.y * X[j.y]) + ..., set by set: the one sum both matrices use.
template <class Mat>
Mat blend(const Deformer& d, const std::vector<Mat>& mats, std::size_t vertex) {
  Mat m(0.0f);
  for (const InfluenceSet& set : d.influences) {
    const glm::uvec4 j = set.joints[vertex];
    const glm::vec4 w = set.weights[vertex];
    for (int i = 0; i < 4; ++i) {
      const Mat term = mats[j[i]] * w[i];
      m = m + term;
    }
  }
  return m;
}

}  // namespace

glm::mat4 skinMatrix(const Deformer& d, const DrawPose& pose, std::size_t vertex) { return blend(d, pose.joints, vertex); }
glm::mat3 skinNormalMatrix(const Deformer& d, const DrawPose& pose, std::size_t vertex) { return blend(d, pose.jointNormals, vertex); }

// The placement's operations exactly (core/placement.h), with the skin matrix for P.
glm::vec3 skinnedPosition(glm::vec3 p, const glm::mat4& m) { return placedPosition(p, m); }
glm::vec3 skinnedVector(glm::vec3 v, const glm::mat3& m) { return placedNormal(v, m); }

Mesh deformMesh(const Mesh& mesh, const Deformer& d, const DrawPose& pose) {
  Mesh out;
  out.texcoords = mesh.texcoords;
  out.indices = mesh.indices;
  const std::size_t n = mesh.positions.size();
  out.positions.resize(n);
  out.normals.resize(mesh.normals.size());
  for (std::size_t v = 0; v < n; ++v) {
    glm::vec3 p = morphed3(mesh.positions[v], d.targets, pose.weights, &MorphTarget::positions, v);
    glm::vec3 nn = v < mesh.normals.size() ? morphed3(mesh.normals[v], d.targets, pose.weights, &MorphTarget::normals, v) : glm::vec3(0);
    if (d.skinned()) {
      p = skinnedPosition(p, skinMatrix(d, pose, v));
      nn = skinnedVector(nn, skinNormalMatrix(d, pose, v));
    }
    out.positions[v] = p;
    if (v < out.normals.size()) out.normals[v] = nn;
  }
  return out;
}

glm::vec4 carriedTangent(glm::vec4 tangent, const Deformer& d, const DrawPose& pose, std::size_t vertex) {
  glm::vec3 t = morphed3(glm::vec3(tangent), d.targets, pose.weights, &MorphTarget::tangents, vertex);
  if (d.skinned()) t = skinnedVector(t, glm::mat3(skinMatrix(d, pose, vertex)));
  return glm::vec4(t, tangent.w);
}

std::vector<glm::vec4> deformTangents(const std::vector<glm::vec4>& tangents, const Deformer& d, const DrawPose& pose) {
  std::vector<glm::vec4> out(tangents.size());
  for (std::size_t v = 0; v < tangents.size(); ++v) out[v] = carriedTangent(tangents[v], d, pose, v);
  return out;
}

std::string checkDeformer(const Deformer& d, const Mesh& mesh, std::size_t jointCount) {
  const std::size_t n = mesh.positions.size();
  const auto sized = [&](std::size_t got, const std::string& what) -> std::string {
    if (got == 0 || got == n) return {};
    return what + " has " + std::to_string(got) + " entries, the mesh " + std::to_string(n) + " vertices";
  };
  for (std::size_t s = 0; s < d.influences.size(); ++s) {
    const InfluenceSet& set = d.influences[s];
    const std::string what = "influence set " + std::to_string(s);
    if (set.joints.size() != n || set.weights.size() != n)
      return what + " has " + std::to_string(set.joints.size()) + " joints and " + std::to_string(set.weights.size()) + " weights for " +
             std::to_string(n) + " vertices";
    for (std::size_t v = 0; v < n; ++v)
      for (int i = 0; i < 4; ++i) {
        const float w = set.weights[v][i];
        if (!std::isfinite(w) || w < 0)
          return what + " weights: vertex " + std::to_string(v) + " weight " + std::to_string(i) + " is " +
                 (std::isfinite(w) ? std::to_string(w) : std::string(std::isnan(w) ? "NaN" : "Inf")) + " (must be finite and >= 0)";
        if (jointCount && set.joints[v][i] >= jointCount)
          return what + " joints: vertex " + std::to_string(v) + " uses joint " + std::to_string(set.joints[v][i]) + ", but the skin has " +
                 std::to_string(jointCount);
      }
  }
  for (std::size_t k = 0; k < d.targets.size(); ++k) {
    const MorphTarget& t = d.targets[k];
    const std::string what = "morph target " + std::to_string(k);
    for (const auto& [arr, name] : {std::pair{&t.positions, " POSITION"}, {&t.normals, " NORMAL"}, {&t.tangents, " TANGENT"}}) {
      if (std::string e = sized(arr->size(), what + name); !e.empty()) return e;
      for (std::size_t v = 0; v < arr->size(); ++v)
        if (!std::isfinite((*arr)[v].x) || !std::isfinite((*arr)[v].y) || !std::isfinite((*arr)[v].z))
          return what + name + ": vertex " + std::to_string(v) + " is NaN or Inf";
    }
  }
  return {};
}

}  // namespace gsb
