#include "io/gltf_loader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "io/errors.h"
#include "io/file_bytes.h"
#include "io/image_decode.h"

namespace gsb::io {
namespace fs = std::filesystem;
namespace {

// ------------------------------------------------------------ file callbacks

struct FsContext {
  std::string file;
  std::optional<Status> failure;  // the first failed file access, reported instead of tinygltf's text
  std::map<std::string, Status> failures;
};

bool fileExists(const std::string& path, void* user) {
  auto* ctx = static_cast<FsContext*>(user);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!ec && fs::is_regular_file(st)) return true;
  Status s = badInput(ctx->file, ec || !fs::exists(st) ? BadInput::kMissingFile : BadInput::kNotRegularFile,
                      "referenced file '" + path + "' " + (ec || !fs::exists(st) ? "does not exist" : fs::is_directory(st) ? "is a directory" : "is not a regular file"));
  ctx->failures[path] = s;
  if (!ctx->failure) ctx->failure = s;
  return false;
}

std::string expandFilePath(const std::string& path, void*) { return path; }  // no wordexp

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<FsContext*>(user);
  Result<std::string> bytes = readFileBytes(ctx->file, "referenced file", path);
  if (!bytes.isOk()) {
    ctx->failures[path] = bytes.status();
    if (!ctx->failure) ctx->failure = bytes.status();
    if (err) *err = bytes.status().message;
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "gsbump never writes through tinygltf";
  return false;
}

// ------------------------------------------------------------ images: keep the bytes, decode later

struct ImageContext {
  const tinygltf::Model* model = nullptr;
  std::map<int, std::string> bytes;  // image index -> encoded file
  std::optional<Status> failure;
  std::string file;
};

bool keepImageBytes(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<ImageContext*>(user);
  if (image->bufferView >= 0) {
    // tinygltf 2.7 hands over &buffer.data[view.byteOffset] with view.byteLength and no
    // range check: look before touching a byte.
    const auto& views = ctx->model->bufferViews;
    const auto& buffers = ctx->model->buffers;
    const tinygltf::BufferView& v = views[std::size_t(image->bufferView)];  // index checked by tinygltf
    const std::size_t have = buffers[std::size_t(v.buffer)].data.size();
    if (v.byteOffset > have || v.byteLength > have - v.byteOffset) {
      ctx->failure = badInput(ctx->file, BadInput::kBufferViewRange,
                              "buffer view " + std::to_string(image->bufferView) + " (image " + std::to_string(index) + ") reaches byte " +
                                  std::to_string(std::uint64_t(v.byteOffset) + v.byteLength) + " of buffer " + std::to_string(v.buffer) +
                                  ", which has " + std::to_string(have));
      if (err) *err = ctx->failure->message;
      return false;
    }
  }
  if (size < 0) return false;
  ctx->bytes[index].assign(reinterpret_cast<const char*>(bytes), std::size_t(size));
  return true;
}

// ------------------------------------------------------------ GLB container, checked before tinygltf

std::uint32_t le32(const std::string& b, std::size_t at) {
  unsigned char c[4];
  std::memcpy(c, b.data() + at, 4);
  return std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16 | std::uint32_t(c[3]) << 24;
}

Status checkGlbContainer(const std::string& file, const std::string& b) {
  if (b.size() < 12) return badInput(file, BadInput::kTruncated, "GLB header needs 12 bytes, the file has " + std::to_string(b.size()));
  if (b.compare(0, 4, "glTF") != 0) return badInput(file, BadInput::kBadMagic, "first 4 bytes are not 'glTF' (not a GLB file)");
  if (le32(b, 4) != 2) return badInput(file, BadInput::kBadMagic, "GLB version " + std::to_string(le32(b, 4)) + ", only 2 is read");
  const std::uint64_t length = le32(b, 8);
  if (length > b.size()) return badInput(file, BadInput::kTruncated, "GLB header declares " + std::to_string(length) + " bytes, the file has " + std::to_string(b.size()));
  if (length < b.size()) return badInput(file, BadInput::kSchema, "GLB header declares " + std::to_string(length) + " bytes, the file has " + std::to_string(b.size()) + " (trailing data)");
  if (length < 20) return badInput(file, BadInput::kTruncated, "GLB has no JSON chunk header");
  const std::uint64_t jsonLen = le32(b, 12);
  if (le32(b, 16) != 0x4E4F534Au) return badInput(file, BadInput::kSchema, "first GLB chunk is not JSON");
  if (jsonLen == 0 || 20 + jsonLen > length)
    return badInput(file, BadInput::kTruncated, "JSON chunk of " + std::to_string(jsonLen) + " bytes does not fit in the " + std::to_string(length) + "-byte file");
  if (jsonLen % 4) return badInput(file, BadInput::kSchema, "JSON chunk length " + std::to_string(jsonLen) + " is not a multiple of 4");
  const std::uint64_t binAt = 20 + jsonLen;
  if (binAt == length) return Status::ok();
  if (binAt + 8 > length) return badInput(file, BadInput::kTruncated, "BIN chunk header cut off at byte " + std::to_string(length));
  const std::uint64_t binLen = le32(b, std::size_t(binAt));
  if (le32(b, std::size_t(binAt) + 4) != 0x004E4942u) return badInput(file, BadInput::kSchema, "second GLB chunk is not BIN");
  if (binAt + 8 + binLen > length)
    return badInput(file, BadInput::kTruncated, "BIN chunk of " + std::to_string(binLen) + " bytes ends past the end of the file (" + std::to_string(length) + " bytes)");
  if (binLen % 4) return badInput(file, BadInput::kSchema, "BIN chunk length " + std::to_string(binLen) + " is not a multiple of 4");
  return Status::ok();
}

// ------------------------------------------------------------ accessors, checked

const char* typeName(int t) {
  switch (t) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    default: return "a matrix or unknown type";
  }
}

int componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

struct Reader {
  const std::string& file;
  const tinygltf::Model& model;

  // The bytes of accessor `index`, checked: the element type, the allowed component
  // types, the count against the limits and the buffer, the view against its buffer.
  struct View {
    const unsigned char* base = nullptr;
    std::size_t count = 0, stride = 0;
    int componentType = 0;
    bool normalized = false;
  };

  Result<View> view(int index, const std::string& what, int type, std::initializer_list<int> componentTypes, std::uint64_t maxCount) const {
    const std::string acc = "accessor " + std::to_string(index) + " (" + what + ")";
    if (index < 0 || std::size_t(index) >= model.accessors.size())
      return badInput(file, BadInput::kBadReference, acc + " does not exist (there are " + std::to_string(model.accessors.size()) + ")");
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    if (a.sparse.isSparse) return badInput(file, BadInput::kUnsupported, acc + " is sparse");
    if (a.type != type) return badInput(file, BadInput::kSchema, acc + " is " + typeName(a.type) + ", expected " + typeName(type));
    bool okType = false;
    for (int c : componentTypes) okType = okType || a.componentType == c;
    if (!okType) return badInput(file, BadInput::kSchema, acc + " has component type " + std::to_string(a.componentType) + ", not one " + what + " may have");
    if (a.count < 1) return badInput(file, BadInput::kSchema, acc + " has count 0");
    if (a.bufferView < 0) return badInput(file, BadInput::kUnsupported, acc + " has no buffer view (all zeros)");
    if (std::size_t(a.bufferView) >= model.bufferViews.size())
      return badInput(file, BadInput::kBadReference, acc + " uses buffer view " + std::to_string(a.bufferView) + ", which does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(a.bufferView)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size())
      return badInput(file, BadInput::kBadReference, "buffer view " + std::to_string(a.bufferView) + " uses buffer " + std::to_string(bv.buffer) + ", which does not exist");
    const std::uint64_t bufferBytes = model.buffers[std::size_t(bv.buffer)].data.size();
    if (std::uint64_t(bv.byteOffset) > bufferBytes || std::uint64_t(bv.byteLength) > bufferBytes - bv.byteOffset)
      return badInput(file, BadInput::kBufferViewRange, "buffer view " + std::to_string(a.bufferView) + " spans bytes " + std::to_string(bv.byteOffset) + ".." +
                                                            std::to_string(std::uint64_t(bv.byteOffset) + bv.byteLength) + " of buffer " +
                                                            std::to_string(bv.buffer) + ", which has " + std::to_string(bufferBytes));
    const int comps = type == TINYGLTF_TYPE_SCALAR ? 1 : type == TINYGLTF_TYPE_VEC2 ? 2 : type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    const std::uint64_t elem = std::uint64_t(comps) * std::uint64_t(componentBytes(a.componentType));
    const std::uint64_t stride = bv.byteStride ? std::uint64_t(bv.byteStride) : elem;
    if (bv.byteStride && (stride < elem || stride > 252 || stride % 4))
      return badInput(file, BadInput::kSchema, "buffer view " + std::to_string(a.bufferView) + " byteStride " + std::to_string(stride) +
                                                   " is not a multiple of 4 in " + std::to_string(elem) + "..252");
    const std::uint64_t count = a.count;
    if (count > maxCount)
      return badInput(file, BadInput::kAbsurdCount, acc + " has count " + std::to_string(count) + "; the limit is " + std::to_string(maxCount));
    const std::uint64_t needs = std::uint64_t(a.byteOffset) + stride * (count - 1) + elem;  // < 2^60: no overflow
    if (std::uint64_t(a.byteOffset) > (std::uint64_t(1) << 40) || needs > bufferBytes)
      return badInput(file, BadInput::kAbsurdCount, acc + " claims " + std::to_string(count) + " elements: needs " + std::to_string(needs) +
                                                        " bytes, but buffer " + std::to_string(bv.buffer) + " holds only " + std::to_string(bufferBytes));
    if (needs > bv.byteLength)
      return badInput(file, BadInput::kAccessorRange, acc + " reads past the end of buffer view " + std::to_string(a.bufferView) + " (needs " +
                                                          std::to_string(needs) + " bytes, has " + std::to_string(bv.byteLength) + ")");
    View v;
    v.base = model.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset + a.byteOffset;
    v.count = std::size_t(count);
    v.stride = std::size_t(stride);
    v.componentType = a.componentType;
    v.normalized = a.normalized;
    return v;
  }

  // Float components, with the normalised integer forms glTF allows for TEXCOORD_n.
  template <int N>
  Result<std::vector<glm::vec<N, float>>> floats(int index, const std::string& what, bool allowNormalized, std::uint64_t maxCount) const {
    const int type = N == 2 ? TINYGLTF_TYPE_VEC2 : N == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
    auto v = allowNormalized ? view(index, what, type, {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}, maxCount)
                             : view(index, what, type, {TINYGLTF_COMPONENT_TYPE_FLOAT}, maxCount);
    if (!v.isOk()) return v.status();
    if (v->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !v->normalized)
      return badInput(file, BadInput::kSchema, "accessor " + std::to_string(index) + " (" + what + ") has integer components that are not normalized");
    std::vector<glm::vec<N, float>> out(v->count);
    for (std::size_t i = 0; i < v->count; ++i) {
      const unsigned char* p = v->base + i * v->stride;
      for (int c = 0; c < N; ++c) {
        if (v->componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) std::memcpy(&out[i][c], p + 4 * c, 4);
        else if (v->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) out[i][c] = float(p[c]) / 255.0f;
        else {
          std::uint16_t s;
          std::memcpy(&s, p + 2 * c, 2);
          out[i][c] = float(s) / 65535.0f;
        }
      }
    }
    return out;
  }

  Result<std::vector<std::uint32_t>> indices(int index) const {
    auto v = view(index, "indices", TINYGLTF_TYPE_SCALAR,
                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}, kMaxIndices);
    if (!v.isOk()) return v.status();
    std::vector<std::uint32_t> out(v->count);
    for (std::size_t i = 0; i < v->count; ++i) {
      const unsigned char* p = v->base + i * v->stride;
      if (v->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) out[i] = p[0];
      else if (v->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        std::uint16_t s;
        std::memcpy(&s, p, 2);
        out[i] = s;
      } else std::memcpy(&out[i], p, 4);
    }
    return out;
  }
};

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "unknown";
  }
}

