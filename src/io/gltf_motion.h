// gsbump io, internal: what moves a glTF mesh, read and checked (gltf_loader.cpp calls
// these): a primitive's JOINTS_n/WEIGHTS_n sets and morph targets, and the file's
// nodes, skins and animations. io/pose.h applies them.
#pragma once

#include <tiny_gltf.h>

#include <string>

#include <gsbump/io/asset.h>
#include "io/gltf_reader.h"

namespace gsb::io::gltf_motion {

// The primitive's influence sets (JOINTS_0/WEIGHTS_0, JOINTS_1/WEIGHTS_1, ... up to the
// first set missing either) and morph targets, each `vertexCount` long. Joint ranges are
// checked against the skin later (checkSkins), when it is known which skin draws them.
Status readDeformer(const gltf_reader::Reader& r, const tinygltf::Primitive& prim, const std::string& name, std::size_t vertexCount,
                    Deformer& out);

// Every node (name, parent, local transform, weights, skin), skin (joints, inverse bind
// matrices or identities) and animation (samplers checked: increasing finite input,
// output sized to it; channels naming a node and a path). Channels gsbump cannot play
// (a path other than the four, KHR_animation_pointer) are left out with one warning.
Status readNodesSkinsAnimations(const gltf_reader::Reader& r, LoadedAsset& a);

// After the parts and instances: every instance drawn with a skin has influences whose
// joints the skin has, a part drawn by a skinned node without influences (or with them
// by a node without a skin) is drawn unskinned with one warning, and morph weights fit
// their targets. Also the warning for weights that do not sum to 1.
Status checkSkins(const std::string& file, LoadedAsset& a);

}  // namespace gsb::io::gltf_motion
