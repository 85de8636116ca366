#include "io/gltf_motion.h"

#include <cmath>
#include <map>

namespace gsb::io::gltf_motion {
using namespace gltf_reader;
namespace {

constexpr int kUB = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kUS = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, kB = TINYGLTF_COMPONENT_TYPE_BYTE,
              kS = TINYGLTF_COMPONENT_TYPE_SHORT, kF = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Every element of an accessor as doubles (components in order), its view checked.
Result<std::vector<double>> numbers(const Reader& r, int index, const std::string& what, int type, const std::vector<int>& componentTypes,
                                    bool integersNormalized, std::size_t* countOut = nullptr) {
  auto v = r.view(index, what, type, componentTypes, kMaxVertices);
  if (!v.isOk()) return v.status();
  if (v->componentType != kF && v->normalized != integersNormalized)
    return badInput(r.file, BadInput::kSchema,
                    "accessor " + std::to_string(index) + " (" + what + ") has integer components that are " +
                        (integersNormalized ? "not normalized" : "normalized"));
  const int comps = type == TINYGLTF_TYPE_SCALAR ? 1 : type == TINYGLTF_TYPE_VEC3 ? 3 : type == TINYGLTF_TYPE_VEC4 ? 4 : 16;
  const std::size_t bytes = std::size_t(componentBytes(v->componentType));
  std::vector<double> out(v->count * std::size_t(comps));
  v->forEach([&](std::size_t i, const unsigned char* p) {
    for (int c = 0; c < comps; ++c)
      out[i * std::size_t(comps) + std::size_t(c)] = p ? component(p + bytes * std::size_t(c), v->componentType, v->normalized) : 0.0;
  });
  if (countOut) *countOut = v->count;
  return out;
}

std::string label(const std::string& kind, std::size_t i, const std::string& name) {
  return kind + " " + std::to_string(i) + (name.empty() ? "" : " ('" + name.substr(0, 80) + "')");
}

}  // namespace

Status readDeformer(const Reader& r, const tinygltf::Primitive& prim, const std::string& name, std::size_t vertexCount, Deformer& out) {
  const auto attr = [&](const std::string& s) {
    auto it = prim.attributes.find(s);
    return it == prim.attributes.end() ? -2 : it->second;
  };
  for (int s = 0;; ++s) {
    const std::string js = "JOINTS_" + std::to_string(s), ws = "WEIGHTS_" + std::to_string(s);
    const int j = attr(js), w = attr(ws);
    if (j == -2 && w == -2) break;
    if (j == -2 || w == -2)
      return badInput(r.file, BadInput::kSchema, name + " has " + (j == -2 ? ws + " without " + js : js + " without " + ws));
    std::size_t jn = 0, wn = 0;
    auto joints = numbers(r, j, js, TINYGLTF_TYPE_VEC4, {kUB, kUS}, false, &jn);
    if (!joints.isOk()) return joints.status();
    auto weights = numbers(r, w, ws, TINYGLTF_TYPE_VEC4, {kF, kUB, kUS}, true, &wn);
    if (!weights.isOk()) return weights.status();
    for (const auto& [n, what] : {std::pair{jn, js}, {wn, ws}})
      if (n != vertexCount)
        return badInput(r.file, BadInput::kSchema,
                        name + ": " + what + " has " + std::to_string(n) + " elements, POSITION " + std::to_string(vertexCount));
    InfluenceSet set;
    set.joints.resize(vertexCount);
    set.weights.resize(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v)
      for (int c = 0; c < 4; ++c) {
        const double x = weights.value()[4 * v + std::size_t(c)];
        if (!std::isfinite(x) || x < 0)
          return badInput(r.file, BadInput::kBadWeight,
                          name + ": " + ws + " vertex " + std::to_string(v) + " weight " + std::to_string(c) + " is " +
                              (std::isnan(x) ? std::string("NaN") : std::to_string(x)) + " (weights must be finite and >= 0)");
        set.weights[v][c] = float(x);
        set.joints[v][c] = std::uint32_t(joints.value()[4 * v + std::size_t(c)]);
      }
    out.influences.push_back(std::move(set));
  }
  for (std::size_t k = 0; k < prim.targets.size(); ++k) {
    MorphTarget t;
    for (const auto& [semantic, acc] : prim.targets[k]) {
      std::vector<glm::vec3>* dst = semantic == "POSITION"  ? &t.positions
                                    : semantic == "NORMAL"  ? &t.normals
                                    : semantic == "TANGENT" ? &t.tangents
                                                            : nullptr;
      if (!dst) continue;  // texcoords and colours: the caller warns
      const std::string what = "morph target " + std::to_string(k) + " " + semantic;
      std::size_t n = 0;
      auto d = numbers(r, acc, what, TINYGLTF_TYPE_VEC3, r.quantized ? std::vector<int>{kF, kB, kS} : std::vector<int>{kF}, true, &n);
      if (!d.isOk()) return d.status();
      if (n != vertexCount)
        return badInput(r.file, BadInput::kSchema,
                        name + ": " + what + " has " + std::to_string(n) + " elements, POSITION " + std::to_string(vertexCount));
      dst->resize(n);
      for (std::size_t v = 0; v < n; ++v) {
        const glm::dvec3 x(d.value()[3 * v], d.value()[3 * v + 1], d.value()[3 * v + 2]);
        if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
          return badInput(r.file, BadInput::kNonFinite, name + ": " + what + " vertex " + std::to_string(v) + " is NaN or Inf");
        (*dst)[v] = glm::vec3(x);
      }
    }
    out.targets.push_back(std::move(t));
  }
  return Status::ok();
}

Status readNodesSkinsAnimations(const Reader& r, LoadedAsset& a) {
  const tinygltf::Model& model = r.model;
  const std::string& file = r.file;
  const auto schema = [&](const std::string& d) { return badInput(file, BadInput::kSchema, d); };
  a.nodes.resize(model.nodes.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const tinygltf::Node& n = model.nodes[i];
    LoadedNode& ln = a.nodes[i];
    ln.name = n.name.empty() ? "node " + std::to_string(i) : n.name;
    const std::string what = label("node", i, n.name);
    for (int c : n.children)
      if (c >= 0 && std::size_t(c) < model.nodes.size()) a.nodes[std::size_t(c)].parent = int(i);
    const auto finite = [&](const std::vector<double>& v, std::size_t want, const char* key) -> Status {
      if (!v.empty() && want && v.size() != want)
        return schema(what + " " + key + " has " + std::to_string(v.size()) + " numbers, not " + std::to_string(want));
      for (double x : v)
        if (!std::isfinite(x)) return badInput(file, BadInput::kNonFinite, what + " " + key + " is NaN or Inf");
      return Status::ok();
    };
    for (const auto& [v, want, key] : {std::tuple{&n.matrix, 16u, "matrix"},
                                       {&n.translation, 3u, "translation"},
                                       {&n.rotation, 4u, "rotation"},
                                       {&n.scale, 3u, "scale"},
                                       {&n.weights, 0u, "weights"}})
      if (Status st = finite(*v, want, key); !st) return st;
    if (!n.matrix.empty()) {
      glm::dmat4 m;
      for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) m[c][row] = n.matrix[std::size_t(4 * c + row)];
      m[0][3] = m[1][3] = m[2][3] = 0.0;  // the mesh loader has checked the last row of every drawn node
      m[3][3] = 1.0;
      ln.matrix = m;
    }
    if (!n.translation.empty()) ln.translation = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
    if (!n.scale.empty()) ln.scale = glm::dvec3(n.scale[0], n.scale[1], n.scale[2]);
    if (!n.rotation.empty()) {
      const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
      const double len = std::sqrt(glm::dot(q, q));
      if (!(len > 0)) return schema(what + " rotation is not a unit quaternion (its length is 0)");
      ln.rotation = q / len;
    }
    ln.weights = n.weights;
    if (n.skin != -1) {
      if (n.skin < 0 || std::size_t(n.skin) >= model.skins.size())
        return badInput(file, BadInput::kBadReference,
                        what + " uses skin " + std::to_string(n.skin) + ", which does not exist (there are " +
                            std::to_string(model.skins.size()) + ")");
      ln.skin = n.skin;
    }
    if (!n.weights.empty() && n.mesh >= 0 && std::size_t(n.mesh) < model.meshes.size()) {
      const auto& prims = model.meshes[std::size_t(n.mesh)].primitives;
      const std::size_t targets = prims.empty() ? 0 : prims[0].targets.size();
      if (n.weights.size() != targets)
        return schema(what + " has " + std::to_string(n.weights.size()) + " morph weights, its mesh " + std::to_string(targets) +
                      " targets");
    }
  }
  for (std::size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& sk = model.skins[s];
    const std::string what = label("skin", s, sk.name);
    LoadedSkin ls;
    ls.name = sk.name.empty() ? "skin " + std::to_string(s) : sk.name;
    if (sk.joints.empty()) return schema(what + " has no joints");
    for (int j : sk.joints) {
      if (j < 0 || std::size_t(j) >= model.nodes.size())
        return badInput(file, BadInput::kJointRange,
                        what + " lists joint node " + std::to_string(j) + ", which does not exist (there are " +
                            std::to_string(model.nodes.size()) + " nodes)");
      ls.joints.push_back(j);
    }
    ls.inverseBind.assign(sk.joints.size(), glm::dmat4(1.0));
    if (sk.inverseBindMatrices >= 0) {
      std::size_t n = 0;
      auto m = numbers(r, sk.inverseBindMatrices, what + " inverseBindMatrices", TINYGLTF_TYPE_MAT4, {kF}, true, &n);
      if (!m.isOk()) return m.status();
      if (n < sk.joints.size())
        return schema(what + " has " + std::to_string(n) + " inverse bind matrices for " + std::to_string(sk.joints.size()) + " joints");
      for (std::size_t j = 0; j < sk.joints.size(); ++j)
        for (int c = 0; c < 16; ++c) {
          const double x = m.value()[16 * j + std::size_t(c)];
          if (!std::isfinite(x))
            return badInput(file, BadInput::kNonFinite, what + " inverse bind matrix " + std::to_string(j) + " is NaN or Inf");
          ls.inverseBind[j][c / 4][c % 4] = x;
        }
    }
    a.skins.push_back(std::move(ls));
  }
  int skipped = 0;
  std::string firstSkipped;
  for (std::size_t ai = 0; ai < model.animations.size(); ++ai) {
    const tinygltf::Animation& an = model.animations[ai];
    const std::string what = label("animation", ai, an.name);
    LoadedAnimation la;
    la.name = an.name.empty() ? "animation " + std::to_string(ai) : an.name;
    std::vector<int> outputType(an.samplers.size(), 0);
    std::vector<std::vector<double>> outputs(an.samplers.size());
    for (std::size_t si = 0; si < an.samplers.size(); ++si) {
      const tinygltf::AnimationSampler& s = an.samplers[si];
      const std::string sw = what + " sampler " + std::to_string(si);
      AnimationSampler as;
      if (s.interpolation == "STEP") as.interpolation = Interpolation::kStep;
      else if (s.interpolation == "LINEAR" || s.interpolation.empty()) as.interpolation = Interpolation::kLinear;
      else if (s.interpolation == "CUBICSPLINE") as.interpolation = Interpolation::kCubicSpline;
      else return schema(sw + " interpolation is '" + s.interpolation.substr(0, 40) + "', not STEP, LINEAR or CUBICSPLINE");
      auto in = numbers(r, s.input, sw + " input", TINYGLTF_TYPE_SCALAR, {kF}, true);
      if (!in.isOk()) return in.status();
      as.times = std::move(in.value());
      if (s.output < 0 || std::size_t(s.output) >= model.accessors.size())
        return badInput(file, BadInput::kBadReference, sw + " output accessor " + std::to_string(s.output) + " does not exist");
      outputType[si] = model.accessors[std::size_t(s.output)].type;
      auto out = numbers(r, s.output, sw + " output", outputType[si], {kF, kB, kUB, kS, kUS}, true);
      if (!out.isOk()) return out.status();
      as.values = std::move(out.value());
      la.samplers.push_back(std::move(as));
    }
    std::vector<int> widthOf(an.samplers.size(), 0);
    for (std::size_t ci = 0; ci < an.channels.size(); ++ci) {
      const tinygltf::AnimationChannel& c = an.channels[ci];
      const std::string cw = what + " channel " + std::to_string(ci);
      const auto skip = [&](const std::string& why) {
        if (!skipped++) firstSkipped = cw + " " + why;
      };
      if (c.sampler < 0 || std::size_t(c.sampler) >= an.samplers.size())
        return badInput(file, BadInput::kBadReference, cw + " uses sampler " + std::to_string(c.sampler) + ", which does not exist");
      if (c.target_node == -1) {
        skip("has no target node (KHR_animation_pointer or another extension)");
        continue;
      }
      if (c.target_node < 0 || std::size_t(c.target_node) >= model.nodes.size())
        return badInput(file, BadInput::kBadReference, cw + " targets node " + std::to_string(c.target_node) + ", which does not exist");
      AnimationChannel ch{c.target_node, ChannelPath::kTranslation, c.sampler};
      int type = TINYGLTF_TYPE_VEC3, width = 3;
      if (c.target_path == "translation") ch.path = ChannelPath::kTranslation;
      else if (c.target_path == "rotation") ch.path = ChannelPath::kRotation, type = TINYGLTF_TYPE_VEC4, width = 4;
      else if (c.target_path == "scale") ch.path = ChannelPath::kScale;
      else if (c.target_path == "weights") {
        ch.path = ChannelPath::kWeights, type = TINYGLTF_TYPE_SCALAR;
        const tinygltf::Node& n = model.nodes[std::size_t(c.target_node)];
        const auto* prims = n.mesh >= 0 && std::size_t(n.mesh) < model.meshes.size() ? &model.meshes[std::size_t(n.mesh)].primitives
                                                                                     : nullptr;
        width = prims && !prims->empty() ? int((*prims)[0].targets.size()) : 0;
        if (!width) {
          skip("animates the morph weights of " + label("node", std::size_t(c.target_node), n.name) + ", whose mesh has no targets");
          continue;
        }
      } else {
        skip("animates '" + c.target_path.substr(0, 40) + "'");
        continue;
      }
      if (outputType[std::size_t(c.sampler)] != type)
        return schema(cw + " animates " + c.target_path + " with sampler " + std::to_string(c.sampler) + ", whose output is " +
                      typeName(outputType[std::size_t(c.sampler)]) + ", not " + typeName(type));
      int& w = widthOf[std::size_t(c.sampler)];
      if (w && w != width)
        return schema(cw + ": sampler " + std::to_string(c.sampler) + " serves channels of " + std::to_string(w) + " and " +
                      std::to_string(width) + " values");
      w = width;
      la.channels.push_back(ch);
    }
    bool first = true;
    for (std::size_t si = 0; si < la.samplers.size(); ++si) {
      AnimationSampler& as = la.samplers[si];
      if (!widthOf[si]) continue;  // used by no channel gsbump plays
      as.width = widthOf[si];
      if (std::string e = checkSampler(as); !e.empty())
        return badInput(file, BadInput::kBadKeyframes, what + " sampler " + std::to_string(si) + ": " + e);
      la.start = first ? as.times.front() : std::min(la.start, as.times.front());
      la.end = first ? as.times.back() : std::max(la.end, as.times.back());
      first = false;
    }
    a.animations.push_back(std::move(la));
  }
  if (skipped)
    a.warnings.push_back(file + ": " + std::to_string(skipped) + (skipped == 1 ? " animation channel" : " animation channels") +
                         " not played (unsupported: " + firstSkipped + "); the rest of the animation plays");
  return Status::ok();
}

