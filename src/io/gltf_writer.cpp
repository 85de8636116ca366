#include <gsbump/io/gltf_writer.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>

#include <gsbump/core/method_tangents.h>  // adviseHugePages
#include <gsbump/io/text_encoding.h>

namespace gsb::io {
namespace {

std::string num(double d) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", d);
  return b;
}

// A double as JSON that reads back as the same double (node transforms and weights are
// doubles in LoadedNode; accessors hold float32, for which num's %.9g is exact).
std::string num17(double d) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", d);
  return b;
}

// A JSON string; the loaders hand on UTF-8 only (io/text_encoding.h), and a name that is
// not is read as Latin-1 here too, so no file gsbump writes holds a byte that is not UTF-8.
std::string quoted(const std::string& name) {
  const std::string s = firstInvalidUtf8(name) ? latin1ToUtf8(name) : name;
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += char(c);
    else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else o += char(c);
  }
  return o + "\"";
}

// The binary buffer as a list of pieces laid out first (offsets and the JSON need only
// their sizes) and copied once, straight into the output: no staging copy of the
// vertex data, whose size dominates a million-triangle export.
struct Piece {
  const void* data;
  std::size_t bytes, offset;
  bool flipV;  // vec2 texcoords written as (u, 1 - v)
};

struct Builder {
  std::vector<Piece> pieces;
  std::size_t size = 0;  // bytes of the buffer so far (unpadded at the end)
  std::string views, accessors;
  int viewCount = 0, accessorCount = 0;
  // Data converted for the file (joint indices narrowed, doubles rounded to float), which
  // the asset does not hold as written; each string stays where it is until copyTo.
  std::vector<std::unique_ptr<std::string>> owned;

  template <class T>
  const void* keep(const std::vector<T>& values) {
    owned.push_back(std::make_unique<std::string>(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)));
    return owned.back()->data();
  }

  // A buffer view of `bytes` at a 4-byte aligned offset (every component type gsbump
  // writes is at most 4 bytes). target: 34962 ARRAY_BUFFER, 34963 ELEMENT_ARRAY_BUFFER,
  // 0 none (images). Tightly packed, one accessor per view, so no byteStride.
  int view(const void* data, std::size_t bytes, int target, bool flipV = false) {
    const std::size_t offset = (size + 3) / 4 * 4;
    pieces.push_back({data, bytes, offset, flipV});
    size = offset + bytes;
    views += std::string(viewCount ? "," : "") + "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
             ",\"byteLength\":" + std::to_string(bytes) + (target ? ",\"target\":" + std::to_string(target) : std::string()) + "}";
    return viewCount++;
  }

  int add(const void* data, std::size_t bytes, int componentType, const char* type, std::size_t count, int target,
          const std::string& extra = "", bool flipV = false) {
    const int v = view(data, bytes, target, flipV);
    accessors += std::string(accessorCount ? "," : "") + "{\"bufferView\":" + std::to_string(v) +
                 ",\"componentType\":" + std::to_string(componentType) + ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type +
                 "\"" + extra + "}";
    return accessorCount++;
  }

  // The buffer's bytes (zero padding between pieces) into out[0, size).
  void copyTo(char* out) const {
    std::size_t at = 0;
    for (const Piece& p : pieces) {
      std::memset(out + at, 0, p.offset - at);
      if (p.flipV) {
        const glm::vec2* uv = static_cast<const glm::vec2*>(p.data);
        for (std::size_t i = 0; i < p.bytes / sizeof(glm::vec2); ++i) {
          const glm::vec2 t(uv[i].x, 1.0f - uv[i].y);
          std::memcpy(out + p.offset + i * sizeof t, &t, sizeof t);
        }
      } else if (p.bytes) {
        std::memcpy(out + p.offset, p.data, p.bytes);
      }
      at = p.offset + p.bytes;
    }
  }
};

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The JSON (without the buffer's uri) and the binary buffer's layout, pointing into the
// asset (which must outlive it); `embedImages` puts the images into the buffer as buffer
// views (GLB) instead of data URIs (.gltf).
struct Document {
  std::string json;  // ends with "\"buffers\":[{\"byteLength\":N" still open: the caller closes it
  Builder bin;
};

// ",\"min\":[...],\"max\":[...]" of vec3 data (POSITION and its morph deltas).
std::string boundsOf(const std::vector<glm::vec3>& values) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& v : values) lo = glm::min(lo, v), hi = glm::max(hi, v);
  return ",\"min\":[" + num(lo.x) + "," + num(lo.y) + "," + num(lo.z) + "],\"max\":[" + num(hi.x) + "," + num(hi.y) + "," + num(hi.z) + "]";
}

