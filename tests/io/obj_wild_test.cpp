// OBJ files as found in the wild: backslash and quoted MTL paths, missing MTLs and
// textures (warnings, default material), lines and points among the faces, faces with
// and without texcoords, zero and non-finite normals (repaired), UTF-16/32 text
// (encoding) and the UTF-8 BOM; --strict turning the first warning into the error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <gsbump/io/errors.h>
#include <gsbump/io/obj_loader.h>
#include "fixtures.h"
#include "scene/mesh_scene.h"
#include "temp_dir.h"

namespace gsb::io {
namespace {
namespace fs = std::filesystem;
using namespace gsb::fixtures;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string lines(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += "\n  " + s;
  return out;
}

std::string kindOf(const Status& st, const std::string& file) {
  if (st.message.rfind(file + ": ", 0) != 0) return "";
  const std::string rest = st.message.substr(file.size() + 2);
  return rest.substr(0, rest.find(": "));
}

const LoadedMaterial* material(const LoadedAsset& a, const std::string& name) {
  for (const LoadedMaterial& m : a.materials)
    if (m.name == name) return &m;
  return nullptr;
}

// mirroredObj()'s vertices, its first two faces with material `a`, the last two with `b`.
std::string twoMaterialObj(const std::string& header, const std::string& a, const std::string& b) {
  return header +
         "v -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 0\nv 1 1 0\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 1 0\nvt 0 0\nvt 0 1\nvt 1 1\nvn 0 0 1\n"
         "usemtl " +
         a +
         "\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
         "usemtl " +
         b + "\nf 2/5/1 5/6/1 6/7/1\nf 2/5/1 6/7/1 3/8/1\n";
}

TEST(ObjWild, BackslashQuotedAndBlankTexturePathsRelativeToTheMtl) {
  TempDir t("gsbump-wild-");
  // The MTL lives in a subdirectory; its textures are relative to it, not to the OBJ.
  t.file("mtl/textures/a b.png", png(3, 2, 200, 10, 10));
  t.file("mtl/n.png", png(4, 4, 128, 128, 255));
  t.file("mtl/c.png", png(5, 1, 1, 2, 3));
  t.file("mtl/h.png", png(2, 2, 90, 90, 90));
  t.file("mtl/m.mtl",
         "newmtl wall\r\nKd 1 1 1\r\nmap_Kd \"textures\\a b.png\"\r\nnorm .\\n.png\r\n"
         "newmtl gone\nmap_Kd textures\\a b.png  \nnorm textures\\gone.png\n"
         "newmtl abs\nmap_Kd C:\\Users\\me\\Desktop\\c.png\nmap_Bump -bm 0.5 textures\\..\\h.png\n");
  const std::string obj = t.file("m.obj", twoMaterialObj("mtllib mtl\\m.mtl\n", "wall", "gone"));
  auto a = loadObj(obj);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->warnings.size(), 1u) << lines(a->warnings);
  const std::string& w = a->warnings[0];
  EXPECT_EQ(w.rfind(obj + ": ", 0), 0u) << w;
  EXPECT_TRUE(contains(w, "material 'gone'")) << w;
  EXPECT_TRUE(contains(w, "gone.png")) << w;
  EXPECT_TRUE(contains(w, "does not exist")) << w;
  EXPECT_TRUE(contains(w, "default normal map")) << w;

  const LoadedMaterial* wall = material(a.value(), "wall");
  const LoadedMaterial* gone = material(a.value(), "gone");
  const LoadedMaterial* abs = material(a.value(), "abs");
  ASSERT_TRUE(wall && gone && abs);
  ASSERT_TRUE(wall->baseColor);
  EXPECT_EQ(wall->baseColor->image->width, 3);
  EXPECT_EQ(wall->baseColor->image->height, 2);
  EXPECT_EQ(wall->baseColor->image->at(0, 0), glm::u8vec4(200, 10, 10, 255));
  ASSERT_TRUE(wall->normalMap);
  EXPECT_EQ(wall->normalMap->image->width, 4);
  // The material whose normal map is missing keeps its base colour and gets the default normal map.
  EXPECT_FALSE(gone->normalMap);
  ASSERT_TRUE(gone->baseColor);
  EXPECT_EQ(gone->baseColor->image->width, 3);
  // An absolute Windows path: found by its file name in the MTL's directory.
  ASSERT_TRUE(abs->baseColor);
  EXPECT_EQ(abs->baseColor->image->width, 5);
  // map_Bump with -bm through "textures\..\": a grey image, so a height map.
  ASSERT_TRUE(abs->normalMap);
  EXPECT_EQ(abs->normalMap->image->width, 2);