Status checkSkins(const std::string& file, LoadedAsset& a) {
  int unskinnedInfluences = 0, skinWithout = 0, unnormalised = 0;
  std::string firstUnskinned, firstWithout, firstUnnormalised;
  std::map<int, bool> checkedPart;
  for (const LoadedInstance& inst : a.instances) {
    if (inst.nodeIndex < 0) continue;
    const LoadedNode& node = a.nodes[std::size_t(inst.nodeIndex)];
    LoadedPart& part = a.parts[std::size_t(inst.part)];
    const std::string what = "part " + std::to_string(inst.part) + " '" + part.name + "' (drawn by " + node.name + ")";
    if (node.skin < 0) {
      if (part.deformer.skinned() && !unskinnedInfluences++) firstUnskinned = what;
      continue;
    }
    if (!part.deformer.skinned()) {
      if (!skinWithout++) firstWithout = what;
      continue;
    }
    const LoadedSkin& skin = a.skins[std::size_t(node.skin)];
    if (std::string e = checkDeformer(part.deformer, part.mesh, skin.joints.size()); !e.empty())
      return badInput(file, BadInput::kJointRange, what + ": " + e + " ('" + skin.name + "')");
    if (checkedPart[inst.part]) continue;
    checkedPart[inst.part] = true;
    // glTF requires the weights of a vertex to sum to 1; they are used as stored.
    for (std::size_t v = 0; v < part.mesh.positions.size(); ++v) {
      double sum = 0;
      for (const InfluenceSet& s : part.deformer.influences)
        sum += double(s.weights[v].x) + s.weights[v].y + s.weights[v].z + s.weights[v].w;
      if (std::abs(sum - 1.0) > 1e-3 && !unnormalised++)
        firstUnnormalised = what + " vertex " + std::to_string(v) + " (" + std::to_string(sum) + ")";
      else if (std::abs(sum - 1.0) > 1e-3) ++unnormalised;
    }
  }
  const auto count = [](int k, const char* one, const char* many) { return std::to_string(k) + " " + (k == 1 ? one : many); };
  if (unskinnedInfluences)
    a.warnings.push_back(file + ": " + count(unskinnedInfluences, "part has", "parts have") +
                         " JOINTS/WEIGHTS but is drawn by a node without a skin (unsupported: " + firstUnskinned + "); drawn unskinned");
  if (skinWithout)
    a.warnings.push_back(file + ": " + count(skinWithout, "part is", "parts are") +
                         " drawn by a skinned node but has no JOINTS/WEIGHTS (unsupported: " + firstWithout + "); drawn unskinned");
  if (unnormalised)
    a.warnings.push_back(file + ": " + count(unnormalised, "vertex's skin weights do", "vertices' skin weights do") +
                         " not sum to 1 within 1e-3 (first: " + firstUnnormalised + "); used as stored");
  return Status::ok();
}

}  // namespace gsb::io::gltf_motion
