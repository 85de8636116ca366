#include "io/obj_loader.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/height_map.h"
#include "io/errors.h"
#include "io/file_bytes.h"
#include "io/image_decode.h"

namespace gsb::io {
namespace {

// The `mtllib` files an OBJ names (whitespace-separated, as tinyobjloader splits them).
std::vector<std::string> mtllibsOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line.compare(i, 6, "mtllib") != 0 || i + 6 >= line.size() ||
        (line[i + 6] != ' ' && line[i + 6] != '\t'))
      continue;
    std::istringstream words(line.substr(i + 6));
    std::string w;
    while (words >> w) out.push_back(w);
  }
  return out;
}

bool isGrey(const ImageRGBA8& img) {
  for (std::size_t i = 0; i + 3 < img.data.size(); i += 4)
    if (img.data[i] != img.data[i + 1] || img.data[i] != img.data[i + 2]) return false;
  return true;
}

struct Key {
  int v, vt, vn;
  bool operator==(const Key& o) const { return v == o.v && vt == o.vt && vn == o.vn; }
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    const std::uint64_t h = (std::uint64_t(std::uint32_t(k.v)) * 1000003u + std::uint32_t(k.vt)) * 1000003u + std::uint32_t(k.vn);  // wraps: unsigned
    return std::hash<std::uint64_t>()(h);
  }
};

Status loadMaterials(const std::string& file, const std::vector<tinyobj::material_t>& mats, const std::string& baseDir,
                     bool loadTextures, LoadedAsset& a) {
  for (std::size_t i = 0; i < mats.size(); ++i) {
    const tinyobj::material_t& m = mats[i];
    LoadedMaterial lm;
    lm.name = m.name;
    lm.baseColorFactor = glm::vec4(m.diffuse[0], m.diffuse[1], m.diffuse[2], 1.0f);
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(lm.baseColorFactor[c]) || lm.baseColorFactor[c] < 0)
        return badInput(file, BadInput::kNonFinite, "material '" + m.name + "': Kd is not a finite colour >= 0");
    if (loadTextures) {
      const std::string what = "material '" + m.name + "' texture";
      if (!m.diffuse_texname.empty()) {
        auto t = loadImageFile(file, what, resolve(baseDir, m.diffuse_texname));
        if (!t.isOk()) return t.status();
        lm.baseColor = std::move(t.value());
      }
      const std::string& normalName = !m.normal_texname.empty() ? m.normal_texname : m.bump_texname;
      if (!normalName.empty()) {
        auto t = loadImageFile(file, what, resolve(baseDir, normalName));
        if (!t.isOk()) return t.status();
        if (m.normal_texname.empty() && isGrey(*t->image)) {
          // A height map: gsbump's own height-to-normal conversion, -bm texels of relief.
          const float bm = m.bump_texopt.bump_multiplier;
          if (!std::isfinite(bm) || bm < 0 || bm > 1e6f)
            return badInput(file, BadInput::kNonFinite, "material '" + m.name + "': bump -bm is not a finite number in 0..1e6");
          ImageF h(t->image->width, t->image->height, 1);
          for (int y = 0; y < h.height; ++y)
            for (int x = 0; x < h.width; ++x) h.at(x, y, 0) = float(t->image->at(x, y).r) / 255.0f;
          t->image = std::make_shared<const ImageRGBA8>(encodeNormalMap(heightToNormal(h, 4.0f * bm)));
        }
        lm.normalMap = std::move(t.value());
      }
    }
    a.materials.push_back(std::move(lm));
  }
  return Status::ok();
}

}  // namespace

