#include <gsbump/io/gltf_writer.h>

#include <cstdio>
#include <cstring>
#include <limits>

#include <gsbump/core/method_tangents.h>  // adviseHugePages
#include <gsbump/io/text_encoding.h>

namespace gsb::io {
namespace {

std::string num(double d) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", d);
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

Document build(const LoadedAsset& a, const std::vector<std::optional<std::vector<glm::vec4>>>& tangents, bool embedImages) {
  Builder b;
  std::string meshes, nodes, sceneNodes;
  // A part without texcoords has no TEXCOORD_0, so it cannot use a textured material (the
  // textures would have no coordinates): it gets an untextured twin of its material.
  const auto textured = [&](int m) {
    return m >= 0 && std::size_t(m) < a.materials.size() &&
           (a.materials[std::size_t(m)].normalMap || a.materials[std::size_t(m)].baseColor);
  };
  std::vector<int> untexturedOf(a.materials.size(), -1), untextured;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const LoadedPart& p = a.parts[i];
    const Mesh& m = p.mesh;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& v : m.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
    const std::string minmax = ",\"min\":[" + num(lo.x) + "," + num(lo.y) + "," + num(lo.z) + "],\"max\":[" + num(hi.x) + "," + num(hi.y) +
                               "," + num(hi.z) + "]";
    const int pos = b.add(m.positions.data(), m.positions.size() * 12, 5126, "VEC3", m.positions.size(), kArrayBuffer, minmax);
    const int nor = b.add(m.normals.data(), m.normals.size() * 12, 5126, "VEC3", m.normals.size(), kArrayBuffer);
    std::string attrs = "\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nor);
    if (p.hasTexcoords)
      attrs += ",\"TEXCOORD_0\":" +
               std::to_string(b.add(m.texcoords.data(), m.texcoords.size() * 8, 5126, "VEC2", m.texcoords.size(), kArrayBuffer, "", true));
    if (i < tangents.size() && tangents[i]) {
      const std::vector<glm::vec4>& t = *tangents[i];
      attrs += ",\"TANGENT\":" + std::to_string(b.add(t.data(), t.size() * 16, 5126, "VEC4", t.size(), kArrayBuffer));
    }
    const int idx = b.add(m.indices.data(), m.indices.size() * 4, 5125, "SCALAR", m.indices.size(), kElementArrayBuffer);
    std::string prim = "{\"attributes\":{" + attrs + "},\"indices\":" + std::to_string(idx) + ",\"mode\":4";
    int material = p.material;
    if (!p.hasTexcoords && textured(material)) {
      int& twin = untexturedOf[std::size_t(material)];
      if (twin < 0) twin = int(a.materials.size() + untextured.size()), untextured.push_back(material);
      material = twin;
    }
    if (material >= 0) prim += ",\"material\":" + std::to_string(material);
    prim += "}";
    meshes += std::string(i ? "," : "") + "{\"name\":" + quoted(p.name) + ",\"primitives\":[" + prim + "]}";
    nodes += std::string(i ? "," : "") + "{\"name\":" + quoted(p.name) + ",\"mesh\":" + std::to_string(i) + "}";
    sceneNodes += std::string(i ? "," : "") + std::to_string(i);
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
