// Test and seed fixtures: small glTF, GLB, OBJ and PNG files that gsbump makes itself.
// Each maker returns valid content; tests corrupt it with plain text or byte edits.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include <gsbump/io/gltf_writer.h>

namespace gsb::fixtures {

inline void writeFile(const std::filesystem::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

inline std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("fixture text not found: " + from);
  return s.replace(at, from.size(), to);
}

// An RGBA PNG of w x h, every texel `rgba`.
inline std::string png(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
  std::vector<std::uint8_t> px(std::size_t(w) * h * 4);
  for (std::size_t i = 0; i < px.size(); i += 4) px[i] = r, px[i + 1] = g, px[i + 2] = b, px[i + 3] = a;
  std::string out;
  stbi_write_png_to_func([](void* ctx, void* data,
                            int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), std::size_t(size)); },
                         &out, w, h, 4, px.data(), w * 4);
  return out;
}

// A PNG header (signature + IHDR) claiming w x h, with no image data.
inline std::string pngHeaderOnly(std::uint32_t w, std::uint32_t h) {
  std::string s("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
  for (std::uint32_t v : {w, h})
    for (int sh = 24; sh >= 0; sh -= 8) s += char((v >> sh) & 255);
  s += std::string("\x08\x06\0\0\0", 5);
  s += std::string("\0\0\0\0", 4);  // CRC (wrong; the size is read before it matters)
  return s;
}

// A unit quad in the XY plane: 4 vertices, 2 triangles, glTF texcoords (v down), normals
// +Z, tangents (1,0,0,1), uint16 indices. Buffer layout (bytes): POSITION 0..47,
// NORMAL 48..95, TEXCOORD_0 96..127, TANGENT 128..191, indices 192..203.
inline std::string quadBuffer() {
  const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float nor[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float uv[] = {0, 1, 1, 1, 1, 0, 0, 0};
  const float tan[] = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
  const std::uint16_t idx[] = {0, 1, 2, 0, 2, 3};
  std::string b;
  b.append(reinterpret_cast<const char*>(pos), sizeof pos);
  b.append(reinterpret_cast<const char*>(nor), sizeof nor);
  b.append(reinterpret_cast<const char*>(uv), sizeof uv);
  b.append(reinterpret_cast<const char*>(tan), sizeof tan);
  b.append(reinterpret_cast<const char*>(idx), sizeof idx);
  return b;
}

// `bufferUri`: "" for a GLB's BIN chunk, a file name, or "data" for an embedded data URI.
// `material` adds material 0 with normalTexture (image 0, uri `imageUri`) and scale 0.5.
inline std::string quadJson(const std::string& bufferUri, bool material = false, const std::string& imageUri = "n.png") {
  const std::string buf = quadBuffer();
  std::string uri;
  if (bufferUri == "data") uri = ",\"uri\":\"data:application/octet-stream;base64," + io::base64(buf) + "\"";
  else if (!bufferUri.empty()) uri = ",\"uri\":\"" + bufferUri + "\"";
  std::string j = "{\"asset\":{\"version\":\"2.0\"},";
  j += "\"meshes\":[{\"name\":\"quad\",\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1,\"TEXCOORD_0\":2,\"TANGENT\":3},"
       "\"indices\":4,\"mode\":4";
  j += material ? ",\"material\":0}]}]," : "}]}],";
  if (material)
    j += "\"materials\":[{\"name\":\"m\",\"normalTexture\":{\"index\":0,\"scale\":0.5}}],\"textures\":[{\"source\":0}],\"images\":[{"
         "\"uri\":\"" +
         imageUri + "\"}],";
  j += "\"buffers\":[{\"byteLength\":204" + uri + "}],";
  j += "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48},{\"buffer\":0,\"byteOffset\":48,\"byteLength\":48},"
       "{\"buffer\":0,\"byteOffset\":96,\"byteLength\":32},{\"buffer\":0,\"byteOffset\":128,\"byteLength\":64},"
       "{\"buffer\":0,\"byteOffset\":192,\"byteLength\":12}],";
  j += "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\",\"min\":[-1,-1,0],\"max\":[1,1,0]},"
       "{\"bufferView\":1,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\"},"
       "{\"bufferView\":2,\"componentType\":5126,\"count\":4,\"type\":\"VEC2\"},"
       "{\"bufferView\":3,\"componentType\":5126,\"count\":4,\"type\":\"VEC4\"},"
       "{\"bufferView\":4,\"componentType\":5123,\"count\":6,\"type\":\"SCALAR\"}]}";
  return j;
}

inline void put32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 255);
}

// A GLB container around `json` (space-padded) and `bin` (zero-padded).
inline std::string glb(std::string json, std::string bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  put32(out, 2);
  put32(out, std::uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put32(out, std::uint32_t(json.size()));
  put32(out, 0x4E4F534Au);
  out += json;
  if (!bin.empty()) {
    put32(out, std::uint32_t(bin.size()));
    put32(out, 0x004E4942u);
    out += bin;
  }
  return out;
}

inline std::string quadGlb() { return glb(quadJson(""), quadBuffer()); }

// Two quads side by side sharing the seam x = 0 in position but not in texcoords: the
// left island maps u = x + 1 (handedness +1), the right one is mirrored, u = 1 - x
// (handedness -1); normals +Z. 6 positions, 8 texcoords, 4 triangles.
inline std::string mirroredObj() {
  return "# two UV islands, mirrored at x = 0\n"
         "v -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 0\nv 1 1 0\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"  // left island
         "vt 1 0\nvt 0 0\nvt 0 1\nvt 1 1\n"  // right island: u runs towards -x
         "vn 0 0 1\n"
         "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
         "f 2/5/1 5/6/1 6/7/1\nf 2/5/1 6/7/1 3/8/1\n";
}

// A fan of triangles including a zero-area one (repeated position), a needle and one
// whose texcoords are collinear (zero UV determinant); no normals.
inline std::string degenerateObj() {
  return "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1e-7 0\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 2 0\nvt 3 0\n"
         "f 1/1 2/2 3/3\n"   // ordinary
         "f 1/1 1/1 3/3\n"   // zero area: a repeated corner
         "f 2/2 5/5 6/6\n"   // needle
         "f 1/1 2/2 4/5\n";  // texcoords collinear (0,0), (1,0), (2,0): UV determinant 0
}

}  // namespace gsb::fixtures
