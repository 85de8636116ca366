// gsbump io: a glTF asset as it is drawn at one moment: its animation sampled, its node
// tree composed, its morph targets and skins applied (core/animation.h,
// core/deformation.h). The result is a static asset, which every command then draws,
// checks and exports as it would any other: each path builds its frames from the
// deformed triangles, so compare checks gs against cpu at that pose.
//
// The rules (glTF 2.0 sections 3.7 and 3.11):
// - A node's local transform is its `matrix`, or T * R * S, each of T, R and S replaced
//   by the animation's channel for it when there is one (sampled at the time, clamped to
//   that sampler's keys); world = parent's world * local, composed in double.
// - Morph weights: the animation's weights channel of the node, else the node's
//   `weights`, else the mesh's, else zeros.
// - A part drawn by a node with a skin, and carrying JOINTS/WEIGHTS, is skinned: its
//   joint matrices are the joints' world matrices times the inverse bind matrices, and
//   the node's own world matrix is ignored (the skinned vertices are in the world).
//   Every other part keeps its node's world matrix as its placement.
// - Authored tangents (glTF TANGENT) are carried by the same pose (deformTangents): the
//   conventional engine path, which does not re-derive them.
// Each deformed (node, part) becomes a part of its own; parts nothing draws any more are
// dropped. The posed asset has no nodes, skins or animations.
#pragma once

#include <string>
#include <vector>

#include <gsbump/io/asset.h>

namespace gsb::io {

struct PoseRequest {
  int animation = -1;  // into LoadedAsset::animations; -1: none (nodes as stored)
  double time = 0;     // seconds
};

// The animation `nameOrIndex` names (its name first, else a decimal index); kUsage
// naming the file's animations otherwise.
Result<int> findAnimation(const LoadedAsset& asset, const std::string& nameOrIndex);

// The request the options make: --animation alone plays from the animation's start,
// --time alone plays animation 0; neither is the rest pose. kUsage when the asset has
// no animation to play, or the time is not finite.
Result<PoseRequest> poseRequestOf(const LoadedAsset& asset, const std::string& animation, const std::optional<double>& time);

// Whether posing can change anything: a skinned or morphed part is drawn, or the asset
// has an animation.
bool hasMotion(const LoadedAsset& asset);

// Every node's world matrix at the pose.
std::vector<glm::dmat4> nodeWorlds(const LoadedAsset& asset, const PoseRequest& request);

// The deformation of each instance at the pose (joints empty when it is not skinned,
// weights empty when it has no morph targets): what the vertex stage would be given.
std::vector<DrawPose> instancePoses(const LoadedAsset& asset, const PoseRequest& request);

// How a posed asset carries its deformation:
// - kDeformed: each deformed part's mesh is the deformed mesh (for export and for
//   anything that reads the parts' vertices);
// - kDeformOnDraw: each deformed part keeps its stored mesh and its deformer (the
//   influences only when the instance is skinned), and its instance carries the pose,
//   so that a renderer deforms it per draw (Draw::pose: the gs vertex stage on the GPU,
//   surfaceMesh on the CPU). deformMesh of the one is the other, to the bit.
enum class PoseOutput { kDeformed, kDeformOnDraw };

// The asset drawn at the pose (see above). Fails naming the part when a deformed
// position or normal is not finite.
Result<LoadedAsset> poseAsset(const LoadedAsset& asset, const PoseRequest& request, PoseOutput output = PoseOutput::kDeformed);

// What every command calls after loading (--animation NAME|INDEX, --time SECONDS): the
// asset unchanged when nothing in it moves and neither option is given, else posed by
// poseRequestOf's request. One line in `notes` says what was drawn: the animation and
// time, or the rest pose and how to play the animation the file carries.
Result<LoadedAsset> posedForOptions(LoadedAsset asset, const std::string& animation, const std::optional<double>& time,
                                    std::vector<std::string>& notes, PoseOutput output = PoseOutput::kDeformed);

// One line for the commands: "animation 'Bend' at 0.5 s (keys 0 .. 1 s)", or "rest pose".
std::string poseLabel(const LoadedAsset& asset, const PoseRequest& request);

}  // namespace gsb::io
