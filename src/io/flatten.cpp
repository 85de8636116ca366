#include <gsbump/io/flatten.h>

#include <cmath>

#include <gsbump/core/placement.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/io/errors.h>

namespace gsb::io {

bool exportNormal(glm::vec3 n, glm::vec3& out) {
  const glm::dvec3 d(n);
  const double len = glm::length(d);  // double: no overflow or underflow from float components
  if (!(len > 0) || !std::isfinite(len)) return false;
  out = glm::vec3(d / len);
  return true;
}

Result<FlatAsset> flattenAsset(const LoadedAsset& a) {
  FlatAsset flat;
  flat.asset.file = a.file;
  flat.asset.format = a.format;
  flat.asset.materials = a.materials;
  flat.asset.warnings = a.warnings;
  // One reversed-winding copy per mirrored part, as sceneFromAsset draws them.
  std::vector<std::optional<Mesh>> reversed(a.parts.size());
  for (const LoadedInstance& inst : instancesOf(a)) {
    if (inst.part < 0 || std::size_t(inst.part) >= a.parts.size())
      return badInput(a.file, BadInput::kBadReference, "instance of part " + std::to_string(inst.part) + ", which does not exist");
    const LoadedPart& src = a.parts[std::size_t(inst.part)];
    const glm::mat4 placement(inst.world);
    if (!isValidPlacement(placement))
      return badInput(a.file, BadInput::kNonFinite,
                      "the world matrix of " + (inst.node.empty() ? std::string("a node") : inst.node) +
                          " is not a finite, invertible affine matrix in float");
    const bool mirrored = glm::determinant(glm::dmat3(inst.world)) < 0;
    const Mesh* mesh = &src.mesh;
    if (mirrored) {
      std::optional<Mesh>& r = reversed[std::size_t(inst.part)];
      if (!r) r = reversedWinding(src.mesh);
      mesh = &*r;
    }
    Mesh placed = placeMesh(*mesh, placement);

    LoadedPart part;
    part.name = inst.node.empty() ? src.name : src.name.empty() ? inst.node : inst.node + "/" + src.name;
    part.material = src.material;
    part.normals = src.normals;
    part.hasTexcoords = src.hasTexcoords;
    part.repairedNormals = src.repairedNormals;
    part.mesh = placed;
    std::vector<int> nflags(placed.positions.size(), 0);
    for (std::uint32_t v : src.repairedNormals)
      if (v < nflags.size()) nflags[v] |= kFlagFaceNormal;
    std::optional<std::vector<glm::vec3>> faceSums;  // only where a placed normal is unusable
    for (std::size_t v = 0; v < placed.normals.size(); ++v) {
      if (exportNormal(placed.normals[v], part.mesh.normals[v])) continue;
      if (!faceSums) faceSums = computeSmoothNormals(placed);
      part.mesh.normals[v] = (*faceSums)[v];
      nflags[v] |= kFlagFaceNormal;
    }
    flat.asset.parts.push_back(std::move(part));
    flat.placed.push_back(std::move(placed));
    flat.sourcePart.push_back(inst.part);
    flat.mirrored.push_back(mirrored);
    flat.normalFlags.push_back(std::move(nflags));
  }
  return flat;
}

}  // namespace gsb::io