// Three vertices per triangle with the face normal (glTF's rule for missing normals).
void unweldFlat(LoadedPart& part) {
  Mesh in = std::move(part.mesh);
  Mesh out;
  std::vector<glm::vec4> tangents;
  out.positions.reserve(in.indices.size());
  out.texcoords.reserve(in.indices.size());
  out.normals.reserve(in.indices.size());
  for (std::size_t t = 0; t + 2 < in.indices.size(); t += 3) {
    const glm::vec3 p0 = in.positions[in.indices[t]], p1 = in.positions[in.indices[t + 1]], p2 = in.positions[in.indices[t + 2]];
    glm::dvec3 f = glm::cross(glm::dvec3(p1) - glm::dvec3(p0), glm::dvec3(p2) - glm::dvec3(p0));
    const double len = glm::length(f);
    const glm::vec3 n = len > 0 && std::isfinite(len) ? glm::vec3(f / len) : glm::vec3(0, 0, 1);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t i = in.indices[t + std::size_t(c)];
      out.positions.push_back(in.positions[i]);
      out.texcoords.push_back(in.texcoords[i]);
      out.normals.push_back(n);
      if (part.tangents) tangents.push_back((*part.tangents)[i]);
      out.indices.push_back(std::uint32_t(t + std::size_t(c)));
    }
  }
  part.mesh = std::move(out);
  if (part.tangents) part.tangents = std::move(tangents);
  part.normals = NormalSource::kComputedFlat;
}

