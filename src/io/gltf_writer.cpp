#include "io/gltf_writer.h"

#include <cstdio>
#include <cstring>
#include <limits>

namespace gsb::io {
namespace {

std::string num(double d) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", d);
  return b;
}

std::string quoted(const std::string& s) {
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

struct Builder {
  std::string bin, views, accessors;
  int viewCount = 0, accessorCount = 0;

  int add(const void* data, std::size_t bytes, int componentType, const char* type, std::size_t count, const std::string& extra = "") {
    while (bin.size() % 4) bin += '\0';
    const std::size_t offset = bin.size();
    bin.append(static_cast<const char*>(data), bytes);
    views += std::string(viewCount ? "," : "") + "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" + std::to_string(bytes) + "}";
    accessors += std::string(accessorCount ? "," : "") + "{\"bufferView\":" + std::to_string(viewCount) + ",\"componentType\":" +
                 std::to_string(componentType) + ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}";
    ++viewCount;
    return accessorCount++;
  }
};

}  // namespace

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16 | std::uint32_t(std::uint8_t(in[i + 1])) << 8 | std::uint8_t(in[i + 2]);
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
  Builder b;
  std::string meshes, nodes, sceneNodes;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const LoadedPart& p = a.parts[i];
    const Mesh& m = p.mesh;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& v : m.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
    const std::string minmax = ",\"min\":[" + num(lo.x) + "," + num(lo.y) + "," + num(lo.z) + "],\"max\":[" + num(hi.x) + "," + num(hi.y) + "," + num(hi.z) + "]";
    const int pos = b.add(m.positions.data(), m.positions.size() * 12, 5126, "VEC3", m.positions.size(), minmax);
    const int nor = b.add(m.normals.data(), m.normals.size() * 12, 5126, "VEC3", m.normals.size());
    std::vector<glm::vec2> uv(m.texcoords);
    for (glm::vec2& t : uv) t.y = 1.0f - t.y;
    const int tex = b.add(uv.data(), uv.size() * 8, 5126, "VEC2", uv.size());
    std::string attrs = "\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nor) + ",\"TEXCOORD_0\":" + std::to_string(tex);
    if (i < tangents.size() && tangents[i]) {
      const std::vector<glm::vec4>& t = *tangents[i];
      attrs += ",\"TANGENT\":" + std::to_string(b.add(t.data(), t.size() * 16, 5126, "VEC4", t.size()));
    }
    const int idx = b.add(m.indices.data(), m.indices.size() * 4, 5125, "SCALAR", m.indices.size());
    std::string prim = "{\"attributes\":{" + attrs + "},\"indices\":" + std::to_string(idx) + ",\"mode\":4";
    if (p.material >= 0) prim += ",\"material\":" + std::to_string(p.material);
    prim += "}";
    meshes += std::string(i ? "," : "") + "{\"name\":" + quoted(p.name) + ",\"primitives\":[" + prim + "]}";
    nodes += std::string(i ? "," : "") + "{\"mesh\":" + std::to_string(i) + "}";
    sceneNodes += std::string(i ? "," : "") + std::to_string(i);
  }
  std::string materials, textures, images;
  int texCount = 0;
  const auto addTexture = [&](const LoadedTexture& t) {
    images += std::string(texCount ? "," : "") + "{\"uri\":\"data:" + t.mime + ";base64," + base64(t.encoded) + "\"}";
    textures += std::string(texCount ? "," : "") + "{\"source\":" + std::to_string(texCount) + "}";
    return texCount++;
  };
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    const LoadedMaterial& m = a.materials[i];
    const glm::vec4& f = m.baseColorFactor;
    std::string pbr = "\"baseColorFactor\":[" + num(f.r) + "," + num(f.g) + "," + num(f.b) + "," + num(f.a) + "],\"metallicFactor\":0";
    if (m.baseColor) pbr += ",\"baseColorTexture\":{\"index\":" + std::to_string(addTexture(*m.baseColor)) + "}";
    std::string mat = "{\"name\":" + quoted(m.name) + ",\"pbrMetallicRoughness\":{" + pbr + "}";
    if (m.normalMap) mat += ",\"normalTexture\":{\"index\":" + std::to_string(addTexture(*m.normalMap)) + ",\"scale\":" + num(m.normalScale) + "}";
    materials += std::string(i ? "," : "") + mat + "}";
  }
  std::string j = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"gsbump\"},\"scene\":0,\"scenes\":[{\"nodes\":[" + sceneNodes + "]}],";
  j += "\"nodes\":[" + nodes + "],\"meshes\":[" + meshes + "],";
  if (!materials.empty()) j += "\"materials\":[" + materials + "],";
  if (texCount) j += "\"textures\":[" + textures + "],\"images\":[" + images + "],";
  j += "\"buffers\":[{\"byteLength\":" + std::to_string(b.bin.size()) + ",\"uri\":\"data:application/octet-stream;base64," + base64(b.bin) + "\"}],";
  j += "\"bufferViews\":[" + b.views + "],\"accessors\":[" + b.accessors + "]}\n";
  return j;
}

}  // namespace gsb::io