template <class T>
std::string joinedWith(const std::vector<T>& items, std::string (*text)(T)) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += std::string(i ? "," : "") + text(items[i]);
  return s;
}
std::string intText(int i) { return std::to_string(i); }

Document build(const LoadedAsset& a, const std::vector<std::optional<std::vector<glm::vec4>>>& tangents, bool embedImages) {
  Builder b;
  std::string meshes, nodes, sceneNodes, skins, animations;
  // A part without texcoords has no TEXCOORD_0, so it cannot use a textured material (the
  // textures would have no coordinates): it gets an untextured twin of its material.
  const auto textured = [&](int m) {
    return m >= 0 && std::size_t(m) < a.materials.size() &&
           (a.materials[std::size_t(m)].normalMap || a.materials[std::size_t(m)].baseColor);
  };
  std::vector<int> untexturedOf(a.materials.size(), -1), untextured;
  // Part i's TRIANGLES primitive, its accessors added to the buffer. `motion` adds its
  // JOINTS_n/WEIGHTS_n sets and morph targets, and writes its authored tangents
  // (LoadedPart::tangents) where `tangents` gives none.
  const auto primitive = [&](std::size_t i, bool motion) {
    const LoadedPart& p = a.parts[i];
    const Mesh& m = p.mesh;
    const int pos = b.add(m.positions.data(), m.positions.size() * 12, 5126, "VEC3", m.positions.size(), kArrayBuffer,
                          boundsOf(m.positions));
    const int nor = b.add(m.normals.data(), m.normals.size() * 12, 5126, "VEC3", m.normals.size(), kArrayBuffer);
    std::string attrs = "\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nor);
    if (p.hasTexcoords)
      attrs += ",\"TEXCOORD_0\":" +
               std::to_string(b.add(m.texcoords.data(), m.texcoords.size() * 8, 5126, "VEC2", m.texcoords.size(), kArrayBuffer, "", true));
    const std::vector<glm::vec4>* t = i < tangents.size() && tangents[i] ? &*tangents[i] : motion && p.tangents ? &*p.tangents : nullptr;
    if (t) attrs += ",\"TANGENT\":" + std::to_string(b.add(t->data(), t->size() * 16, 5126, "VEC4", t->size(), kArrayBuffer));
    const std::size_t n = m.positions.size();
    if (motion) {
      for (std::size_t s = 0; s < p.deformer.influences.size(); ++s) {
        const InfluenceSet& set = p.deformer.influences[s];
        std::uint32_t most = 0;
        for (const glm::uvec4& j : set.joints) most = std::max({most, j.x, j.y, j.z, j.w});
        int joints = 0;
        if (most < 256) {
          std::vector<glm::u8vec4> narrow(set.joints.size());
          for (std::size_t v = 0; v < narrow.size(); ++v) narrow[v] = glm::u8vec4(set.joints[v]);
          joints = b.add(b.keep(narrow), narrow.size() * 4, 5121, "VEC4", narrow.size(), kArrayBuffer);
        } else {
          std::vector<glm::u16vec4> narrow(set.joints.size());
          for (std::size_t v = 0; v < narrow.size(); ++v) narrow[v] = glm::u16vec4(set.joints[v]);
          joints = b.add(b.keep(narrow), narrow.size() * 8, 5123, "VEC4", narrow.size(), kArrayBuffer);
        }
        const int weights = b.add(set.weights.data(), set.weights.size() * 16, 5126, "VEC4", set.weights.size(), kArrayBuffer);
        attrs += ",\"JOINTS_" + std::to_string(s) + "\":" + std::to_string(joints) + ",\"WEIGHTS_" + std::to_string(s) +
                 "\":" + std::to_string(weights);
      }
    }
    const int idx = b.add(m.indices.data(), m.indices.size() * 4, 5125, "SCALAR", m.indices.size(), kElementArrayBuffer);
    std::string prim = "{\"attributes\":{" + attrs + "},\"indices\":" + std::to_string(idx) + ",\"mode\":4";
    if (motion && !p.deformer.targets.empty()) {
      std::string targets;
      for (std::size_t k = 0; k < p.deformer.targets.size(); ++k) {
        const MorphTarget& mt = p.deformer.targets[k];
        std::string target;
        const auto delta = [&](const char* semantic, const void* data, const std::vector<glm::vec3>& d, bool bounds) {
          const int acc = b.add(data, d.size() * 12, 5126, "VEC3", d.size(), kArrayBuffer, bounds ? boundsOf(d) : std::string());
          target += std::string(target.empty() ? "" : ",") + "\"" + semantic + "\":" + std::to_string(acc);
        };
        if (!mt.positions.empty()) delta("POSITION", mt.positions.data(), mt.positions, true);
        if (!mt.normals.empty()) delta("NORMAL", mt.normals.data(), mt.normals, false);
        if (!mt.tangents.empty() && t) delta("TANGENT", mt.tangents.data(), mt.tangents, false);
        if (target.empty()) {  // a target needs an attribute: a POSITION that moves nothing
          const std::vector<glm::vec3> zero(n, glm::vec3(0.0f));
          delta("POSITION", b.keep(zero), zero, true);
        }
        targets += std::string(k ? "," : "") + "{" + target + "}";
      }
      prim += ",\"targets\":[" + targets + "]";
    }
    int material = p.material;
    if (!p.hasTexcoords && textured(material)) {
      int& twin = untexturedOf[std::size_t(material)];
      if (twin < 0) twin = int(a.materials.size() + untextured.size()), untextured.push_back(material);
      material = twin;
    }
    if (material >= 0) prim += ",\"material\":" + std::to_string(material);
    return prim + "}";
  };
  if (a.nodes.empty()) {
    // One mesh and one node per part.
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      const LoadedPart& p = a.parts[i];
      meshes += std::string(i ? "," : "") + "{\"name\":" + quoted(p.name) + ",\"primitives\":[" + primitive(i, false) + "]}";
      nodes += std::string(i ? "," : "") + "{\"name\":" + quoted(p.name) + ",\"mesh\":" + std::to_string(i) + "}";
      sceneNodes += std::string(i ? "," : "") + std::to_string(i);
    }
  } else {
    // The node tree as stored; the nodes that draw parts get one mesh per distinct set of
    // parts (meshes in the order of their sorted part lists, so parts load back in order).
    const std::size_t nodeCount = a.nodes.size();
    std::vector<std::vector<int>> drawn(nodeCount);
    struct Unplaced {
      std::string name;
      glm::dmat4 world;
      int part;
    };
    std::vector<Unplaced> unplaced;  // instances that name no node: a root node each
    for (const LoadedInstance& in : instancesOf(a)) {
      if (in.part < 0 || std::size_t(in.part) >= a.parts.size()) continue;
      if (in.nodeIndex >= 0 && std::size_t(in.nodeIndex) < nodeCount) drawn[std::size_t(in.nodeIndex)].push_back(in.part);
      else unplaced.push_back({in.node.empty() ? a.parts[std::size_t(in.part)].name : in.node, in.world, in.part});
    }
    std::map<std::vector<int>, int> meshOf;
    for (std::vector<int>& d : drawn) {
      std::sort(d.begin(), d.end());
      d.erase(std::unique(d.begin(), d.end()), d.end());
      if (!d.empty()) meshOf.emplace(d, 0);
    }
    for (const Unplaced& u : unplaced) meshOf.emplace(std::vector<int>{u.part}, 0);
    // A mesh of several parts is named as the loader names their parts ("NAME#k").
    const auto meshName = [&](const std::vector<int>& parts) {
      const std::string& first = a.parts[std::size_t(parts[0])].name;
      const std::size_t hash = first.rfind('#');
      if (parts.size() == 1 || hash == std::string::npos) return first;
      const std::string stem = first.substr(0, hash);
      for (std::size_t k = 0; k < parts.size(); ++k)
        if (a.parts[std::size_t(parts[k])].name != stem + "#" + std::to_string(k)) return first;
      return stem;
    };
    std::vector<std::string> prims(a.parts.size());  // a part in several meshes shares its accessors
    int meshCount = 0;
    for (auto& [parts, index] : meshOf) {
      index = meshCount++;
      std::string list;
      for (int p : parts) {
        std::string& prim = prims[std::size_t(p)];
        if (prim.empty()) prim = primitive(std::size_t(p), true);
        list += std::string(list.empty() ? "" : ",") + prim;
      }
      meshes += std::string(index ? "," : "") + "{\"name\":" + quoted(meshName(parts)) + ",\"primitives\":[" + list + "]";
      // glTF's default weights are zeros, which is what the loader gives a mesh without them.
      const LoadedPart& first = a.parts[std::size_t(parts[0])];
      const std::vector<float>& w = first.morphWeights;
      if (w.size() == first.deformer.targets.size() && std::any_of(w.begin(), w.end(), [](float x) { return x != 0.0f; }))
        meshes += ",\"weights\":[" + joinedWith<double>(std::vector<double>(w.begin(), w.end()), num) + "]";
      meshes += "}";
    }
    std::vector<std::vector<int>> children(nodeCount);
    std::vector<int> roots;
    for (std::size_t i = 0; i < nodeCount; ++i) {
      const int parent = a.nodes[i].parent;
      if (parent >= 0 && std::size_t(parent) < nodeCount && std::size_t(parent) != i) children[std::size_t(parent)].push_back(int(i));
      else roots.push_back(int(i));
    }
    const auto numbers = [](const double* v, int count) {
      std::string s;
      for (int k = 0; k < count; ++k) s += std::string(k ? "," : "") + num17(v[k]);
      return "[" + s + "]";
    };
    const auto matrixText = [&](const glm::dmat4& m) {
      double v[16];
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) v[4 * c + r] = m[c][r];
      return numbers(v, 16);
    };
    for (std::size_t i = 0; i < nodeCount; ++i) {
      const LoadedNode& n = a.nodes[i];
      std::string node = "{\"name\":" + quoted(n.name);
      if (!children[i].empty()) node += ",\"children\":[" + joinedWith(children[i], intText) + "]";
      if (n.matrix) {
        node += ",\"matrix\":" + matrixText(*n.matrix);
      } else {
        if (n.translation != glm::dvec3(0.0)) node += ",\"translation\":" + numbers(&n.translation.x, 3);
        if (n.rotation != glm::dquat(1.0, 0.0, 0.0, 0.0)) {
          const double q[4] = {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w};  // glTF's order: x, y, z, w
          node += ",\"rotation\":" + numbers(q, 4);
        }
        if (n.scale != glm::dvec3(1.0)) node += ",\"scale\":" + numbers(&n.scale.x, 3);
      }
      if (!drawn[i].empty()) node += ",\"mesh\":" + std::to_string(meshOf.at(drawn[i]));
      if (n.skin >= 0 && std::size_t(n.skin) < a.skins.size()) node += ",\"skin\":" + std::to_string(n.skin);
      if (!n.weights.empty()) node += ",\"weights\":" + numbers(n.weights.data(), int(n.weights.size()));
      nodes += std::string(i ? "," : "") + node + "}";
    }
    for (std::size_t k = 0; k < unplaced.size(); ++k) {
      const Unplaced& u = unplaced[k];
      std::string node = "{\"name\":" + quoted(u.name);
      if (u.world != glm::dmat4(1.0)) node += ",\"matrix\":" + matrixText(u.world);
      nodes += "," + node + ",\"mesh\":" + std::to_string(meshOf.at({u.part})) + "}";
      roots.push_back(int(nodeCount + k));
    }
    sceneNodes = joinedWith(roots, intText);
    for (std::size_t s = 0; s < a.skins.size(); ++s) {
      const LoadedSkin& sk = a.skins[s];
      std::vector<float> ibm(16 * sk.joints.size());
      for (std::size_t j = 0; j < sk.joints.size(); ++j) {
        const glm::dmat4 m = j < sk.inverseBind.size() ? sk.inverseBind[j] : glm::dmat4(1.0);
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) ibm[16 * j + std::size_t(4 * c + r)] = float(m[c][r]);
      }
      const int acc = b.add(b.keep(ibm), ibm.size() * 4, 5126, "MAT4", sk.joints.size(), 0);
      skins += std::string(s ? "," : "") + "{\"name\":" + quoted(sk.name) + ",\"inverseBindMatrices\":" + std::to_string(acc) +
               ",\"joints\":[" + joinedWith(sk.joints, intText) + "]}";
    }
    for (const LoadedAnimation& an : a.animations) {
      if (an.channels.empty() || an.samplers.empty()) continue;  // glTF requires one of each
      // The output's type is the path's (weights: SCALAR, one value per target); a sampler
      // no channel uses keeps its width's.
      std::vector<int> comps(an.samplers.size(), 0);
      for (const AnimationChannel& c : an.channels)
        if (c.sampler >= 0 && std::size_t(c.sampler) < comps.size())
          comps[std::size_t(c.sampler)] = c.path == ChannelPath::kWeights ? 1 : c.path == ChannelPath::kRotation ? 4 : 3;
      std::string samplers, channels;
      for (std::size_t si = 0; si < an.samplers.size(); ++si) {
        const AnimationSampler& s = an.samplers[si];
        int& c = comps[si];
        if (!c) c = s.width == 3 || s.width == 4 ? s.width : 1;
        const char* type = c == 1 ? "SCALAR" : c == 3 ? "VEC3" : "VEC4";
        const std::vector<float> times(s.times.begin(), s.times.end()), values(s.values.begin(), s.values.end());
        float lo = std::numeric_limits<float>::max(), hi = -lo;
        for (float x : times) lo = std::min(lo, x), hi = std::max(hi, x);
        const int in = b.add(b.keep(times), times.size() * 4, 5126, "SCALAR", times.size(), 0,
                             ",\"min\":[" + num(lo) + "],\"max\":[" + num(hi) + "]");
        const int out = b.add(b.keep(values), values.size() * 4, 5126, type, values.size() / std::size_t(c), 0);
        samplers += std::string(si ? "," : "") + "{\"input\":" + std::to_string(in) + ",\"interpolation\":\"" +
                    interpolationName(s.interpolation) + "\",\"output\":" + std::to_string(out) + "}";
      }
      for (const AnimationChannel& c : an.channels) {
        if (c.node < 0 || std::size_t(c.node) >= nodeCount || c.sampler < 0 || std::size_t(c.sampler) >= an.samplers.size()) continue;
        channels += std::string(channels.empty() ? "" : ",") + "{\"sampler\":" + std::to_string(c.sampler) +
                    ",\"target\":{\"node\":" + std::to_string(c.node) + ",\"path\":\"" + channelPathName(c.path) + "\"}}";
      }
      animations += std::string(animations.empty() ? "" : ",") + "{\"name\":" + quoted(an.name) + ",\"channels\":[" + channels +
                    "],\"samplers\":[" + samplers + "]}";
    }
  }
  std::string materials, textures, images;
  int texCount = 0;
  const auto addTexture = [&](const LoadedTexture& t) {
    std::string image;
    if (embedImages)
      image = "{\"bufferView\":" + std::to_string(b.view(t.encoded.data(), t.encoded.size(), 0)) + ",\"mimeType\":" + quoted(t.mime) + "}";
    else image = "{\"uri\":\"data:" + t.mime + ";base64," + base64(t.encoded) + "\"}";
    images += std::string(texCount ? "," : "") + image;
    textures += std::string(texCount ? "," : "") + "{\"source\":" + std::to_string(texCount) + "}";
    return texCount++;
  };
  const auto material = [&](const LoadedMaterial& m, bool withTextures) {
    const glm::vec4& f = m.baseColorFactor;
    std::string pbr = "\"baseColorFactor\":[" + num(f.r) + "," + num(f.g) + "," + num(f.b) + "," + num(f.a) + "],\"metallicFactor\":0";
    if (withTextures && m.baseColor) pbr += ",\"baseColorTexture\":{\"index\":" + std::to_string(addTexture(*m.baseColor)) + "}";
    std::string mat = "{\"name\":" + quoted(withTextures ? m.name : m.name + " (untextured)") + ",\"pbrMetallicRoughness\":{" + pbr + "}";
    if (withTextures && m.normalMap)
      mat += ",\"normalTexture\":{\"index\":" + std::to_string(addTexture(*m.normalMap)) + ",\"scale\":" + num(m.normalScale) + "}";
    return mat + "}";
  };
  for (std::size_t i = 0; i < a.materials.size(); ++i) materials += std::string(i ? "," : "") + material(a.materials[i], true);
  for (int m : untextured) materials += "," + material(a.materials[std::size_t(m)], false);
  std::string j = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"gsbump\"},\"scene\":0,\"scenes\":[{\"nodes\":[" + sceneNodes + "]}],";
  j += "\"nodes\":[" + nodes + "],\"meshes\":[" + meshes + "],";
  if (!skins.empty()) j += "\"skins\":[" + skins + "],";
  if (!animations.empty()) j += "\"animations\":[" + animations + "],";
  if (!materials.empty()) j += "\"materials\":[" + materials + "],";
  if (texCount) j += "\"textures\":[" + textures + "],\"images\":[" + images + "],";
  j += "\"bufferViews\":[" + b.views + "],\"accessors\":[" + b.accessors + "],";
  j += "\"buffers\":[{\"byteLength\":" + std::to_string(b.size);
  return {std::move(j), std::move(b)};
}

