#include <gsbump/io/gltf_loader.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string_view>

#include <gsbump/io/errors.h>
#include <gsbump/io/image_decode.h>
#include <gsbump/io/text_encoding.h>
#include "io/file_bytes.h"
#include "io/gltf_motion.h"
#include "io/gltf_reader.h"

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
                      "referenced file '" + path + "' " +
                          (ec || !fs::exists(st)  ? "does not exist"
                           : fs::is_directory(st) ? "is a directory"
                                                  : "is not a regular file"));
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

bool keepImageBytes(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int, const unsigned char* bytes, int size,
                    void* user) {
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
  if (length > b.size())
    return badInput(file, BadInput::kTruncated,
                    "GLB header declares " + std::to_string(length) + " bytes, the file has " + std::to_string(b.size()));
  if (length < b.size())
    return badInput(file, BadInput::kSchema,
                    "GLB header declares " + std::to_string(length) + " bytes, the file has " + std::to_string(b.size()) +
                        " (trailing data)");
  if (length < 20) return badInput(file, BadInput::kTruncated, "GLB has no JSON chunk header");
  const std::uint64_t jsonLen = le32(b, 12);
  if (le32(b, 16) != 0x4E4F534Au) return badInput(file, BadInput::kSchema, "first GLB chunk is not JSON");
  if (jsonLen == 0 || 20 + jsonLen > length)
    return badInput(file, BadInput::kTruncated,
                    "JSON chunk of " + std::to_string(jsonLen) + " bytes does not fit in the " + std::to_string(length) + "-byte file");
  if (jsonLen % 4) return badInput(file, BadInput::kSchema, "JSON chunk length " + std::to_string(jsonLen) + " is not a multiple of 4");
  const std::uint64_t binAt = 20 + jsonLen;
  if (binAt == length) return Status::ok();
  if (binAt + 8 > length) return badInput(file, BadInput::kTruncated, "BIN chunk header cut off at byte " + std::to_string(length));
  const std::uint64_t binLen = le32(b, std::size_t(binAt));
  if (le32(b, std::size_t(binAt) + 4) != 0x004E4942u) return badInput(file, BadInput::kSchema, "second GLB chunk is not BIN");
  if (binAt + 8 + binLen > length)
    return badInput(file, BadInput::kTruncated,
                    "BIN chunk of " + std::to_string(binLen) + " bytes ends past the end of the file (" + std::to_string(length) +
                        " bytes)");
  if (binLen % 4) return badInput(file, BadInput::kSchema, "BIN chunk length " + std::to_string(binLen) + " is not a multiple of 4");
  return Status::ok();
}

using namespace gltf_reader;

// ------------------------------------------------------------ primitives

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "unknown";
  }
}

// The triangle list of a TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN primitive whose
// vertices come in the order `order` (its indices, or 0..n-1). Strip triangle i is
// (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i, so all keep the first one's
// winding (glTF 2.0, 3.7.2.1); strip triangles with a repeated vertex (the degenerate
// ones that stitch strips together) are dropped. Fan triangle i is (0, i+1, i+2).
std::vector<std::uint32_t> triangleList(int mode, std::vector<std::uint32_t> order) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return order;
  std::vector<std::uint32_t> out;
  if (order.size() < 3) return out;
  out.reserve(3 * (order.size() - 2));
  for (std::size_t i = 0; i + 2 < order.size(); ++i) {
    std::uint32_t a = order[i], b = order[i + 1];
    const std::uint32_t c = order[i + 2];
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) a = order[0];
    else if (i % 2) std::swap(a, b);
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP && (a == b || b == c || a == c)) continue;
    out.insert(out.end(), {a, b, c});
  }
  return out;
}

// Three vertices per triangle with the face normal (glTF's rule for missing normals).
void unweldFlat(LoadedPart& part) {
  Mesh in = std::move(part.mesh);
  Mesh out;
  std::vector<glm::vec4> tangents;
  std::vector<std::uint32_t> sources;  // the stored vertex each new one copies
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
      sources.push_back(i);
      out.indices.push_back(std::uint32_t(t + std::size_t(c)));
    }
  }
  part.mesh = std::move(out);
  if (part.tangents) part.tangents = std::move(tangents);
  // The skin and the morph targets follow their vertices.
  const auto gather = [&](auto& arr) {
    if (arr.empty()) return;
    std::remove_reference_t<decltype(arr)> copy;
    copy.reserve(sources.size());
    for (std::uint32_t i : sources) copy.push_back(arr[i]);
    arr = std::move(copy);
  };
  for (InfluenceSet& set : part.deformer.influences) gather(set.joints), gather(set.weights);
  for (MorphTarget& t : part.deformer.targets) gather(t.positions), gather(t.normals), gather(t.tangents);
  part.normals = NormalSource::kComputedFlat;
}