  EXPECT_EQ(a->triangleCount(), 4u);
  ASSERT_EQ(a->parts.size(), 2u);
  EXPECT_EQ(a->materials[std::size_t(a->parts[1].material)].name, "gone");
  EXPECT_TRUE(a->instances.empty());

  // The scene draws it (the missing map is replaced by the default one).
  SceneOptions o;
  o.meshFile = obj;
  auto ms = buildSceneOrMesh("", o);
  ASSERT_TRUE(ms.isOk()) << ms.status().message;
  EXPECT_EQ(ms->warnings, a->warnings);
  o.strict = true;
  auto strict = buildSceneOrMesh("", o);
  ASSERT_FALSE(strict.isOk());
  EXPECT_EQ(strict.status().exitCode(), 2);
  EXPECT_EQ(kindOf(strict.status(), obj), "missing-file") << strict.status().message;
  EXPECT_TRUE(contains(strict.status().message, "gone.png")) << strict.status().message;
}

TEST(ObjWild, TextureThatDoesNotDecodeIsAWarning) {
  TempDir t("gsbump-wild-");
  t.file("bad.png", "BM not a png at all");
  t.file("cut.png", png(8, 8, 1, 2, 3).substr(0, 20));
  t.file("m.mtl", "newmtl a\nnorm bad.png\nmap_Kd cut.png\n");
  const std::string obj = t.file("m.obj", "mtllib m.mtl\nusemtl a\n" + mirroredObj());
  auto a = loadObj(obj);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->warnings.size(), 2u) << lines(a->warnings);
  EXPECT_TRUE(contains(a->warnings[0], "map_Kd")) << a->warnings[0];
  EXPECT_TRUE(contains(a->warnings[0], "cut.png' does not decode (truncated: ")) << a->warnings[0];
  EXPECT_TRUE(contains(a->warnings[0], "no base colour texture")) << a->warnings[0];
  EXPECT_TRUE(contains(a->warnings[1], "bad.png' does not decode (bad-magic: ")) << a->warnings[1];
  EXPECT_FALSE(a->materials[0].normalMap);
  EXPECT_FALSE(a->materials[0].baseColor);
  const Status st = warningAsError(obj, a->warnings[1]);
  EXPECT_EQ(kindOf(st, obj), "bad-magic") << st.message;
  EXPECT_EQ(st.exitCode(), 2);
}

TEST(ObjWild, TextureOverTheSizeLimitStaysAnError) {
  TempDir t("gsbump-wild-");
  t.file("big.png", pngHeaderOnly(20000, 20000));
  t.file("m.mtl", "newmtl a\nnorm big.png\n");
  const std::string obj = t.file("m.obj", "mtllib m.mtl\nusemtl a\n" + mirroredObj());
  auto a = loadObj(obj);
  ASSERT_FALSE(a.isOk());
  EXPECT_EQ(kindOf(a.status(), obj), "image-too-large") << a.status().message;
}

TEST(ObjWild, MissingMtllibIsAWarningAndTheDefaultMaterial) {
  TempDir t("gsbump-wild-");
  const std::string obj = t.file("m.obj", "mtllib gone.mtl\nusemtl a\n" + mirroredObj());
  auto a = loadObj(obj);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->warnings.size(), 1u) << lines(a->warnings);
  EXPECT_EQ(a->warnings[0], obj + ": mtllib '" + (t.dir / "gone.mtl").string() + "' does not exist; default material");
  ASSERT_EQ(a->parts.size(), 1u);
  EXPECT_EQ(a->parts[0].material, -1);
  EXPECT_EQ(a->triangleCount(), 4u);

  SceneOptions o;
  o.meshFile = obj;
  o.strict = true;
  auto strict = buildSceneOrMesh("", o);
  ASSERT_FALSE(strict.isOk());
  EXPECT_EQ(strict.status().exitCode(), 2);
  EXPECT_EQ(strict.status().message,
            obj + ": missing-file: mtllib '" + (t.dir / "gone.mtl").string() + "' does not exist; default material");
}