struct Loader {
  const std::string& file;
  const tinygltf::Model& model;
  const ImageContext& images;
  const FsContext& fsc;
  const std::string& baseDir;
  std::map<int, LoadedTexture> decoded;

  Result<LoadedTexture> texture(int textureIndex, int texCoord, const std::string& what) {
    if (textureIndex < 0 || std::size_t(textureIndex) >= model.textures.size())
      return badInput(file, BadInput::kBadReference, what + " uses texture " + std::to_string(textureIndex) + ", which does not exist");
    if (texCoord != 0) return badInput(file, BadInput::kUnsupported, what + " uses TEXCOORD_" + std::to_string(texCoord) + "; only TEXCOORD_0 is read");
    const int src = model.textures[std::size_t(textureIndex)].source;
    if (src < 0 || std::size_t(src) >= model.images.size())
      return badInput(file, BadInput::kBadReference, "texture " + std::to_string(textureIndex) + " has image source " + std::to_string(src) + ", which does not exist");
    if (auto it = decoded.find(src); it != decoded.end()) return it->second;
    const tinygltf::Image& img = model.images[std::size_t(src)];
    const auto bytes = images.bytes.find(src);
    if (bytes == images.bytes.end()) {
      if (!img.uri.empty() && !tinygltf::IsDataURI(img.uri))
        if (auto f = fsc.failures.find(resolve(baseDir, img.uri)); f != fsc.failures.end()) return f->second;
      return badInput(file, BadInput::kMissingFile, "image " + std::to_string(src) + (img.uri.empty() ? "" : " '" + img.uri.substr(0, 80) + "'") + " could not be read");
    }
    auto t = decodeImage(file, "image " + std::to_string(src) + (img.uri.empty() || tinygltf::IsDataURI(img.uri) ? "" : " '" + img.uri + "'"), bytes->second);
    if (!t.isOk()) return t.status();
    decoded.emplace(src, t.value());
    return t;
  }

