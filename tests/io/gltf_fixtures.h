// glTF fixtures built in memory: a buffer of accessors (one buffer view each) written
// into a .gltf with a base64 data-URI buffer, so that a test can describe nodes,
// scenes, meshes and materials in JSON and parse the result with parseGltf.
#pragma once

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
    const std::size_t comps = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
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

// An image/texture pair for materials: a 2x2 flat normal map as a data URI.
inline std::string flatNormalImages() {
  return "\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"data:image/png;base64," + io::base64(png(2, 2, 128, 128, 255)) + "\"}]";
}

}  // namespace gsb::fixtures