TEST(ObjWild, MtllibWithBlanksQuotesAndBackslashes) {
  TempDir t("gsbump-wild-");
  t.file("my lib.mtl", "newmtl a\nKd 0.5 0.5 0.5\n");
  t.file("sub/b.mtl", "newmtl b\nKd 0.25 0.25 0.25\n");
  t.file("q r.mtl", "newmtl c\nKd 1 0 0\n");
  // A whole line naming an existing file with a blank; a backslash path and a quoted name.
  auto a = loadObj(t.file("m.obj", "mtllib my lib.mtl\nmtllib sub\\b.mtl \"q r.mtl\"\n" + twoMaterialObj("", "a", "b")));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_TRUE(a->warnings.empty()) << lines(a->warnings);
  ASSERT_TRUE(material(a.value(), "a") && material(a.value(), "b") && material(a.value(), "c"));
  EXPECT_EQ(material(a.value(), "b")->baseColorFactor, glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  ASSERT_EQ(a->parts.size(), 2u);
  EXPECT_EQ(a->materials[std::size_t(a->parts[0].material)].name, "a");
  EXPECT_EQ(a->materials[std::size_t(a->parts[1].material)].name, "b");
}

TEST(ObjWild, LinesAndPointsAreSkippedWithOneWarning) {
  TempDir t("gsbump-wild-");
  const std::string obj = t.file("m.obj", mirroredObj() + "l 1 2\nl 2 3 4\np 1\n  l\t5 6\np 2 3\n");
  auto a = loadObj(obj);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->warnings.size(), 1u) << lines(a->warnings);
  EXPECT_EQ(a->warnings[0], obj + ": skipped 3 line and 2 point elements; only faces are drawn");
  EXPECT_EQ(a->triangleCount(), 4u);
  EXPECT_EQ(kindOf(warningAsError(obj, a->warnings[0]), obj), "not-triangles");

  auto only = loadObj(t.file("l.obj", "v 0 0 0\nv 1 0 0\nl 1 2\np 1\n"));
  ASSERT_FALSE(only.isOk());
  EXPECT_EQ(kindOf(only.status(), (t.dir / "l.obj").string()), "not-triangles") << only.status().message;
  auto none = loadObj(t.file("e.obj", "v 0 0 0\nv 1 0 0\n"));
  ASSERT_FALSE(none.isOk());
  EXPECT_EQ(kindOf(none.status(), (t.dir / "e.obj").string()), "empty") << none.status().message;
}

TEST(ObjWild, FacesWithoutTexcoordsGoToTheirOwnPart) {
  TempDir t("gsbump-wild-");
  const std::string obj = t.file("m.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                 "usemtl a\n"
                                 "f 1/1 2/2 3/3\n"
                                 "f 2 5 6 3\n"  // a quad without texcoords: 2 triangles
                                 "f 1/1 3/3 4/4\n"
                                 "f 1/1 4 3/3\n");  // one corner without: the whole face is untextured
  auto a = loadObj(obj);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_TRUE(a->warnings.empty());
  ASSERT_EQ(a->parts.size(), 2u);
  const LoadedPart& uv = a->parts[0];
  const LoadedPart& plain = a->parts[1];
  EXPECT_EQ(uv.name, "default");
  EXPECT_TRUE(uv.hasTexcoords);
  EXPECT_EQ(uv.mesh.triangleCount(), 2u);
  EXPECT_EQ(uv.mesh.texcoords[1], glm::vec2(1, 0));
  EXPECT_EQ(plain.name, "default (no texcoords)");
  EXPECT_FALSE(plain.hasTexcoords);
  EXPECT_EQ(plain.mesh.triangleCount(), 3u);
  EXPECT_EQ(plain.material, uv.material);
  for (const glm::vec2& tc : plain.mesh.texcoords) EXPECT_EQ(tc, glm::vec2(0));
  EXPECT_EQ(a->triangleCount(), 5u);
}

TEST(ObjWild, NoTexcoordsAtAllLoads) {
  TempDir t("gsbump-wild-");
  auto a = loadObj(t.file("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n"));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->parts.size(), 1u);
  EXPECT_FALSE(a->parts[0].hasTexcoords);
  EXPECT_EQ(a->parts[0].name, "default (no texcoords)");
  EXPECT_EQ(a->parts[0].mesh.triangleCount(), 2u);
  EXPECT_EQ(a->parts[0].normals, NormalSource::kComputedSmooth);
  for (const glm::vec2& tc : a->parts[0].mesh.texcoords) EXPECT_EQ(tc, glm::vec2(0));
  EXPECT_TRUE(a->warnings.empty());
}

void expectUnitAndFinite(const Mesh& m) {
  for (const glm::vec3& n : m.normals) {
    EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  }
}

