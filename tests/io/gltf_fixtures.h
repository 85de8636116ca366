// glTF fixtures built in memory: a buffer of accessors (one buffer view each) written
// into a .gltf with a base64 data-URI buffer, so that a test can describe nodes,
// scenes, meshes and materials in JSON and parse the result with parseGltf.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gsbump/io/gltf_writer.h>
#include "fixtures.h"

namespace gsb::fixtures {

inline std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? "," : "") + items[i];
  return s;
}

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kFloat = 5126;

struct GltfBuilder {
  std::string bin;
  std::vector<std::string> views, accessors;

  // `values` as one accessor in a buffer view of its own (4-byte aligned, elements
  // `stride` bytes apart when given, zero-padded); returns the accessor index.
  template <class T>
  int add(const std::vector<T>& values, int componentType, const std::string& type, bool normalized = false, int stride = 0) {
    const std::size_t comps = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "MAT4" ? 16 : 4;
    const std::size_t count = values.size() / comps, elem = comps * sizeof(T);
    const std::size_t step = stride ? std::size_t(stride) : elem;
    std::string bytes;
    for (std::size_t i = 0; i < count; ++i) {
      std::string e(step, '\0');
      std::memcpy(e.data(), values.data() + i * comps, elem);
      bytes += e;
    }
    while (bin.size() % 4) bin += '\0';
    views.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(bin.size()) + ",\"byteLength\":" + std::to_string(bytes.size()) +
                    (stride ? ",\"byteStride\":" + std::to_string(stride) : "") + "}");
    bin += bytes;
    accessors.push_back("{\"bufferView\":" + std::to_string(views.size() - 1) + ",\"componentType\":" + std::to_string(componentType) +
                        ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + (normalized ? ",\"normalized\":true" : "") +
                        "}");
    return int(accessors.size()) - 1;
  }
  int floats(const std::vector<float>& v, const std::string& type) { return add(v, kFloat, type); }
  int indices(const std::vector<std::uint16_t>& v) { return add(v, kUnsignedShort, "SCALAR"); }

  // The .gltf text: `members` are the other top-level members ("meshes":[...],
  // "nodes":[...], ...), comma-separated, without the braces.
  std::string json(const std::string& members) const {
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    return "{\"asset\":{\"version\":\"2.0\"}," + members + (members.empty() ? "" : ",") +
           "\"buffers\":[{\"byteLength\":" + std::to_string(b.size()) + ",\"uri\":\"data:application/octet-stream;base64," + io::base64(b) +
           "\"}],\"bufferViews\":[" + joined(views) + "],\"accessors\":[" + joined(accessors) + "]}";
  }
};

// A unit quad in the XY plane (corners (0,0), (1,0), (1,1), (0,1), normals +Z), as a
// primitive's JSON. TEXCOORD_0 (glTF, v down) is (0,1), (1,1), (1,0), (0,0), so gsbump's
// texcoords are the corners' xy; TEXCOORD_1 is (0.5, 0.5) + 0.25 * (x, y) when `uv1`.
// `extra` goes inside the primitive object (",\"material\":0", a mode, ...).
inline std::string quadPrimitive(GltfBuilder& g, bool uv0 = true, bool uv1 = false, const std::string& extra = "") {
  const int pos = g.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
  const int nor = g.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  std::string attrs = "\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nor);
  if (uv0) attrs += ",\"TEXCOORD_0\":" + std::to_string(g.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2"));
  if (uv1) attrs += ",\"TEXCOORD_1\":" + std::to_string(g.floats({0.5f, 0.5f, 0.75f, 0.5f, 0.75f, 0.75f, 0.5f, 0.75f}, "VEC2"));
  const int idx = g.indices({0, 1, 2, 0, 2, 3});
  return "{\"attributes\":{" + attrs + "},\"indices\":" + std::to_string(idx) + extra + "}";
}

// The quad skinned to two joints: node 0 draws it with skin 0 (joints nodes 1 and 2,
// node 2 a child of node 1 one unit up, inverse bind matrices their bind inverses), the
// bottom corners to joint 0 and the top ones to joint 1 unless `joints`/`weights` say
// otherwise (4 values per corner). `animation`, when given, is the JSON of
// "animations" (its accessors added to `g` by the caller).
inline std::string skinnedQuadMembers(GltfBuilder& g, std::vector<std::uint8_t> joints = {}, std::vector<float> weights = {},
                                      const std::string& animation = "") {
  if (joints.empty()) joints = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  if (weights.empty()) weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const int j = g.add(joints, 5121, "VEC4");
  const int w = g.floats(weights, "VEC4");
  std::string attrs = quadPrimitive(g, true, false);
  attrs.replace(attrs.find("\"attributes\":{") + 14, 0, "\"JOINTS_0\":" + std::to_string(j) + ",\"WEIGHTS_0\":" + std::to_string(w) + ",");
  // Joint 0 at the origin, joint 1 at (0, 1, 0): inverse binds are the inverse translations.
  const int ibm = g.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1}, "MAT4");
  return "\"meshes\":[{\"name\":\"Quad\",\"primitives\":[" + attrs +
         "]}],\"nodes\":[{\"name\":\"Skinned\",\"mesh\":0,\"skin\":0},{\"name\":\"root\",\"children\":[2]},"
         "{\"name\":\"tip\",\"translation\":[0,1,0]}],\"skins\":[{\"name\":\"Armature\",\"joints\":[1,2],\"inverseBindMatrices\":" +
         std::to_string(ibm) + "}],\"scenes\":[{\"nodes\":[0,1]}],\"scene\":0" + (animation.empty() ? "" : "," + animation);
}

// An animation rotating node 2 (the tip joint) about +Z from 0 to `degrees` over
// `times` (LINEAR unless `interpolation` says otherwise), as "animations":[...].
inline std::string tipRotation(GltfBuilder& g, const std::vector<float>& times, const std::vector<float>& degrees,
                               const std::string& interpolation = "LINEAR") {
  std::vector<float> q;
  for (float d : degrees) {
    const float h = d * 3.14159265358979f / 360.0f;
    q.insert(q.end(), {0.0f, 0.0f, std::sin(h), std::cos(h)});
  }
  const int in = g.floats(times, "SCALAR"), out = g.floats(q, "VEC4");
  return "\"animations\":[{\"name\":\"Bend\",\"channels\":[{\"sampler\":0,\"target\":{\"node\":2,\"path\":\"rotation\"}}],"
         "\"samplers\":[{\"input\":" +
         std::to_string(in) + ",\"output\":" + std::to_string(out) + ",\"interpolation\":\"" + interpolation + "\"}]}]";
}

// An image/texture pair for materials: a 2x2 flat normal map as a data URI.
inline std::string flatNormalImages() {
  return "\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"data:image/png;base64," + io::base64(png(2, 2, 128, 128, 255)) + "\"}]";
}

}  // namespace gsb::fixtures
