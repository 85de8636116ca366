#include <gsbump/io/pose.h>

#include <cmath>
#include <cstdio>
#include <map>

#include <gsbump/io/errors.h>

namespace gsb::io {
namespace {

// T * R * S as the mesh loader composes a drawn node's (gltf_loader.cpp localMatrix):
// the same operations in the same order, so a node nothing animates lands where it did.
glm::dmat4 composeLocal(const glm::dvec3& t, const glm::dquat& q, const glm::dvec3& s) {
  glm::dmat4 m(1.0);
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  m[0] = glm::dvec4(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0);
  m[1] = glm::dvec4(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0);
  m[2] = glm::dvec4(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0);
  for (int c = 0; c < 3; ++c) m[c] *= s[c];
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

struct NodeState {
  glm::dvec3 t;
  glm::dquat r;
  glm::dvec3 s;
  bool animated = false;
  std::vector<double> weights;  // animated weights; empty: not animated
};

std::vector<NodeState> sampledNodes(const LoadedAsset& asset, const PoseRequest& request) {
  std::vector<NodeState> st(asset.nodes.size());
  for (std::size_t i = 0; i < st.size(); ++i) st[i] = {asset.nodes[i].translation, asset.nodes[i].rotation, asset.nodes[i].scale};
  if (request.animation < 0 || std::size_t(request.animation) >= asset.animations.size()) return st;
  const LoadedAnimation& an = asset.animations[std::size_t(request.animation)];
  for (const AnimationChannel& c : an.channels) {
    const AnimationSampler& s = an.samplers[std::size_t(c.sampler)];
    std::vector<double> v(std::size_t(s.width));
    sampleAnimation(s, request.time, c.path == ChannelPath::kRotation, v.data());
    NodeState& n = st[std::size_t(c.node)];
    n.animated = true;
    switch (c.path) {
      case ChannelPath::kTranslation: n.t = glm::dvec3(v[0], v[1], v[2]); break;
      case ChannelPath::kRotation: n.r = glm::dquat(v[3], v[0], v[1], v[2]); break;
      case ChannelPath::kScale: n.s = glm::dvec3(v[0], v[1], v[2]); break;
      case ChannelPath::kWeights: n.weights = v; break;
    }
  }
  return st;
}

std::vector<glm::dmat4> worldsOf(const LoadedAsset& asset, const std::vector<NodeState>& st) {
  const std::size_t n = asset.nodes.size();
  std::vector<glm::dmat4> world(n);
  std::vector<char> done(n, 0);
  std::vector<int> chain;
  for (std::size_t i = 0; i < n; ++i) {
    // Up to the first node already composed (the hierarchy is a forest: checked on load).
    for (int k = int(i); k >= 0 && !done[std::size_t(k)]; k = asset.nodes[std::size_t(k)].parent) chain.push_back(k);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const LoadedNode& node = asset.nodes[std::size_t(*it)];
      const NodeState& s = st[std::size_t(*it)];
      const glm::dmat4 local = node.matrix && !s.animated ? *node.matrix : composeLocal(s.t, s.r, s.s);
      world[std::size_t(*it)] = node.parent >= 0 ? world[std::size_t(node.parent)] * local : local;
      done[std::size_t(*it)] = 1;
    }
    chain.clear();
  }
  return world;
}

bool skinnedInstance(const LoadedAsset& asset, const LoadedInstance& inst) {
  return inst.nodeIndex >= 0 && asset.nodes[std::size_t(inst.nodeIndex)].skin >= 0 &&
         asset.parts[std::size_t(inst.part)].deformer.skinned();
}

}  // namespace

Result<int> findAnimation(const LoadedAsset& asset, const std::string& nameOrIndex) {
  for (std::size_t i = 0; i < asset.animations.size(); ++i)
    if (asset.animations[i].name == nameOrIndex) return int(i);
  char* end = nullptr;
  const long k = std::strtol(nameOrIndex.c_str(), &end, 10);
  if (!nameOrIndex.empty() && end && *end == 0 && k >= 0 && std::size_t(k) < asset.animations.size()) return int(k);
  std::string have;
  for (std::size_t i = 0; i < asset.animations.size() && i < 8; ++i)
    have += (i ? ", " : "") + std::to_string(i) + " '" + asset.animations[i].name.substr(0, 40) + "'";
  if (asset.animations.size() > 8) have += ", ...";
  return makeError(ErrorCode::kUsage,
                   "--animation " + nameOrIndex.substr(0, 80) + ": " + asset.file + " has " +
                       (asset.animations.empty() ? std::string("no animations") : "no such animation (it has " + have + ")"));
}

Result<PoseRequest> poseRequestOf(const LoadedAsset& asset, const std::string& animation, const std::optional<double>& time) {
  PoseRequest r;
  if (animation.empty() && !time) return r;
  if (time && !std::isfinite(*time)) return makeError(ErrorCode::kUsage, "--time: must be a finite number of seconds");
  if (asset.animations.empty())
    return makeError(ErrorCode::kUsage, std::string(time ? "--time" : "--animation") + ": " + asset.file + " has no animations");
  if (!animation.empty()) {
    auto a = findAnimation(asset, animation);
    if (!a.isOk()) return a.status();
    r.animation = a.value();
  } else {
    r.animation = 0;
  }
  r.time = time ? *time : asset.animations[std::size_t(r.animation)].start;
  return r;
}

bool hasMotion(const LoadedAsset& asset) {
  if (!asset.animations.empty()) return true;
  for (const LoadedInstance& inst : asset.instances)
    if (skinnedInstance(asset, inst) || !asset.parts[std::size_t(inst.part)].deformer.targets.empty()) return true;
  return false;
}

std::vector<glm::dmat4> nodeWorlds(const LoadedAsset& asset, const PoseRequest& request) {
  return worldsOf(asset, sampledNodes(asset, request));
}

namespace {

std::vector<DrawPose> posesOf(const LoadedAsset& asset, const std::vector<NodeState>& st, const std::vector<glm::dmat4>& world) {
  std::vector<DrawPose> out(asset.instances.size());
  for (std::size_t i = 0; i < asset.instances.size(); ++i) {
    const LoadedInstance& inst = asset.instances[i];
    const LoadedPart& part = asset.parts[std::size_t(inst.part)];
    DrawPose& pose = out[i];
    if (!part.deformer.targets.empty()) {
      const std::vector<double>* w = nullptr;
      if (inst.nodeIndex >= 0) {
        const NodeState& s = st[std::size_t(inst.nodeIndex)];
        const LoadedNode& node = asset.nodes[std::size_t(inst.nodeIndex)];
        w = !s.weights.empty() ? &s.weights : !node.weights.empty() ? &node.weights : nullptr;
      }
      pose.weights = part.morphWeights;
      if (w)
        for (std::size_t k = 0; k < pose.weights.size() && k < w->size(); ++k) pose.weights[k] = float((*w)[k]);
    }
    if (skinnedInstance(asset, inst)) {
      const LoadedSkin& skin = asset.skins[std::size_t(asset.nodes[std::size_t(inst.nodeIndex)].skin)];
      std::vector<glm::dmat4> jointWorld;
      for (int j : skin.joints) jointWorld.push_back(world[std::size_t(j)]);
      jointMatricesOf(jointWorld, skin.inverseBind, pose);
    }
  }
  return out;
}

}  // namespace

std::vector<DrawPose> instancePoses(const LoadedAsset& asset, const PoseRequest& request) {
  const std::vector<NodeState> st = sampledNodes(asset, request);
  return posesOf(asset, st, worldsOf(asset, st));
}

Result<LoadedAsset> poseAsset(const LoadedAsset& asset, const PoseRequest& request, PoseOutput output) {
  LoadedAsset out;
  out.file = asset.file;
  out.format = asset.format;
  out.materials = asset.materials;
  out.warnings = asset.warnings;
  const std::vector<NodeState> st = sampledNodes(asset, request);  // sampled and composed once
  const std::vector<glm::dmat4> world = worldsOf(asset, st);
  const std::vector<DrawPose> poses = posesOf(asset, st, world);
  std::map<int, int> keptPart;  // a source part drawn undeformed -> its index in `out`
  const auto keep = [&](int p) {
    auto [it, inserted] = keptPart.try_emplace(p, int(out.parts.size()));
    if (inserted) {
      out.parts.push_back(asset.parts[std::size_t(p)]);
      out.parts.back().deformer = {};
    }
    return it->second;
  };
  for (std::size_t i = 0; i < asset.instances.size(); ++i) {
    LoadedInstance inst = asset.instances[i];
    const LoadedPart& part = asset.parts[std::size_t(inst.part)];
    const bool skinned = skinnedInstance(asset, inst);
    const bool morphed = !part.deformer.targets.empty();
    if (inst.nodeIndex >= 0 && request.animation >= 0) inst.world = world[std::size_t(inst.nodeIndex)];
    if (!skinned && !morphed) {
      inst.part = keep(inst.part);
      out.instances.push_back(inst);
      continue;
    }
    Deformer d;
    d.targets = part.deformer.targets;
    if (skinned) d.influences = part.deformer.influences;
    LoadedPart posed = part;
    posed.deformer = {};
    const Mesh deformed = deformMesh(part.mesh, d, poses[i]);
    if (part.tangents) {
      posed.tangents = deformTangents(*part.tangents, d, poses[i]);
      for (std::size_t v = 0; v < posed.tangents->size(); ++v) {
        const glm::vec4 t = (*posed.tangents)[v];
        if (!std::isfinite(t.x + t.y + t.z))
          return badInput(asset.file, BadInput::kNonFinite,
                          "part '" + part.name + "' vertex " + std::to_string(v) + " tangent is NaN or Inf at " +
                              poseLabel(asset, request));
      }
    }
    if (output == PoseOutput::kDeformOnDraw) {
      posed.deformer = std::move(d);
      inst.pose = std::make_shared<const DrawPose>(poses[i]);
    } else {
      posed.mesh = deformed;
    }
    for (std::size_t v = 0; v < deformed.positions.size(); ++v) {
      const glm::vec3 p = deformed.positions[v], n = deformed.normals[v];
      if (!std::isfinite(p.x + p.y + p.z) || !std::isfinite(n.x + n.y + n.z))
        return badInput(asset.file, BadInput::kNonFinite,
                        "part '" + part.name + "' vertex " + std::to_string(v) + " is NaN or Inf at " + poseLabel(asset, request) + " (" +
                            inst.node + ")");
    }
    if (skinned) {
      inst.world = glm::dmat4(1.0);
      posed.name += " (skinned)";
    }
    inst.nodeIndex = -1;
    inst.part = int(out.parts.size());
    out.parts.push_back(std::move(posed));
    out.instances.push_back(inst);
  }
  for (LoadedInstance& inst : out.instances) inst.nodeIndex = -1;
  return out;
}

Result<LoadedAsset> posedForOptions(LoadedAsset asset, const std::string& animation, const std::optional<double>& time,
                                    std::vector<std::string>& notes, PoseOutput output) {
  if (!hasMotion(asset) && animation.empty() && !time) return asset;
  auto request = poseRequestOf(asset, animation, time);
  if (!request.isOk()) return request.status();
  if (request->animation >= 0) {
    notes.push_back(asset.file + ": drawn at " + poseLabel(asset, request.value()));
  } else if (!asset.animations.empty()) {
    const std::size_t k = asset.animations.size();
    notes.push_back(asset.file + ": drawn at the rest pose; --time SECONDS plays " +
                    poseLabel(asset, {0, asset.animations[0].start}).substr(0, std::string::npos) +
                    (k > 1 ? " (--animation NAME|INDEX picks one of " + std::to_string(k) + ")" : ""));
  }
  return poseAsset(asset, request.value(), output);
}

std::string poseLabel(const LoadedAsset& asset, const PoseRequest& request) {
  if (request.animation < 0 || std::size_t(request.animation) >= asset.animations.size()) return "rest pose";
  const LoadedAnimation& a = asset.animations[std::size_t(request.animation)];
  char b[160];
  std::snprintf(b, sizeof b, "animation '%s' at %g s (keys %g .. %g s)", a.name.substr(0, 60).c_str(), request.time, a.start, a.end);
  return b;
}

}  // namespace gsb::io