TEST(ObjWild, ZeroAndNonFiniteNormalsAreRepaired) {
  TempDir t("gsbump-wild-");
  // A flat quad: vn 1 zero, vn 2 "nan" (not a number tinyobjloader reads: zero), vn 3
  // not unit length (normalised, not flagged), vn 4 infinite.
  const std::string obj = t.file("m.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                 "vn 0 0 0\nvn nan nan nan\nvn 0 0 2\nvn 0 1e999 0\n"
                                 "f 1/1/1 2/2/2 3/3/3\nf 1/1/1 3/3/3 4/4/4\n");
  auto a = loadObj(obj);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->parts.size(), 1u);
  const LoadedPart& p = a->parts[0];
  EXPECT_EQ(p.normals, NormalSource::kFile);
  EXPECT_EQ(p.repairedNormals, (std::vector<std::uint32_t>{0, 1, 3}));
  for (const glm::vec3& n : p.mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
  expectUnitAndFinite(p.mesh);
  ASSERT_EQ(a->warnings.size(), 1u) << lines(a->warnings);
  EXPECT_EQ(a->warnings[0], obj + ": part 0 'default': 3 zero-length or non-finite normals replaced by face normals");
  EXPECT_EQ(kindOf(warningAsError(obj, a->warnings[0]), obj), "non-finite");
  EXPECT_TRUE(validateAsset(a.value()).isOk());
}

TEST(ObjWild, RepairedNormalIsTheAreaWeightedSumAcrossASeam) {
  // Two faces at an angle share position 2 (and 3), but with different texcoords: the
  // OBJ welds per (v, vt, vn), so position 2 is two vertices. Both get the normalised
  // sum of both faces' unnormalised normals: (0,0,1) + (-1,0,1).
  auto a = parseObj("s.obj",
                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0 1\n"
                    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0.5 0\nvt 2 0\nvt 0.5 1\n"
                    "vn 0 0 0\n"
                    "f 1/1/1 2/2/1 3/3/1\nf 2/4/1 4/5/1 3/6/1\n",
                    "", "");
  ASSERT_TRUE(a.isOk()) << a.status().message;
  const LoadedPart& p = a->parts[0];
  ASSERT_EQ(p.mesh.positions.size(), 6u);
  EXPECT_EQ(p.repairedNormals.size(), 6u);
  const glm::vec3 shared = glm::normalize(glm::vec3(-1, 0, 2));
  for (std::size_t v = 0; v < p.mesh.positions.size(); ++v) {
    const glm::vec3 pos = p.mesh.positions[v];
    const glm::vec3 want = pos == glm::vec3(0, 0, 0)   ? glm::vec3(0, 0, 1)
                           : pos == glm::vec3(2, 0, 1) ? glm::normalize(glm::vec3(-1, 0, 1))
                                                       : shared;
    EXPECT_NEAR(glm::distance(p.mesh.normals[v], want), 0.0f, 1e-6f) << "vertex " << v;
  }
  expectUnitAndFinite(p.mesh);
}

