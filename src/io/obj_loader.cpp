#include <gsbump/io/obj_loader.h>

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>

#include <gsbump/core/height_map.h>
#include <gsbump/io/errors.h>
#include <gsbump/io/image_decode.h>
#include <gsbump/io/text_encoding.h>
#include "io/file_bytes.h"

namespace gsb::io {
namespace {
namespace fs = std::filesystem;

// One MTL file's text and the directory its texture paths are relative to.
struct MtlText {
  std::string text;
  std::string dir;
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string trimmed(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && isBlank(s[b])) ++b;
  while (e > b && isBlank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// A path as Windows exporters write it, made portable: surrounding blanks and one pair
// of double quotes removed, backslashes as directory separators.
std::string portablePath(const std::string& name) {
  std::string s = trimmed(name);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trimmed(s.substr(1, s.size() - 2));
  std::replace(s.begin(), s.end(), '\\', '/');
  return s;
}

bool isFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// The UTF-8 byte-order mark, which tinyobjloader would read as part of the first word.
void dropUtf8Bom(std::string& text) {
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
}

// UTF-16 and UTF-32 (with a byte-order mark, or ASCII text with NUL bytes between the
// characters) and other NUL bytes in the first 4 KiB are refused; any other bytes are
// passed on (invalid UTF-8 in a comment or a name does not matter to the parser).
Status checkEncoding(const std::string& file, const std::string& what, const std::string& text) {
  const auto byte = [&](std::size_t i) { return i < text.size() ? int(std::uint8_t(text[i])) : -1; };
  const auto refuse = [&](const std::string& why) {
    return badInput(file, BadInput::kEncoding, what + " " + why + "; save it as UTF-8 or ASCII");
  };
  if (byte(0) == 0xFF && byte(1) == 0xFE && byte(2) == 0 && byte(3) == 0) return refuse("is UTF-32 (little-endian BOM)");
  if (byte(0) == 0 && byte(1) == 0 && byte(2) == 0xFE && byte(3) == 0xFF) return refuse("is UTF-32 (big-endian BOM)");
  if (byte(0) == 0xFF && byte(1) == 0xFE) return refuse("is UTF-16 (little-endian BOM)");
  if (byte(0) == 0xFE && byte(1) == 0xFF) return refuse("is UTF-16 (big-endian BOM)");
  const std::size_t n = std::min<std::size_t>(text.size(), 4096);
  std::size_t nul[4] = {0, 0, 0, 0}, first = n;
  for (std::size_t i = 0; i < n; ++i)
    if (text[i] == '\0') {
      ++nul[i % 4];
      first = std::min(first, i);
    }
  if (first == n) return Status::ok();
  const std::size_t quads = n / 4 ? n / 4 : 1, pairs = n / 2 ? n / 2 : 1;
  const auto most = [](std::size_t k, std::size_t of) { return 2 * k > of; };  // over half
  const auto few = [](std::size_t k, std::size_t of) { return 8 * k < of; };   // under an eighth
  if (most(nul[1], quads) && most(nul[2], quads) && most(nul[3], quads) && few(nul[0], quads))
    return refuse("is UTF-32 (little-endian, no BOM: three NUL bytes after each character)");
  if (most(nul[0], quads) && most(nul[1], quads) && most(nul[2], quads) && few(nul[3], quads))
    return refuse("is UTF-32 (big-endian, no BOM: three NUL bytes before each character)");
  const std::size_t even = nul[0] + nul[2], odd = nul[1] + nul[3];
  if (most(odd, pairs) && few(even, pairs)) return refuse("is UTF-16 (little-endian, no BOM: a NUL byte after each character)");
  if (most(even, pairs) && few(odd, pairs)) return refuse("is UTF-16 (big-endian, no BOM: a NUL byte before each character)");
  return refuse("holds NUL bytes (the first at byte " + std::to_string(first) + "), so it is not a text file");
}

// The statements of an OBJ or MTL text, as tinyobjloader reads them: lines end at LF,
// CR or CR LF; trailing blanks removed, leading blanks skipped, comments and empty
// lines left out. Views into `text` (no copy of a file that may be large).
template <class F>
void forEachStatement(const std::string& text, F&& f) {
  const std::string_view all(text);
  for (std::size_t at = 0; at < all.size();) {
    std::size_t end = all.find_first_of("\r\n", at);
    if (end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(at, end - at);
    at = end + (all.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    const std::size_t last = line.find_last_not_of(" \t");
    line = line.substr(0, last == std::string_view::npos ? 0 : last + 1);
    const std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string_view::npos || line[i] == '#') continue;
    f(line.substr(i));
  }
}

// `s` is `keyword` followed by a blank; returns what follows that blank.
bool statement(std::string_view s, std::string_view keyword, std::string* rest = nullptr) {
  const std::size_t k = keyword.size();
  if (s.substr(0, k) != keyword || s.size() <= k || (s[k] != ' ' && s[k] != '\t')) return false;
  if (rest) *rest = std::string(s.substr(k + 1));
  return true;
}

// The MTL files an OBJ names, as paths relative to the OBJ. One `mtllib` may name
// several files (separated by blanks; `\ ` is a blank inside a name, as tinyobjloader
// reads it); a name in double quotes, or a whole line that names an existing file, is
// one name with its blanks; backslashes are directory separators.
std::vector<std::string> mtllibsOf(const std::string& text, const std::string& dir) {
  std::vector<std::string> out;
  forEachStatement(text, [&](std::string_view s) {
    std::string rest;
    if (!statement(s, "mtllib", &rest)) return;
    rest = trimmed(rest);
    if (rest.empty()) return;
    if (rest.find('"') == std::string::npos && isFile(resolve(dir, portablePath(rest)))) {
      out.push_back(portablePath(rest));
      return;
    }
    std::string word;
    bool quoted = false, any = false;
    const auto flush = [&] {
      if (any) out.push_back(portablePath(word));
      word.clear();
      any = false;
    };
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const char c = rest[i];
      if (c == '"') {
        quoted = !quoted;
        any = true;
      } else if (!quoted && c == '\\' && i + 1 < rest.size() && (rest[i + 1] == ' ' || rest[i + 1] == '\t')) {
        word += rest[++i];
        any = true;
      } else if (!quoted && (c == ' ' || c == '\t')) {
        flush();
      } else {
        word += c;
        any = true;
      }
    }
    flush();
  });
  return out;
}

// The material names an MTL text defines, in order, read as tinyobjloader reads them
// (everything after `newmtl `).
std::vector<std::string> newmtlNamesOf(const std::string& text) {
  std::vector<std::string> out;
  forEachStatement(text, [&](std::string_view s) {
    std::string rest;
    if (statement(s, "newmtl", &rest)) out.push_back(rest);
  });
  return out;
}

// The directory each of tinyobjloader's materials came from. tinyobjloader reads the
// MTL texts as one stream: it adds a material at each `newmtl` when the one before has
// a name, and the last one at the end; extra (unnamed) materials after those come from
// further `mtllib` lines reading the exhausted stream. If the names do not line up,
// the first MTL that defines a material's name wins (as in tinyobjloader's name map).
std::vector<std::string> materialDirs(const std::vector<tinyobj::material_t>& mats, const std::vector<MtlText>& mtls,
                                      const std::string& baseDir) {
  std::vector<std::pair<std::string, std::string>> expected;  // (name, dir) in tinyobjloader's order
  std::map<std::string, std::string> dirOfName;
  std::pair<std::string, std::string> cur{"", baseDir};
  for (const MtlText& m : mtls)
    for (const std::string& name : newmtlNamesOf(m.text)) {
      if (!cur.first.empty()) expected.push_back(cur);
      cur = {name, m.dir};
      dirOfName.try_emplace(name, m.dir);
    }
  expected.push_back(cur);
  std::vector<std::string> dirs;
  for (std::size_t i = 0; i < mats.size(); ++i) {
    if (i < expected.size() && expected[i].first == mats[i].name) dirs.push_back(expected[i].second);
    else if (auto it = dirOfName.find(mats[i].name); it != dirOfName.end()) dirs.push_back(it->second);
    else dirs.push_back(baseDir);
  }
  return dirs;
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
    const std::uint64_t h = (std::uint64_t(std::uint32_t(k.v)) * 1000003u + std::uint32_t(k.vt)) * 1000003u +
                            std::uint32_t(k.vn);  // wraps: unsigned
    return std::hash<std::uint64_t>()(h);
  }
};

// One texture of a material. A file that does not exist (also tried by its file name
// alone in the MTL's directory, for the absolute Windows paths exporters write) or
// does not decode is a warning and no texture; a texture over the size limit or a file
// that cannot be read stays an error (`fatal`).
std::optional<LoadedTexture> loadTexture(const std::string& file, const std::string& material, const char* keyword, const std::string& name,
                                         const std::string& dir, const char* without, std::vector<std::string>& warnings, Status& fatal) {
  const std::string rel = portablePath(name);
  if (rel.empty()) return std::nullopt;
  std::string path = resolve(dir, rel);
  if (!isFile(path) && rel.find('/') != std::string::npos) {
    const std::string alone = resolve(dir, fs::path(rel).filename().string());
    if (isFile(alone)) path = alone;
  }
  const std::string what = "material '" + material + "' " + keyword;
  Result<LoadedTexture> t = loadImageFile(file, what, path);
  if (t.isOk()) return std::move(t.value());
  const Status& st = t.status();
  const std::string kindAndDetail = st.message.substr(std::min(st.message.size(), file.size() + 2));  // "KIND: DETAIL"
  const std::size_t colon = kindAndDetail.find(": ");
  const std::string kind = kindAndDetail.substr(0, colon);
  std::string detail = colon == std::string::npos ? std::string() : kindAndDetail.substr(colon + 2);
  if (isBadInput(st, file, BadInput::kMissingFile) || isBadInput(st, file, BadInput::kNotRegularFile)) {
    warnings.push_back(file + ": " + detail + "; " + without);
  } else if (isBadInput(st, file, BadInput::kBadMagic) || isBadInput(st, file, BadInput::kTruncated) ||
             isBadInput(st, file, BadInput::kImageDecode) || isBadInput(st, file, BadInput::kImageEmpty)) {
    const std::string self = what + " '" + path + "'";
    if (detail.rfind(self, 0) == 0) detail.erase(0, self.size());
    detail.erase(0, std::min(detail.size(), detail.find_first_not_of(" :")));
    warnings.push_back(file + ": " + self + " does not decode (" + kind + ": " + detail + "); " + without);
  } else {
    fatal = st;
  }
  return std::nullopt;
}

Status loadMaterials(const std::string& file, const std::vector<tinyobj::material_t>& mats, const std::vector<std::string>& dirs,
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
      Status fatal;
      lm.baseColor = loadTexture(file, m.name, "map_Kd", m.diffuse_texname, dirs[i], "no base colour texture", a.warnings, fatal);
      if (!fatal) return fatal;
      const bool norm = !m.normal_texname.empty();
      auto t = loadTexture(file, m.name, norm ? "norm" : "bump", norm ? m.normal_texname : m.bump_texname, dirs[i], "default normal map",
                           a.warnings, fatal);
      if (!fatal) return fatal;
      if (t && !norm && isGrey(*t->image)) {
        // A height map: gsbump's own height-to-normal conversion, -bm texels of relief.
        const float bm = m.bump_texopt.bump_multiplier;
        if (!std::isfinite(bm) || bm < 0 || bm > 1e6f)
          return badInput(file, BadInput::kNonFinite, "material '" + m.name + "': bump -bm is not a finite number in 0..1e6");
        ImageF h(t->image->width, t->image->height, 1);
        for (int y = 0; y < h.height; ++y)
          for (int x = 0; x < h.width; ++x) h.at(x, y, 0) = float(t->image->at(x, y).r) / 255.0f;
        t->image = std::make_shared<const ImageRGBA8>(encodeNormalMap(heightToNormal(h, 4.0f * bm)));
      }
      lm.normalMap = std::move(t);
    }
    a.materials.push_back(std::move(lm));
  }
  return Status::ok();
}

// `l` and `p` statements: gsbump draws faces only.
std::pair<std::size_t, std::size_t> linesAndPoints(const std::string& text) {
  std::size_t lines = 0, points = 0;
  forEachStatement(text, [&](std::string_view s) {
    if (statement(s, "l")) ++lines;
    else if (statement(s, "p")) ++points;
  });
  return {lines, points};
}

std::string plural(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

// The texts are checked for their encoding and without a UTF-8 BOM.
Result<LoadedAsset> parseChecked(const std::string& file, const std::string& objText, const std::vector<MtlText>& mtls,
                                 const std::string& baseDir, bool loadTextures, std::vector<std::string> warnings) {
  std::string mtlText;
  for (const MtlText& m : mtls) mtlText += m.text + "\n";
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
  a.warnings = std::move(warnings);
  const std::vector<tinyobj::material_t>& mats = reader.GetMaterials();
  if (Status st = loadMaterials(file, mats, materialDirs(mats, mtls, baseDir), loadTextures, a); !st) return st;

  // One part per (material, texcoords on every corner or not), in first-use order.
  std::map<std::pair<int, bool>, std::size_t> partOf;
  std::vector<std::unordered_map<Key, std::uint32_t, KeyHash>> welded;
  std::vector<bool> partHasNormals;
  std::size_t faceNo = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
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
      bool textured = true;
      for (std::size_t c = 0; c < k; ++c) {
        const tinyobj::index_t& ix = m.indices[base + c];
        if (ix.vertex_index < 0 || std::size_t(ix.vertex_index) >= nv)
          return badInput(file, BadInput::kIndexRange,
                          face + ": vertex index " + std::to_string(static_cast<long long>(ix.vertex_index) + 1) + " but there are " +
                              std::to_string(nv) + " vertices");
        if (ix.texcoord_index < 0) textured = false;
        else if (std::size_t(ix.texcoord_index) >= nt)
          return badInput(file, BadInput::kIndexRange,
                          face + ": texcoord index " + std::to_string(static_cast<long long>(ix.texcoord_index) + 1) + " but there are " +
                              std::to_string(nt) + " texcoords");
        if (ix.normal_index >= 0 && std::size_t(ix.normal_index) >= nn)
          return badInput(file, BadInput::kIndexRange,
                          face + ": normal index " + std::to_string(static_cast<long long>(ix.normal_index) + 1) + " but there are " +
                              std::to_string(nn) + " normals");
      }
      if (k < 3) {
        base += k;
        continue;  // tinyobjloader already drops these; nothing to draw
      }
      const int matId = m.material_ids[f];
      if (matId >= int(a.materials.size()) || matId < -1)
        return badInput(file, BadInput::kBadReference, face + " uses material " + std::to_string(matId) + " that does not exist");
      auto [it, inserted] = partOf.try_emplace({matId, textured}, a.parts.size());
      if (inserted) {
        LoadedPart p;
        p.material = matId;
        p.name = matId >= 0 ? a.materials[std::size_t(matId)].name : "default";
        if (!textured) p.name += " (no texcoords)";
        p.hasTexcoords = textured;
        a.parts.push_back(std::move(p));
        welded.emplace_back();
        partHasNormals.push_back(true);
      }
      const std::size_t pi = it->second;
      LoadedPart& part = a.parts[pi];
      std::uint32_t corner[256];
      for (std::size_t c = 0; c < k; ++c) {
        const tinyobj::index_t& ix = m.indices[base + c];
        // A corner of an untextured face keeps no texcoord index: its vertex is (v, vn).
        const Key key{ix.vertex_index, textured ? ix.texcoord_index : -1, ix.normal_index};
        auto [w, fresh] = welded[pi].try_emplace(key, std::uint32_t(part.mesh.positions.size()));
        if (fresh) {
          if (part.mesh.positions.size() >= kMaxVertices)
            return badInput(file, BadInput::kAbsurdCount, "more than " + std::to_string(kMaxVertices) + " vertices in one part");
          const std::size_t v = std::size_t(ix.vertex_index);
          part.mesh.positions.emplace_back(at.vertices[3 * v], at.vertices[3 * v + 1], at.vertices[3 * v + 2]);
          if (textured) {
            const std::size_t t = std::size_t(ix.texcoord_index);
            part.mesh.texcoords.emplace_back(at.texcoords[2 * t], at.texcoords[2 * t + 1]);
          } else {
            part.mesh.texcoords.emplace_back(0.0f);
          }
          if (ix.normal_index >= 0) {
            const std::size_t n = std::size_t(ix.normal_index);
            part.mesh.normals.emplace_back(at.normals[3 * n], at.normals[3 * n + 1], at.normals[3 * n + 2]);
          } else {
            part.mesh.normals.emplace_back(0.0f);
            partHasNormals[pi] = false;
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
  const auto [lines, points] = linesAndPoints(objText);
  if (a.parts.empty()) {
    if (lines + points > 0)
      return badInput(file, BadInput::kNotTriangles,
                      "no faces, only " + std::to_string(lines) + " line and " + std::to_string(points) +
                          " point elements (l, p); only faces are drawn");
    return badInput(file, BadInput::kEmpty, "no faces");
  }
  if (lines + points > 0)
    a.warnings.push_back(file + ": skipped " + std::to_string(lines) + " line and " + std::to_string(points) +
                         " point elements; only faces are drawn");
  // Names that are not UTF-8 (a tool that saved Latin-1): read as Latin-1, said once.
  bool latin1 = false;
  for (LoadedPart& p : a.parts) p.name = utf8Name(p.name, latin1);
  for (LoadedMaterial& m : a.materials) m.name = utf8Name(m.name, latin1);
  if (latin1) a.warnings.push_back(file + ": names that are not UTF-8 read as Latin-1");
  for (std::size_t pi = 0; pi < a.parts.size(); ++pi) {
    LoadedPart& p = a.parts[pi];
    if (!partHasNormals[pi]) {
      p.mesh.normals = computeSmoothNormals(p.mesh);
      p.normals = NormalSource::kComputedSmooth;
      continue;
    }
    repairNormals(p);
    if (!p.repairedNormals.empty())
      a.warnings.push_back(file + ": part " + std::to_string(pi) + " '" + p.name + "': " +
                           plural(p.repairedNormals.size(), "zero-length or non-finite normal", "zero-length or non-finite normals") +
                           " replaced by face normals");
  }
  if (Status st = validateAsset(a); !st) return st;
  return a;
}

}  // namespace

Result<LoadedAsset> parseObj(const std::string& file, const std::string& objText, const std::string& mtlText, const std::string& baseDir,
                             bool loadTextures) {
  if (Status st = checkEncoding(file, "the file", objText); !st) return st;
  if (Status st = checkEncoding(file, "the MTL text", mtlText); !st) return st;
  std::string obj = objText, mtl = mtlText;
  dropUtf8Bom(obj);
  dropUtf8Bom(mtl);
  std::vector<MtlText> mtls;
  if (!mtl.empty()) mtls.push_back({std::move(mtl), baseDir});
  return parseChecked(file, obj, mtls, baseDir, loadTextures, {});
}

Result<LoadedAsset> loadObj(const std::string& path) {
  Result<std::string> text = readFileBytes(path, "", path);
  if (!text.isOk()) return text.status();
  if (Status st = checkEncoding(path, "the file", text.value()); !st) return st;
  dropUtf8Bom(text.value());
  const std::string dir = directoryOf(path);
  std::vector<MtlText> mtls;
  std::vector<std::string> warnings;
  std::set<std::string> seen;
  for (const std::string& lib : mtllibsOf(text.value(), dir)) {
    const std::string mtlPath = resolve(dir, lib);
    if (!seen.insert(mtlPath).second) continue;
    Result<std::string> m = readFileBytes(path, "mtllib", mtlPath);
    if (!m.isOk()) {
      const Status& st = m.status();
      if (!isBadInput(st, path, BadInput::kMissingFile) && !isBadInput(st, path, BadInput::kNotRegularFile)) return st;
      const std::string detail = st.message.substr(path.size() + 2);  // "KIND: mtllib '...' does not exist"
      warnings.push_back(path + ": " + detail.substr(detail.find(": ") + 2) + "; default material");
      continue;
    }
    if (Status st = checkEncoding(path, "mtllib '" + mtlPath + "'", m.value()); !st) return st;
    dropUtf8Bom(m.value());
    mtls.push_back({std::move(m.value()), directoryOf(mtlPath)});
  }
  return parseChecked(path, text.value(), mtls, dir, true, std::move(warnings));
}

}  // namespace gsb::io