// ------------------------------------------------------------ KHR_texture_transform

// uv' = T(offset) * R(rotation) * S(scale) * uv in glTF's uv space (origin at the top
// left of the image, v down), with R = [cos sin; -sin cos]: the UVs turn
// counter-clockwise in that v-down space by `rotation` radians, as the extension's text
// says and its TextureTransformTest sample model and the viewers that pass it do. (The
// GLSL listing in the extension's README builds the transpose: KhronosGroup/glTF#1563.)
struct UvTransform {
  glm::dvec2 offset{0.0}, scale{1.0};
  double rotation = 0.0;
  std::optional<int> texCoord;  // overrides the textureInfo's texCoord

  glm::dvec2 apply(glm::dvec2 uv) const {
    const double c = std::cos(rotation), s = std::sin(rotation);
    const glm::dvec2 q = uv * scale;
    return {c * q.x + s * q.y + offset.x, -s * q.x + c * q.y + offset.y};
  }
  bool sameMapping(const UvTransform& o) const { return offset == o.offset && scale == o.scale && rotation == o.rotation; }
};

bool sameMapping(const std::optional<UvTransform>& a, const std::optional<UvTransform>& b) {
  const UvTransform none;
  return (a ? *a : none).sameMapping(b ? *b : none);
}

// The extensions gsbump implements, and those it may ignore because they change only
// shading it does not do (docs/formats.md lists the same).
bool implementedExtension(const std::string& ext) {
  static const char* const kImplemented[] = {
      "KHR_mesh_quantization",     "KHR_texture_transform",      "KHR_materials_emissive_strength",
      "KHR_materials_ior",         "KHR_materials_specular",     "KHR_materials_clearcoat",
      "KHR_materials_sheen",       "KHR_materials_transmission", "KHR_materials_volume",
      "KHR_materials_iridescence", "KHR_materials_anisotropy",   "KHR_materials_dispersion",
      "KHR_materials_unlit",
  };
  for (const char* e : kImplemented)
    if (ext == e) return true;
  return false;
}

// ------------------------------------------------------------ the loader

constexpr int kMaxNodeDepth = 1024;                          // node hierarchy levels
constexpr std::size_t kMaxInstances = std::size_t(1) << 20;  // placements of parts
constexpr double kAffineTolerance = 1e-6;                    // a node matrix's last row