TEST(ObjWild, RepairNormalsFallbacks) {
  LoadedPart part;
  Mesh& m = part.mesh;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Triangle 0 and its mirror image (reversed winding) around the same positions: the
  // sum vanishes, so the first face normal wins; triangle 2 has zero area: +Z.
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {5, 5, 5}, {5, 5, 5}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals = {{nan, 0, 0}, {0, 0, 3}, {0, 0, 0}, {0, 0, 0}, {nan, nan, nan}, {0, 1, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
  m.texcoords.assign(m.positions.size(), glm::vec2(0));
  m.indices = {0, 1, 2, 3, 4, 5, 6, 8, 7};
  repairNormals(part);
  EXPECT_EQ(part.repairedNormals, (std::vector<std::uint32_t>{0, 2, 3, 4}));
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));  // first face: +Z (its mirror is -Z)
  EXPECT_EQ(m.normals[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.normals[1], glm::vec3(0, 0, 1));  // normalised, not flagged
  EXPECT_EQ(m.normals[3], glm::vec3(0, 0, 1));  // degenerate faces only: +Z
  EXPECT_EQ(m.normals[4], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.normals[5], glm::vec3(0, 1, 0));
  expectUnitAndFinite(m);
}

TEST(ObjWild, CrOnlyAndCrLfLineEndings) {
  TempDir t("gsbump-wild-");
  t.file("m.mtl", "newmtl a\r\nKd 0.5 0.5 0.5\r\n");
  std::string obj = "mtllib m.mtl\nusemtl a\n" + mirroredObj() + "l 1 2\n";
  std::replace(obj.begin(), obj.end(), '\n', '\r');  // classic Mac OS line endings
  const std::string path = t.file("m.obj", obj);
  auto a = loadObj(path);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->warnings.size(), 1u) << lines(a->warnings);
  EXPECT_EQ(a->warnings[0], path + ": skipped 1 line and 0 point elements; only faces are drawn");
  ASSERT_EQ(a->parts.size(), 1u);
  ASSERT_GE(a->parts[0].material, 0);
  EXPECT_EQ(a->materials[std::size_t(a->parts[0].material)].baseColorFactor, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(a->triangleCount(), 4u);
}

std::string wide(const std::string& ascii, bool littleEndian, bool bom, int width = 2) {
  std::string out;
  const auto put = [&](std::uint32_t c) {
    for (int i = 0; i < width; ++i) {
      const int shift = 8 * (littleEndian ? i : width - 1 - i);
      out += char((c >> shift) & 0xFF);
    }
  };
  if (bom) put(0xFEFF);
  for (char c : ascii) put(std::uint8_t(c));
  return out;
}

TEST(ObjWild, Utf16And32AreEncodingErrors) {
  TempDir t("gsbump-wild-");
  struct Case {
    const char* name;
    bool le, bom;
    int width;
    const char* needle;
  };
  for (const Case& c :
       {Case{"le-bom", true, true, 2, "UTF-16 (little-endian BOM)"}, Case{"be-bom", false, true, 2, "UTF-16 (big-endian BOM)"},
        Case{"le", true, false, 2, "UTF-16 (little-endian, no BOM"}, Case{"be", false, false, 2, "UTF-16 (big-endian, no BOM"},
        Case{"32le-bom", true, true, 4, "UTF-32 (little-endian BOM)"}, Case{"32be", false, false, 4, "UTF-32 (big-endian, no BOM"}}) {
    const std::string obj = t.file(std::string(c.name) + ".obj", wide(mirroredObj(), c.le, c.bom, c.width));
    auto a = loadObj(obj);
    ASSERT_FALSE(a.isOk()) << c.name;
    EXPECT_EQ(kindOf(a.status(), obj), "encoding") << a.status().message;
    EXPECT_TRUE(contains(a.status().message, std::string("the file is ") + c.needle)) << a.status().message;
    EXPECT_TRUE(contains(a.status().message, "save it as UTF-8 or ASCII")) << a.status().message;
    EXPECT_EQ(a.status().exitCode(), 2);
  }
  // An MTL in UTF-16 is named.
  t.file("w.mtl", wide("newmtl a\nKd 1 1 1\n", true, true));
  const std::string obj = t.file("m.obj", "mtllib w.mtl\nusemtl a\n" + mirroredObj());
  auto a = loadObj(obj);
  ASSERT_FALSE(a.isOk());
  EXPECT_EQ(kindOf(a.status(), obj), "encoding") << a.status().message;
  EXPECT_TRUE(contains(a.status().message, "w.mtl' is UTF-16 (little-endian BOM)")) << a.status().message;
  // NUL bytes in an otherwise ASCII file.
  const std::string nul = t.file("nul.obj", std::string("v 0 0 0\n\0\0\0\0v 1 0 0\n", 20) + mirroredObj());
  auto b = loadObj(nul);
  ASSERT_FALSE(b.isOk());
  EXPECT_EQ(kindOf(b.status(), nul), "encoding") << b.status().message;
  EXPECT_TRUE(contains(b.status().message, "NUL bytes (the first at byte 8)")) << b.status().message;
}

TEST(ObjWild, Utf8BomAndStrayBytesAreAccepted) {
  TempDir t("gsbump-wild-");
  t.file("n.png", png(2, 2, 128, 128, 255));
  t.file("m.mtl", "\xEF\xBB\xBFnewmtl a\nnorm n.png\n");
  // The BOM before `mtllib` would hide the statement if it were not skipped; Latin-1
  // bytes in a comment and a group name are not UTF-8 and do not matter.
  auto a = loadObj(t.file("m.obj", "\xEF\xBB\xBFmtllib m.mtl\n# caf\xE9\ng gr\xFC\xDF\nusemtl a\n" + mirroredObj()));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_TRUE(a->warnings.empty());
  ASSERT_EQ(a->parts.size(), 1u);
  EXPECT_EQ(a->triangleCount(), 4u);
  ASSERT_GE(a->parts[0].material, 0);
  EXPECT_EQ(a->materials[std::size_t(a->parts[0].material)].name, "a");
  EXPECT_TRUE(a->materials[std::size_t(a->parts[0].material)].normalMap);
  // A BOM before the first vertex: still 6 positions read (4 used by the first part's faces).
  auto b = parseObj("b.obj", "\xEF\xBB\xBF" + mirroredObj(), "", "");
  ASSERT_TRUE(b.isOk()) << b.status().message;
  EXPECT_EQ(b->parts[0].mesh.positions[0], glm::vec3(-1, -1, 0));
}

}  // namespace
}  // namespace gsb::io
