// gsbump io: a loaded asset flattened to world space, as `gsbump tangents` exports it.
//
// One flat part per instance (instancesOf order: a glTF node's placement of a part, or
// each OBJ part once), so a mesh that two nodes use is written twice and the exported
// file has no node transforms. Each instance's mesh is placed exactly as every render
// path places it (core/placement.h: placeMesh with the float world matrix; a mirroring
// instance, det < 0, from the reversed-winding copy, so its triangles stay
// counter-clockwise). The placed normals are then normalised for writing. Authored
// tangents are not carried over: the export writes the chosen method's.
#pragma once

#include <vector>

#include <gsbump/io/asset.h>

namespace gsb::io {

struct FlatAsset {
  // One part per instance, instances empty (each part once, identity): positions as
  // placed, normals placed and normalised (unit, finite), texcoords, material and
  // hasTexcoords of the source part, repairedNormals carried over, tangents none.
  // Part names: "NODE/PART" (or whichever of the two is not empty).
  LoadedAsset asset;
  // What the paths build frames from, per flat part: placeMesh of the source part (of its
  // reversed-winding copy when mirrored) with the normals as placed, not normalised.
  // cpu and cpu-smooth tangents are computed on these, as the renderer does.
  std::vector<Mesh> placed;
  std::vector<int> sourcePart;  // flat part i is an instance of the source's parts[sourcePart[i]]
  std::vector<bool> mirrored;   // the instance's world matrix has a negative determinant
  // Per flat part, per vertex: kFlagFaceNormal (core/tangent_frame.h) where the file's
  // normal was zero or non-finite and replaced on load (LoadedPart::repairedNormals), or
  // where the placed normal could not be normalised and was replaced here by the
  // normalised area-weighted sum of the placed faces around it; 0 elsewhere.
  std::vector<std::vector<int>> normalFlags;
};

// Fails (non-finite, naming the node) where an instance's world matrix is not a finite,
// invertible affine float matrix (isValidPlacement), as sceneFromAsset does.
Result<FlatAsset> flattenAsset(const LoadedAsset& asset);

// Unit, finite normal of n, in double rounded once to float; false when n is zero, too
// short or not finite (out untouched).
bool exportNormal(glm::vec3 n, glm::vec3& out);

}  // namespace gsb::io