template <int C, int R>
bool finiteMatrix(const glm::mat<C, R, double>& m) {
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// How a material maps its textures: the TEXCOORD_n set the part's texcoords (and so
// its tangent frame) come from, and that texture's KHR_texture_transform.
struct MaterialUse {
  int index = -1;  // into LoadedAsset::materials
  int texCoord = 0;
  std::optional<UvTransform> transform;
};

// A node that draws a mesh, with its world matrix.
struct Placement {
  int node = 0, mesh = 0;
  glm::dmat4 world{1.0};
};

struct Loader {
  const std::string& file;
  const tinygltf::Model& model;
  const ImageContext& images;
  const FsContext& fsc;
  const std::string& baseDir;
  std::map<int, LoadedTexture> decoded;
  std::map<int, MaterialUse> materialOf;

  Loader(const std::string& f, const tinygltf::Model& m, const ImageContext& ic, const FsContext& fs, const std::string& dir)
      : file(f), model(m), images(ic), fsc(fs), baseDir(dir) {}

  Status schema(const std::string& detail) const { return badInput(file, BadInput::kSchema, detail); }

  Result<LoadedTexture> texture(int textureIndex, const std::string& what) {
    if (textureIndex < 0 || std::size_t(textureIndex) >= model.textures.size())
      return badInput(file, BadInput::kBadReference, what + " uses texture " + std::to_string(textureIndex) + ", which does not exist");
    const int src = model.textures[std::size_t(textureIndex)].source;
    if (src < 0 || std::size_t(src) >= model.images.size())
      return badInput(file, BadInput::kBadReference,
                      "texture " + std::to_string(textureIndex) + " has image source " + std::to_string(src) + ", which does not exist");
    if (auto it = decoded.find(src); it != decoded.end()) return it->second;
    const tinygltf::Image& img = model.images[std::size_t(src)];
    const auto bytes = images.bytes.find(src);
    if (bytes == images.bytes.end()) {
      if (!img.uri.empty() && !tinygltf::IsDataURI(img.uri))
        if (auto f = fsc.failures.find(resolve(baseDir, img.uri)); f != fsc.failures.end()) return f->second;
      return badInput(file, BadInput::kMissingFile,
                      "image " + std::to_string(src) + (img.uri.empty() ? "" : " '" + img.uri.substr(0, 80) + "'") + " could not be read");
    }
    auto t = decodeImage(file,
                         "image " + std::to_string(src) + (img.uri.empty() || tinygltf::IsDataURI(img.uri) ? "" : " '" + img.uri + "'"),
                         bytes->second);
    if (!t.isOk()) return t.status();
    decoded.emplace(src, t.value());
    return t;
  }

  // A textureInfo's KHR_texture_transform, checked; none when absent.
  Result<std::optional<UvTransform>> uvTransform(const tinygltf::ExtensionMap& extensions, const std::string& what) const {
    const auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end()) return std::optional<UvTransform>{};
    const tinygltf::Value& v = it->second;
    const std::string w = what + " KHR_texture_transform";
    if (!v.IsObject()) return schema(w + " is not an object");
    UvTransform t;
    for (const char* key : {"offset", "scale"}) {
      if (!v.Has(key)) continue;
      const tinygltf::Value& a = v.Get(key);
      if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber())
        return schema(w + " " + key + " is not an array of 2 numbers");
      const glm::dvec2 x(a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble());
      if (!std::isfinite(x.x) || !std::isfinite(x.y)) return badInput(file, BadInput::kNonFinite, w + " " + key + " is NaN or Inf");
      (std::strcmp(key, "offset") == 0 ? t.offset : t.scale) = x;
    }
    if (v.Has("rotation")) {
      const tinygltf::Value& r = v.Get("rotation");
      if (!r.IsNumber()) return schema(w + " rotation is not a number");
      t.rotation = r.GetNumberAsDouble();
      if (!std::isfinite(t.rotation)) return badInput(file, BadInput::kNonFinite, w + " rotation is NaN or Inf");
    }
    if (v.Has("texCoord")) {
      const tinygltf::Value& c = v.Get("texCoord");
      if (!c.IsInt() || c.GetNumberAsInt() < 0) return schema(w + " texCoord is not an integer >= 0");
      t.texCoord = c.GetNumberAsInt();
    }
    return std::optional<UvTransform>(t);
  }

  Result<MaterialUse> material(int index, LoadedAsset& a) {
    if (index < 0) return MaterialUse{};
    if (std::size_t(index) >= model.materials.size())
      return badInput(file, BadInput::kBadReference, "a primitive uses material " + std::to_string(index) + ", which does not exist");
    if (auto it = materialOf.find(index); it != materialOf.end()) return it->second;
    const tinygltf::Material& m = model.materials[std::size_t(index)];
    LoadedMaterial lm;
    lm.name = m.name.empty() ? "material " + std::to_string(index) : m.name;
    const std::string what = "material " + std::to_string(index);
    const auto& f = m.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4) return schema(what + " baseColorFactor has " + std::to_string(f.size()) + " components, not 4");
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(f[std::size_t(c)])) return badInput(file, BadInput::kNonFinite, what + " baseColorFactor is NaN or Inf");
      lm.baseColorFactor[c] = float(std::clamp(f[std::size_t(c)], 0.0, 1.0));
    }
    if (!std::isfinite(m.normalTexture.scale) || std::abs(m.normalTexture.scale) > 1e6)
      return badInput(file, BadInput::kNonFinite, what + " normalTexture.scale is not a finite number of at most 1e6");
    lm.normalScale = float(m.normalTexture.scale);
    const tinygltf::NormalTextureInfo& nt = m.normalTexture;
    const tinygltf::TextureInfo& bt = m.pbrMetallicRoughness.baseColorTexture;
    auto ntResult = uvTransform(nt.extensions, what + " normalTexture");
    if (!ntResult.isOk()) return ntResult.status();
    auto btResult = uvTransform(bt.extensions, what + " baseColorTexture");
    if (!btResult.isOk()) return btResult.status();
    const std::optional<UvTransform> ntTransform = ntResult.value(), btTransform = btResult.value();
    const int ntSet = ntTransform && ntTransform->texCoord ? *ntTransform->texCoord : nt.texCoord;
    const int btSet = btTransform && btTransform->texCoord ? *btTransform->texCoord : bt.texCoord;
    MaterialUse use;
    if (nt.index >= 0) {
      if (ntSet < 0) return schema(what + " normalTexture texCoord is " + std::to_string(ntSet));
      auto t = texture(nt.index, what + " normalTexture");
      if (!t.isOk()) return t.status();
      lm.normalMap = std::move(t.value());
      use.texCoord = ntSet;
      use.transform = ntTransform;
    }
    if (bt.index >= 0) {
      if (btSet < 0) return schema(what + " baseColorTexture texCoord is " + std::to_string(btSet));
      auto t = texture(bt.index, what + " baseColorTexture");
      if (!t.isOk()) return t.status();
      lm.baseColor = std::move(t.value());
      if (nt.index < 0) {
        use.texCoord = btSet;
        use.transform = btTransform;
      } else {
        const std::string named = file + ": " + what + " ('" + lm.name + "'): ";
        if (btSet != ntSet)
          a.warnings.push_back(named + "baseColorTexture uses TEXCOORD_" + std::to_string(btSet) + " and normalTexture TEXCOORD_" +
                               std::to_string(ntSet) + "; both are drawn with TEXCOORD_" + std::to_string(ntSet));
        if (!sameMapping(ntTransform, btTransform))
          a.warnings.push_back(
              named + "baseColorTexture has another KHR_texture_transform than normalTexture; both are drawn with the normal texture's");
      }
    }
    a.materials.push_back(std::move(lm));
    use.index = int(a.materials.size()) - 1;
    materialOf[index] = use;
    return use;
  }

  // ---------------------------------------------------------- scene graph

  std::string nodeLabel(int i) const {
    const std::string& n = model.nodes[std::size_t(i)].name;
    return "node " + std::to_string(i) + (n.empty() ? "" : " ('" + n.substr(0, 80) + "')");
  }
  std::string nodeName(int i) const {
    const std::string& n = model.nodes[std::size_t(i)].name;
    return n.empty() ? "node " + std::to_string(i) : n;
  }

  // The node's local matrix: `matrix` (column-major, affine), or T * R * S.
  Result<glm::dmat4> localMatrix(int i) const {
    const tinygltf::Node& n = model.nodes[std::size_t(i)];
    const std::string what = nodeLabel(i);
    const auto check = [&](const std::vector<double>& v, std::size_t want, const char* key) -> Status {
      if (!v.empty() && v.size() != want)
        return schema(what + " " + key + " has " + std::to_string(v.size()) + " numbers, not " + std::to_string(want));
      for (double x : v)
        if (!std::isfinite(x)) return badInput(file, BadInput::kNonFinite, what + " " + key + " is NaN or Inf");
      return Status::ok();
    };
    if (Status st = check(n.matrix, 16, "matrix"); !st) return st;
    if (Status st = check(n.translation, 3, "translation"); !st) return st;
    if (Status st = check(n.rotation, 4, "rotation"); !st) return st;
    if (Status st = check(n.scale, 3, "scale"); !st) return st;
    glm::dmat4 m(1.0);
    if (!n.matrix.empty()) {
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[std::size_t(4 * c + r)];
      if (std::abs(m[0][3]) > kAffineTolerance || std::abs(m[1][3]) > kAffineTolerance || std::abs(m[2][3]) > kAffineTolerance ||
          std::abs(m[3][3] - 1.0) > kAffineTolerance)
        return schema(what + " matrix is not affine: its last row is " + std::to_string(m[0][3]) + " " + std::to_string(m[1][3]) + " " +
                      std::to_string(m[2][3]) + " " + std::to_string(m[3][3]) + ", not 0 0 0 1");
      m[0][3] = m[1][3] = m[2][3] = 0.0;
      m[3][3] = 1.0;
      return m;
    }
    if (!n.rotation.empty()) {
      double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
      const double len = std::sqrt(x * x + y * y + z * z + w * w);
      if (!(len > 0) || !std::isfinite(len))
        return schema(what + " rotation is not a unit quaternion (its length is " + std::to_string(len) + ")");
      x /= len, y /= len, z /= len, w /= len;  // glTF requires unit length; writers round
      m[0] = glm::dvec4(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0);
      m[1] = glm::dvec4(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0);
      m[2] = glm::dvec4(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0);
    }
    if (!n.scale.empty())
      for (int c = 0; c < 3; ++c) m[c] *= n.scale[std::size_t(c)];
    if (!n.translation.empty()) m[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
    return m;
  }

  // The nodes that draw a mesh in the scene gsbump shows (the default scene, else
  // scenes[0], else every root node), depth first, with world = parent * local.
  // `noNodes`: the file has neither scenes nor nodes (each mesh is drawn once as is).
  Result<std::vector<Placement>> placements(std::string& sceneWhat, bool& noNodes) const {
    const std::size_t count = model.nodes.size();
    // The hierarchy must be a forest: one parent at most, no node its own ancestor.
    std::vector<int> parent(count, -1);
    for (std::size_t p = 0; p < count; ++p)
      for (int c : model.nodes[p].children) {
        if (c < 0 || std::size_t(c) >= count)
          return badInput(file, BadInput::kBadReference,
                          nodeLabel(int(p)) + " lists child " + std::to_string(c) + ", which does not exist (there are " +
                              std::to_string(count) + " nodes)");
        if (std::size_t(c) == p) return schema(nodeLabel(c) + " lists itself as a child");
        if (parent[std::size_t(c)] >= 0)
          return schema(nodeLabel(c) + " is listed as a child twice (by node " + std::to_string(parent[std::size_t(c)]) + " and node " +
                        std::to_string(p) + "); the node hierarchy must be a set of trees");
        parent[std::size_t(c)] = int(p);
      }
    {
      // With at most one parent each, the nodes no root reaches lie on a cycle or below one.
      std::vector<char> reached(count, 0);
      std::vector<int> stack;
      for (std::size_t i = 0; i < count; ++i)
        if (parent[i] < 0) stack.push_back(int(i));
      while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        reached[std::size_t(n)] = 1;
        for (int c : model.nodes[std::size_t(n)].children) stack.push_back(c);
      }
      for (std::size_t i = 0; i < count; ++i) {
        if (reached[i]) continue;
        int onCycle = int(i);
        for (std::size_t k = 0; k < count; ++k) onCycle = parent[std::size_t(onCycle)];  // count steps up: inside the cycle
        return schema("the node hierarchy has a cycle through " + nodeLabel(onCycle) + " (a node is its own ancestor)");
      }
    }
    std::vector<int> roots;
    if (!model.scenes.empty()) {
      const int s = model.defaultScene == -1 ? 0 : model.defaultScene;
      if (s < 0 || std::size_t(s) >= model.scenes.size())
        return badInput(file, BadInput::kBadReference,
                        "the default scene is " + std::to_string(s) + ", which does not exist (there are " +
                            std::to_string(model.scenes.size()) + " scenes)");
      const tinygltf::Scene& scene = model.scenes[std::size_t(s)];
      sceneWhat = "scene " + std::to_string(s) + (scene.name.empty() ? "" : " ('" + scene.name.substr(0, 80) + "')");
      std::vector<char> listed(count, 0);
      for (int r : scene.nodes) {
        if (r < 0 || std::size_t(r) >= count)
          return badInput(file, BadInput::kBadReference,
                          sceneWhat + " lists node " + std::to_string(r) + ", which does not exist (there are " + std::to_string(count) +
                              " nodes)");
        if (parent[std::size_t(r)] >= 0)
          return schema(sceneWhat + " lists " + nodeLabel(r) + " as a root node, but node " + std::to_string(parent[std::size_t(r)]) +
                        " has it as a child");
        if (listed[std::size_t(r)]) return schema(sceneWhat + " lists " + nodeLabel(r) + " twice");
        listed[std::size_t(r)] = 1;
        roots.push_back(r);
      }
    } else if (count) {
      sceneWhat = "the root nodes (the file has no scenes)";
      for (std::size_t i = 0; i < count; ++i)
        if (parent[i] < 0) roots.push_back(int(i));
    } else {
      noNodes = true;
      return std::vector<Placement>{};
    }
    struct Item {
      int node, depth;
      glm::dmat4 parentWorld;
    };
    std::vector<Item> stack;
    for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.push_back({*r, 1, glm::dmat4(1.0)});
    std::vector<Placement> out;
    while (!stack.empty()) {
      const Item it = stack.back();
      stack.pop_back();
      if (it.depth > kMaxNodeDepth)
        return schema("the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth) + " levels at " + nodeLabel(it.node));
      auto local = localMatrix(it.node);
      if (!local.isOk()) return local.status();
      const glm::dmat4 world = it.parentWorld * local.value();
      const tinygltf::Node& n = model.nodes[std::size_t(it.node)];
      if (!finiteMatrix(world))
        return badInput(file, BadInput::kNonFinite,
                        nodeLabel(it.node) + ": the world matrix (the transforms down to it, composed) is not finite");
      if (n.mesh != -1) {
        if (n.mesh < 0 || std::size_t(n.mesh) >= model.meshes.size())
          return badInput(file, BadInput::kBadReference,
                          nodeLabel(it.node) + " uses mesh " + std::to_string(n.mesh) + ", which does not exist (there are " +
                              std::to_string(model.meshes.size()) + ")");
        const double det = glm::determinant(glm::dmat3(world));
        if (!std::isfinite(det))
          return badInput(file, BadInput::kNonFinite, nodeLabel(it.node) + ": the world matrix's determinant is not finite");
        if (det == 0)
          return schema(nodeLabel(it.node) + ": the world matrix is singular (determinant 0), so its mesh has no shape to draw");
        if (out.size() >= kMaxInstances)
          return badInput(file, BadInput::kAbsurdCount, "more than " + std::to_string(kMaxInstances) + " nodes draw a mesh");
        out.push_back({it.node, n.mesh, world});
      }
      for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back({*c, it.depth + 1, world});
    }
    return out;
  }

  // ---------------------------------------------------------- meshes

  struct Tally {
    int pointsOrLines = 0, noTriangles = 0, noTexcoords = 0, otherTargets = 0;
    std::string firstPointsOrLines, firstNoTexcoords, firstOtherTarget;
  };

  // One part from mesh `mi` primitive `pi`, pushed onto a.parts; nothing for points,
  // lines and primitives without a triangle (counted in `tally`).
  Status primitive(std::size_t mi, std::size_t pi, const Reader& r, LoadedAsset& a, Tally& tally) {
    const tinygltf::Mesh& mesh = model.meshes[mi];
    const tinygltf::Primitive& prim = mesh.primitives[pi];
    const std::string name = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
    const int mode = prim.mode == -1 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
      if (!tally.pointsOrLines++) tally.firstPointsOrLines = name + " has mode " + std::to_string(mode) + " (" + modeName(mode) + ")";
      return Status::ok();
    }
    if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN)
      return schema(name + " has mode " + std::to_string(mode) + ", which is not a glTF primitive mode (0..6)");
    const auto attr = [&](const std::string& s) {
      auto it = prim.attributes.find(s);
      return it == prim.attributes.end() ? -2 : it->second;
    };
    if (prim.extensions.count("KHR_draco_mesh_compression")) {
      // Not required (that was refused before): the accessors may carry uncompressed data.
      for (const auto& [semantic, acc] : prim.attributes)
        if (acc >= 0 && std::size_t(acc) < model.accessors.size() && model.accessors[std::size_t(acc)].bufferView < 0)
          return badInput(file, BadInput::kUnsupported,
                          name + " is Draco-compressed (KHR_draco_mesh_compression) and " + semantic + " has no uncompressed data");
    }
    const int pos = attr("POSITION"), nor = attr("NORMAL"), tan = attr("TANGENT");
    if (pos == -2) return schema(name + " has no POSITION attribute");
    auto mat = material(prim.material, a);
    if (!mat.isOk()) return mat.status();
    const std::string uvName = "TEXCOORD_" + std::to_string(mat->texCoord);
    const int uv = attr(uvName);
    LoadedPart part;
    part.name = (mesh.name.empty() ? "mesh " + std::to_string(mi) : mesh.name) +
                (mesh.primitives.size() > 1 ? "#" + std::to_string(pi) : "");
    part.material = mat->index;
    auto p = r.attribute<3>(pos, "POSITION", Attr::kPosition);
    if (!p.isOk()) return p.status();
    const std::size_t n = p->size();
    const auto sameCount = [&](std::size_t got, const std::string& what) -> Status {
      if (got == n) return Status::ok();
      return schema(name + ": " + what + " has " + std::to_string(got) + " elements, POSITION " + std::to_string(n));
    };
    part.mesh.positions = std::move(p.value());
    if (uv != -2) {
      auto t = r.attribute<2>(uv, uvName, Attr::kTexcoord);
      if (!t.isOk()) return t.status();
      if (Status st = sameCount(t->size(), uvName); !st) return st;
      part.mesh.texcoords = std::move(t.value());
      for (glm::vec2& c : part.mesh.texcoords) {
        glm::dvec2 d(c);
        if (mat->transform) d = mat->transform->apply(d);
        c = glm::vec2(float(d.x), float(1.0 - d.y));  // glTF v runs down the image, gsbump's up
      }
    } else {
      part.hasTexcoords = false;
      part.mesh.texcoords.assign(n, glm::vec2(0.0f));
      if (!tally.noTexcoords++) tally.firstNoTexcoords = name + " has no " + uvName;
    }
    bool flat = false;
    if (nor != -2) {
      auto nn = r.attribute<3>(nor, "NORMAL", Attr::kNormal);
      if (!nn.isOk()) return nn.status();
      if (Status st = sameCount(nn->size(), "NORMAL"); !st) return st;
      part.mesh.normals = std::move(nn.value());
    } else {
      part.mesh.normals.assign(n, glm::vec3(0, 0, 1));
      flat = true;
    }
    if (tan != -2) {
      auto tt = r.attribute<4>(tan, "TANGENT", Attr::kTangent);
      if (!tt.isOk()) return tt.status();
      if (Status st = sameCount(tt->size(), "TANGENT"); !st) return st;
      for (std::size_t v = 0; v < tt->size(); ++v) {
        float& w = tt.value()[v].w;
        if (std::abs(std::abs(w) - 1.0f) <= 1e-4f) w = w < 0 ? -1.0f : 1.0f;  // writers round; w is a sign
      }
      part.tangents = std::move(tt.value());
    }
    if (Status st = gltf_motion::readDeformer(r, prim, name, n, part.deformer); !st) return st;
    if (!part.deformer.targets.empty()) {
      if (!mesh.weights.empty() && mesh.weights.size() != part.deformer.targets.size())
        return schema(name + " has " + std::to_string(part.deformer.targets.size()) + " morph targets, its mesh " +
                      std::to_string(mesh.weights.size()) + " weights");
      part.morphWeights.assign(part.deformer.targets.size(), 0.0f);
      for (std::size_t k = 0; k < mesh.weights.size(); ++k) {
        if (!std::isfinite(mesh.weights[k]))
          return badInput(file, BadInput::kNonFinite, name + ": mesh weight " + std::to_string(k) + " is NaN or Inf");
        part.morphWeights[k] = float(mesh.weights[k]);
      }
      for (std::size_t k = 0; k < prim.targets.size(); ++k)
        for (const auto& [semantic, acc] : prim.targets[k])
          if (semantic != "POSITION" && semantic != "NORMAL" && semantic != "TANGENT" && !tally.otherTargets++)
            tally.firstOtherTarget = name + " morph target " + std::to_string(k) + " moves " + semantic.substr(0, 40);
    }
    std::vector<std::uint32_t> order;
    if (prim.indices >= 0) {
      auto ix = r.indices(prim.indices);
      if (!ix.isOk()) return ix.status();
      order = std::move(ix.value());
    } else {
      order.resize(n);
      for (std::size_t i = 0; i < n; ++i) order[i] = std::uint32_t(i);
    }
    if (mode == TINYGLTF_MODE_TRIANGLES && order.size() % 3)
      return badInput(file, BadInput::kNotTriangles, name + " has " + std::to_string(order.size()) + " indices, not a multiple of 3");
    if (mode != TINYGLTF_MODE_TRIANGLES && order.size() > 2 && 3 * std::uint64_t(order.size() - 2) > kMaxIndices)
      return badInput(file, BadInput::kAbsurdCount,
                      name + " (" + modeName(mode) + ") has " + std::to_string(order.size()) + " vertices: over " +
                          std::to_string(kMaxIndices / 3) + " triangles");
    for (std::size_t i = 0; i < order.size(); ++i)
      if (order[i] >= n)
        return badInput(file, BadInput::kIndexRange,
                        name + ": index " + std::to_string(i) + " is " + std::to_string(order[i]) + " but there are " + std::to_string(n) +
                            " vertices");
    part.mesh.indices = triangleList(mode, std::move(order));
    if (part.mesh.indices.empty()) {
      ++tally.noTriangles;
      return Status::ok();
    }
    if (flat) unweldFlat(part);
    else repairNormals(part);
    if (!part.repairedNormals.empty()) {
      const std::size_t k = part.repairedNormals.size();
      a.warnings.push_back(file + ": part " + std::to_string(a.parts.size()) + " '" + part.name + "': " + std::to_string(k) +
                           (k == 1 ? " zero-length or non-finite normal" : " zero-length or non-finite normals") +
                           " replaced by face normals");
    }
    a.parts.push_back(std::move(part));
    return Status::ok();
  }

  Result<LoadedAsset> run(const std::string& format) {
    LoadedAsset a;
    a.file = file;
    a.format = format;
    for (const std::string& ext : model.extensionsRequired)
      if (!implementedExtension(ext))
        return badInput(file, BadInput::kUnsupported, "requires extension " + ext + ", which gsbump does not implement");
    Reader r{file, model};
    r.quantized = std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_mesh_quantization") !=
                  model.extensionsUsed.end();

    std::string sceneWhat;
    bool noNodes = false;
    auto placed = placements(sceneWhat, noNodes);
    if (!placed.isOk()) return placed.status();
    std::vector<char> drawn(model.meshes.size(), noNodes ? 1 : 0);
    for (const Placement& p : placed.value()) drawn[std::size_t(p.mesh)] = 1;

    // One set of parts per mesh, however many nodes draw it; meshes in file order.
    std::vector<std::vector<int>> partsOf(model.meshes.size());
    Tally tally;
    std::size_t unused = 0;  // not drawn by the scene, as in any viewer; named only when nothing is drawn
    for (std::size_t mi = 0; mi < model.meshes.size(); ++mi) {
      if (!drawn[mi]) {
        ++unused;
        continue;
      }
      for (std::size_t pi = 0; pi < model.meshes[mi].primitives.size(); ++pi) {
        const std::size_t before = a.parts.size();
        if (Status st = primitive(mi, pi, r, a, tally); !st) return st;
        if (a.parts.size() > before) partsOf[mi].push_back(int(before));
      }
    }
    if (a.parts.empty()) {
      if (tally.pointsOrLines && !tally.noTriangles)
        return badInput(file, BadInput::kNotTriangles,
                        "nothing but points and lines to draw: " + tally.firstPointsOrLines +
                            "; only TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (modes 4, 5, 6) are drawn");
      if (tally.noTriangles)
        return badInput(file, BadInput::kEmpty,
                        "no triangles: every triangle primitive has fewer than 3 vertices or only degenerate strip triangles");
      if (noNodes) return badInput(file, BadInput::kEmpty, "no mesh primitives");
      return badInput(file, BadInput::kEmpty,
                      sceneWhat + " draws no mesh" +
                          (unused ? " (" + std::to_string(unused) + (unused == 1 ? " mesh is" : " meshes are") + " used by no node of it)"
                                  : ""));
    }

    if (noNodes) {
      for (std::size_t i = 0; i < a.parts.size(); ++i) a.instances.push_back({int(i), glm::dmat4(1.0), "", -1});
    } else {
      for (const Placement& p : placed.value())
        for (int part : partsOf[std::size_t(p.mesh)]) {
          if (a.instances.size() >= kMaxInstances)
            return badInput(file, BadInput::kAbsurdCount, "the scene places parts more than " + std::to_string(kMaxInstances) + " times");
          a.instances.push_back({part, p.world, nodeName(p.node), p.node});
        }
    }

    // One line each; the kind in parentheses is the error --strict makes of it.
    const auto plural = [](int k, const char* one, const char* many) { return std::to_string(k) + " " + (k == 1 ? one : many); };
    if (tally.pointsOrLines)
      a.warnings.push_back(file + ": skipped " + plural(tally.pointsOrLines, "primitive that is", "primitives that are") +
                           " points or lines (not-triangles: " + tally.firstPointsOrLines + "); only triangles are drawn");
    if (tally.noTriangles)
      a.warnings.push_back(file + ": skipped " + plural(tally.noTriangles, "triangle primitive", "triangle primitives") +
                           " with no triangle (empty: fewer than 3 vertices, or only degenerate strip triangles)");
    if (tally.noTexcoords)
      a.warnings.push_back(file + ": " + plural(tally.noTexcoords, "primitive lacks", "primitives lack") +
                           " the texture coordinates its material maps with (no-texcoords: " + tally.firstNoTexcoords +
                           "); drawn without bump mapping");
    if (tally.otherTargets)
      a.warnings.push_back(file + ": " + plural(tally.otherTargets, "morph target attribute is", "morph target attributes are") +
                           " not applied (unsupported: " + tally.firstOtherTarget + "); only POSITION, NORMAL and TANGENT deltas are");
    // What moves a mesh: the node tree, skins and animations (io/pose.h poses them).
    if (Status st = gltf_motion::readNodesSkinsAnimations(r, a); !st) return st;
    if (Status st = gltf_motion::checkSkins(file, a); !st) return st;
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
  // glTF's JSON is UTF-8 (glTF 2.0 sec. 3.2): a name in another encoding must not reach
  // an output as raw bytes, and guessing would be wrong for JSON that claims to be UTF-8.
  {
    // A GLB's JSON chunk follows its 20-byte header (checkGlbContainer has checked its length).
    const std::string_view json = binary ? std::string_view(bytes).substr(20, le32(bytes, 12)) : std::string_view(bytes);
    if (const auto bad = firstInvalidUtf8(json)) {
      const std::size_t at = std::size_t(json.data() - bytes.data()) + *bad;
      char b[96];
      std::snprintf(b, sizeof b, "the JSON is not UTF-8 (byte %zu: 0x%02x); glTF requires UTF-8", at,
                    unsigned(static_cast<unsigned char>(bytes[at])));
      return badInput(file, BadInput::kEncoding, b);
    }
  }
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
    const bool json = err.find("JSON") != std::string::npos || err.find("json") != std::string::npos ||
                      err.find("parse error") != std::string::npos;
    return badInput(file, json ? BadInput::kParse : BadInput::kSchema,
                    "tinygltf: " + (err.empty() ? std::string("rejected the file") : err));
  }
  if (model.asset.version.empty() || model.asset.version.compare(0, 2, "2.") != 0)
    return badInput(file, BadInput::kSchema, "asset.version is '" + model.asset.version.substr(0, 20) + "', not 2.x");
  Loader l(file, model, ic, fsc, baseDir);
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