void appendU32(std::string& s, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s += char((v >> (8 * k)) & 0xffu);
}

}  // namespace

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16 | std::uint32_t(std::uint8_t(in[i + 1])) << 8 |
                            std::uint8_t(in[i + 2]);
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i + 1 == in.size()) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16;
    out += k[v >> 18], out += k[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16 | std::uint32_t(std::uint8_t(in[i + 1])) << 8;
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string gltfText(const LoadedAsset& a, const std::vector<std::optional<std::vector<glm::vec4>>>& tangents) {
  const Document d = build(a, tangents, false);
  std::string bin(d.bin.size, '\0');
  d.bin.copyTo(bin.data());
  return d.json + ",\"uri\":\"data:application/octet-stream;base64," + base64(bin) + "\"}]}\n";
}

Result<std::string> glbBytes(const LoadedAsset& a, const std::vector<std::optional<std::vector<glm::vec4>>>& tangents) {
  const Document d = build(a, tangents, true);
  std::string json = d.json + "}]}";
  while (json.size() % 4) json += ' ';                    // the JSON chunk is padded with spaces
  const std::size_t binChunk = (d.bin.size + 3) / 4 * 4;  // the BIN chunk with zeros (byteLength above stays unpadded)
  const std::size_t total = 12 + 8 + json.size() + 8 + binChunk;
  if (total > std::numeric_limits<std::uint32_t>::max())
    return makeError(ErrorCode::kUsage, "the GLB would be larger than 4 GiB, the container's limit; write a .gltf instead");
  std::string out;
  out.reserve(total);
  adviseHugePages(out.data(), total);
  out += "glTF";
  appendU32(out, 2);
  appendU32(out, std::uint32_t(total));
  appendU32(out, std::uint32_t(json.size()));
  out += "JSON";
  out += json;
  appendU32(out, std::uint32_t(binChunk));
  out += std::string("BIN\0", 4);
  const std::size_t at = out.size();
  out.resize(total, '\0');  // the zero padding stays
  d.bin.copyTo(out.data() + at);
  return out;
}

}  // namespace gsb::io