Result<LoadedAsset> parseObj(const std::string& file, const std::string& objText, const std::string& mtlText,
                             const std::string& baseDir, bool loadTextures) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // gsbump triangulates after validating (see the header)
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  bool ok = false;
  try {
    ok = reader.ParseFromString(objText, mtlText, config);
  } catch (const std::exception& e) {
    return badInput(file, BadInput::kParse, std::string("tinyobjloader: ") + e.what());
  }
  if (!ok) {
    std::string e = reader.Error();
    while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
    return badInput(file, BadInput::kParse, e.empty() ? "tinyobjloader rejected the file" : e);
  }
  const tinyobj::attrib_t& at = reader.GetAttrib();
  if (at.vertices.size() % 3 || at.texcoords.size() % 2 || at.normals.size() % 3)
    return makeError(ErrorCode::kInternal, file + ": tinyobjloader returned ragged attribute arrays");
  const std::size_t nv = at.vertices.size() / 3, nt = at.texcoords.size() / 2, nn = at.normals.size() / 3;

  LoadedAsset a;
  a.file = file;
  a.format = "obj";
  if (Status st = loadMaterials(file, reader.GetMaterials(), baseDir, loadTextures, a); !st) return st;

  std::map<int, std::size_t> partOf;  // material id -> part
  std::vector<std::unordered_map<Key, std::uint32_t, KeyHash>> welded;
  std::vector<bool> partHasNormals;
  bool anyNormalMissing = false;
  std::size_t faceNo = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    if (!shape.lines.indices.empty())
      return badInput(file, BadInput::kNotTriangles, "shape '" + shape.name + "' has line elements (l); only faces are drawn");
    if (!shape.points.indices.empty())
      return badInput(file, BadInput::kNotTriangles, "shape '" + shape.name + "' has point elements (p); only faces are drawn");
    const tinyobj::mesh_t& m = shape.mesh;
    if (m.material_ids.size() != m.num_face_vertices.size())
      return makeError(ErrorCode::kInternal, file + ": tinyobjloader returned ragged face arrays");
    std::size_t sum = 0;
    for (unsigned char k : m.num_face_vertices) sum += k;
    if (sum != m.indices.size())
      return badInput(file, BadInput::kAbsurdCount, "shape '" + shape.name + "' has a face with more than 255 corners");
    std::size_t base = 0;
    for (std::size_t f = 0; f < m.num_face_vertices.size(); ++f, ++faceNo) {
      const std::size_t k = m.num_face_vertices[f];
      const std::string face = "face " + std::to_string(faceNo + 1);
      for (std::size_t c = 0; c < k; ++c) {
        const tinyobj::index_t& ix = m.indices[base + c];
        if (ix.vertex_index < 0 || std::size_t(ix.vertex_index) >= nv)
          return badInput(file, BadInput::kIndexRange, face + ": vertex index " + std::to_string(static_cast<long long>(ix.vertex_index) + 1) +
                                                           " but there are " + std::to_string(nv) + " vertices");
        if (ix.texcoord_index < 0)
          return badInput(file, BadInput::kNoTexcoords, face + " has a corner without a texture coordinate (v/vt); "
                                                        "the gs and Lengyel paths build frames from texcoords");
        if (std::size_t(ix.texcoord_index) >= nt)
          return badInput(file, BadInput::kIndexRange, face + ": texcoord index " + std::to_string(static_cast<long long>(ix.texcoord_index) + 1) +
                                                           " but there are " + std::to_string(nt) + " texcoords");
        if (ix.normal_index >= 0 && std::size_t(ix.normal_index) >= nn)
          return badInput(file, BadInput::kIndexRange, face + ": normal index " + std::to_string(static_cast<long long>(ix.normal_index) + 1) +
                                                           " but there are " + std::to_string(nn) + " normals");
      }
      if (k < 3) {
        base += k;
        continue;  // tinyobjloader already drops these; nothing to draw
      }
      const int matId = m.material_ids[f];
      if (matId >= int(a.materials.size()) || matId < -1)
        return badInput(file, BadInput::kBadReference, face + " uses material " + std::to_string(matId) + " that does not exist");
      auto [it, inserted] = partOf.try_emplace(matId, a.parts.size());
      if (inserted) {
        LoadedPart p;
        p.material = matId;
        p.name = matId >= 0 ? a.materials[std::size_t(matId)].name : "default";
        a.parts.push_back(std::move(p));
        welded.emplace_back();
        partHasNormals.push_back(true);
      }
      const std::size_t pi = it->second;
      LoadedPart& part = a.parts[pi];
      std::uint32_t corner[256];
      for (std::size_t c = 0; c < k; ++c) {
        const tinyobj::index_t& ix = m.indices[base + c];
        const Key key{ix.vertex_index, ix.texcoord_index, ix.normal_index};
        auto [w, fresh] = welded[pi].try_emplace(key, std::uint32_t(part.mesh.positions.size()));
        if (fresh) {
          if (part.mesh.positions.size() >= kMaxVertices)
            return badInput(file, BadInput::kAbsurdCount, "more than " + std::to_string(kMaxVertices) + " vertices in one part");
          const std::size_t v = std::size_t(ix.vertex_index), t = std::size_t(ix.texcoord_index);
          part.mesh.positions.emplace_back(at.vertices[3 * v], at.vertices[3 * v + 1], at.vertices[3 * v + 2]);
          part.mesh.texcoords.emplace_back(at.texcoords[2 * t], at.texcoords[2 * t + 1]);
          if (ix.normal_index >= 0) {
            const std::size_t n = std::size_t(ix.normal_index);
            part.mesh.normals.emplace_back(at.normals[3 * n], at.normals[3 * n + 1], at.normals[3 * n + 2]);
          } else {
            part.mesh.normals.emplace_back(0.0f);
            partHasNormals[pi] = false;
            anyNormalMissing = true;
          }
        }
        corner[c] = w->second;
      }
      if (part.mesh.indices.size() + 3 * (k - 2) > kMaxIndices)
        return badInput(file, BadInput::kAbsurdCount, "more than " + std::to_string(kMaxIndices / 3) + " triangles in one part");
      for (std::size_t c = 1; c + 1 < k; ++c) part.mesh.indices.insert(part.mesh.indices.end(), {corner[0], corner[c], corner[c + 1]});
      base += k;
    }
  }
  (void)anyNormalMissing;
  for (std::size_t pi = 0; pi < a.parts.size(); ++pi)
    if (!partHasNormals[pi]) {
      a.parts[pi].mesh.normals = computeSmoothNormals(a.parts[pi].mesh);
      a.parts[pi].normals = NormalSource::kComputedSmooth;
    }
  if (a.parts.empty()) {
    if (nv > 0 && nt == 0) return badInput(file, BadInput::kNoTexcoords, "no texture coordinates (vt); the gs and Lengyel paths build frames from texcoords");
    return badInput(file, BadInput::kEmpty, "no faces");
  }
  if (Status st = validateAsset(a); !st) return st;
  return a;
}

Result<LoadedAsset> loadObj(const std::string& path) {
  Result<std::string> text = readFileBytes(path, "", path);
  if (!text.isOk()) return text.status();
  const std::string dir = directoryOf(path);
  std::string mtl;
  for (const std::string& lib : mtllibsOf(text.value())) {
    Result<std::string> m = readFileBytes(path, "mtllib", resolve(dir, lib));
    if (!m.isOk()) return m.status();
    mtl += m.value();
    mtl += '\n';
  }
  return parseObj(path, text.value(), mtl, dir, true);
}

}  // namespace gsb::io