  Result<int> material(int index, LoadedAsset& a, std::map<int, int>& materialOf) {
    if (index < 0) return -1;
    if (std::size_t(index) >= model.materials.size())
      return badInput(file, BadInput::kBadReference, "a primitive uses material " + std::to_string(index) + ", which does not exist");
    if (auto it = materialOf.find(index); it != materialOf.end()) return it->second;
    const tinygltf::Material& m = model.materials[std::size_t(index)];
    LoadedMaterial lm;
    lm.name = m.name.empty() ? "material " + std::to_string(index) : m.name;
    const std::string what = "material " + std::to_string(index);
    const auto& f = m.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4) return badInput(file, BadInput::kSchema, what + " baseColorFactor has " + std::to_string(f.size()) + " components, not 4");
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(f[std::size_t(c)])) return badInput(file, BadInput::kNonFinite, what + " baseColorFactor is NaN or Inf");
      lm.baseColorFactor[c] = float(std::clamp(f[std::size_t(c)], 0.0, 1.0));
    }
    if (!std::isfinite(m.normalTexture.scale) || std::abs(m.normalTexture.scale) > 1e6)
      return badInput(file, BadInput::kNonFinite, what + " normalTexture.scale is not a finite number of at most 1e6");
    lm.normalScale = float(m.normalTexture.scale);
    if (m.normalTexture.index >= 0) {
      auto t = texture(m.normalTexture.index, m.normalTexture.texCoord, what + " normalTexture");
      if (!t.isOk()) return t.status();
      lm.normalMap = std::move(t.value());
    }
    if (m.pbrMetallicRoughness.baseColorTexture.index >= 0) {
      auto t = texture(m.pbrMetallicRoughness.baseColorTexture.index, m.pbrMetallicRoughness.baseColorTexture.texCoord, what + " baseColorTexture");
      if (!t.isOk()) return t.status();
      lm.baseColor = std::move(t.value());
    }
    a.materials.push_back(std::move(lm));
    materialOf[index] = int(a.materials.size()) - 1;
    return int(a.materials.size()) - 1;
  }

  Result<LoadedAsset> run(const std::string& format) {
    LoadedAsset a;
    a.file = file;
    a.format = format;
    for (const std::string& ext : model.extensionsRequired)
      return badInput(file, BadInput::kUnsupported, "requires extension " + ext + ", which gsbump does not implement");
    const Reader r{file, model};
    std::map<int, int> materialOf;
    for (std::size_t mi = 0; mi < model.meshes.size(); ++mi) {
      const tinygltf::Mesh& mesh = model.meshes[mi];
      for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const tinygltf::Primitive& prim = mesh.primitives[pi];
        const std::string name = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1)
          return badInput(file, BadInput::kNotTriangles, name + " has mode " + std::to_string(prim.mode) + " (" + modeName(prim.mode) + "); only TRIANGLES (4) is drawn");
        if (prim.extensions.count("KHR_draco_mesh_compression"))
          return badInput(file, BadInput::kUnsupported, name + " is Draco-compressed");
        const auto attr = [&](const char* s) { auto it = prim.attributes.find(s); return it == prim.attributes.end() ? -2 : it->second; };
        const int pos = attr("POSITION"), nor = attr("NORMAL"), uv = attr("TEXCOORD_0"), tan = attr("TANGENT");
        if (pos == -2) return badInput(file, BadInput::kSchema, name + " has no POSITION attribute");
        if (uv == -2) return badInput(file, BadInput::kNoTexcoords, name + " has no TEXCOORD_0; the gs and Lengyel paths build frames from texcoords");
        LoadedPart part;
        part.name = (mesh.name.empty() ? "mesh " + std::to_string(mi) : mesh.name) + (mesh.primitives.size() > 1 ? "#" + std::to_string(pi) : "");
        auto p = r.floats<3>(pos, "POSITION", false, kMaxVertices);
        if (!p.isOk()) return p.status();
        const std::size_t n = p->size();
        const auto sameCount = [&](std::size_t got, const char* what) -> Status {
          if (got == n) return Status::ok();
          return badInput(file, BadInput::kSchema, name + ": " + what + " has " + std::to_string(got) + " elements, POSITION " + std::to_string(n));
        };
        auto t = r.floats<2>(uv, "TEXCOORD_0", true, kMaxVertices);
        if (!t.isOk()) return t.status();
        if (Status st = sameCount(t->size(), "TEXCOORD_0"); !st) return st;
        part.mesh.positions = std::move(p.value());
        part.mesh.texcoords = std::move(t.value());
        for (glm::vec2& c : part.mesh.texcoords) c.y = 1.0f - c.y;  // glTF v runs down the image, gsbump's up
        bool flat = false;
        if (nor != -2) {
          auto nn = r.floats<3>(nor, "NORMAL", false, kMaxVertices);
          if (!nn.isOk()) return nn.status();
          if (Status st = sameCount(nn->size(), "NORMAL"); !st) return st;
          part.mesh.normals = std::move(nn.value());
        } else {
          part.mesh.normals.assign(n, glm::vec3(0, 0, 1));
          flat = true;
        }
        if (tan != -2) {
          auto tt = r.floats<4>(tan, "TANGENT", false, kMaxVertices);
          if (!tt.isOk()) return tt.status();
          if (Status st = sameCount(tt->size(), "TANGENT"); !st) return st;
          for (std::size_t v = 0; v < tt->size(); ++v) {
            float& w = tt.value()[v].w;
            if (std::abs(std::abs(w) - 1.0f) <= 1e-4f) w = w < 0 ? -1.0f : 1.0f;  // writers round; w is a sign
          }
          part.tangents = std::move(tt.value());
        }
        if (prim.indices >= 0) {
          auto ix = r.indices(prim.indices);
          if (!ix.isOk()) return ix.status();
          part.mesh.indices = std::move(ix.value());
        } else {
          part.mesh.indices.resize(n);
          for (std::size_t i = 0; i < n; ++i) part.mesh.indices[i] = std::uint32_t(i);
        }
        if (part.mesh.indices.size() % 3)
          return badInput(file, BadInput::kNotTriangles, name + " has " + std::to_string(part.mesh.indices.size()) + " indices, not a multiple of 3");
        for (std::size_t i = 0; i < part.mesh.indices.size(); ++i)
          if (part.mesh.indices[i] >= n)
            return badInput(file, BadInput::kIndexRange, name + ": index " + std::to_string(i) + " is " + std::to_string(part.mesh.indices[i]) +
                                                             " but there are " + std::to_string(n) + " vertices");
        auto mat = material(prim.material, a, materialOf);
        if (!mat.isOk()) return mat.status();
        part.material = mat.value();
        if (flat) unweldFlat(part);
        a.parts.push_back(std::move(part));
      }
    }
    if (a.parts.empty()) return badInput(file, BadInput::kEmpty, "no mesh primitives");
    if (Status st = validateAsset(a); !st) return st;
    return a;
  }
};

}  // namespace

Result<LoadedAsset> parseGltf(const std::string& file, const std::string& bytes, bool binary, const std::string& baseDir) {
  if (binary) {
    if (Status st = checkGlbContainer(file, bytes); !st) return st;
  } else if (bytes.empty()) {
    return badInput(file, BadInput::kTruncated, "the file is empty");
  }
  if (bytes.size() > 0xFFFFFFF0u) return badInput(file, BadInput::kUnreadable, "over 4 GiB");
  FsContext fsc;
  fsc.file = file;
  tinygltf::Model model;
  ImageContext ic;
  ic.model = &model;
  ic.file = file;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &fsc});
  loader.SetImageLoader(&keepImageBytes, &ic);
  loader.SetPreserveImageChannels(true);
  std::string err, warn;
  bool ok = false;
  try {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(bytes.size()), baseDir)
                : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir);
  } catch (const std::exception& e) {
    return badInput(file, BadInput::kParse, std::string("tinygltf: ") + e.what());
  }
  if (!ok) {
    if (ic.failure) return *ic.failure;
    if (fsc.failure) return *fsc.failure;
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    if (err.size() > 300) err = err.substr(0, 300) + "...";
    const bool json = err.find("JSON") != std::string::npos || err.find("json") != std::string::npos || err.find("parse error") != std::string::npos;
    return badInput(file, json ? BadInput::kParse : BadInput::kSchema, "tinygltf: " + (err.empty() ? std::string("rejected the file") : err));
  }
  if (model.asset.version.empty() || model.asset.version.compare(0, 2, "2.") != 0)
    return badInput(file, BadInput::kSchema, "asset.version is '" + model.asset.version.substr(0, 20) + "', not 2.x");
  Loader l{file, model, ic, fsc, baseDir, {}};
  return l.run(binary ? "glb" : "gltf");
}

Result<LoadedAsset> loadGltf(const std::string& path) {
  Result<std::string> bytes = readFileBytes(path, "", path);
  if (!bytes.isOk()) return bytes.status();
  const std::string ext = fs::path(path).extension().string();
  const bool binary = ext == ".glb" || ext == ".GLB";
  return parseGltf(path, bytes.value(), binary, directoryOf(path));
}

}  // namespace gsb::io
