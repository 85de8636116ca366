// The bad-input catalogue (io/errors.h): every kind a loader raises has at least one
// file here that provokes it, and the message is one line "FILE: KIND: ..." with an
// exit-2 code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <set>

#include <gsbump/io/errors.h>
#include <gsbump/io/image_decode.h>
#include "fixtures.h"
#include "gltf_fixtures.h"
#include "scene/mesh_scene.h"

namespace gsb::io {
namespace {
namespace fs = std::filesystem;
using namespace gsb::fixtures;

struct Case {
  const char* name;
  BadInput kind;
  const char* needle;                                    // a further substring of the message
  std::function<std::string(const fs::path& dir)> make;  // returns the path to load
};

std::string put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  writeFile(dir / name, bytes);
  return (dir / name).string();
}

std::string gltfWith(const fs::path& dir, const std::string& from, const std::string& to) {
  return put(dir, "bad.gltf", replaceOnce(quadJson("data"), from, to));
}

std::string floatBits(float f) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &f, 4);
  return s;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"missing_mesh", BadInput::kMissingFile, "does not exist", [](const fs::path& d) { return (d / "nope.gltf").string(); }},
      {"missing_bin", BadInput::kMissingFile, "q.bin", [](const fs::path& d) { return put(d, "q.gltf", quadJson("q.bin")); }},
      {"missing_texture", BadInput::kMissingFile, "n.png", [](const fs::path& d) { return put(d, "q.gltf", quadJson("data", true)); }},
      {"mesh_is_directory", BadInput::kNotRegularFile, "is a directory",
       [](const fs::path& d) {
         fs::create_directories(d / "dir.obj");
         return (d / "dir.obj").string();
       }},
      {"texture_is_directory", BadInput::kNotRegularFile, "is a directory",
       [](const fs::path& d) {
         fs::create_directories(d / "n.png");
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"over_1GiB", BadInput::kUnreadable, "the limit is",
       [](const fs::path& d) {
         put(d, "huge.obj", "");
         fs::resize_file(d / "huge.obj", (std::uintmax_t(1) << 30) + 1);  // sparse: no disk used
         return (d / "huge.obj").string();
       }},
      {"unknown_extension", BadInput::kUnknownFormat, ".stl", [](const fs::path& d) { return put(d, "m.stl", "solid x\n"); }},
      {"glb_wrong_magic", BadInput::kBadMagic, "glTF",
       [](const fs::path& d) {
         std::string g = quadGlb();
         g[3] = 'X';
         return put(d, "q.glb", g);
       }},
      {"glb_version_1", BadInput::kBadMagic, "version 1",
       [](const fs::path& d) {
         std::string g = quadGlb();
         g[4] = 1;
         return put(d, "q.glb", g);
       }},
      {"texture_not_png_or_jpeg", BadInput::kBadMagic, "neither PNG nor JPEG",
       [](const fs::path& d) {
         put(d, "n.png", "BM this is a bitmap");
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"glb_truncated", BadInput::kTruncated, "declares", [](const fs::path& d) { return put(d, "q.glb", quadGlb().substr(0, 100)); }},
      {"glb_header_only", BadInput::kTruncated, "12 bytes", [](const fs::path& d) { return put(d, "q.glb", "glTF\2\0\0"); }},
      {"glb_bin_chunk_past_end", BadInput::kTruncated, "BIN chunk",
       [](const fs::path& d) {
         std::string g = quadGlb();
         const std::size_t binAt = 20 + std::size_t(std::uint8_t(g[12])) + 256 * std::size_t(std::uint8_t(g[13]));
         g[binAt] = char(std::uint8_t(g[binAt]) + 8);  // the chunk claims 8 more bytes than there are
         return put(d, "q.glb", g);
       }},
      {"empty_gltf", BadInput::kTruncated, "empty", [](const fs::path& d) { return put(d, "q.gltf", ""); }},
      {"png_cut_in_header", BadInput::kTruncated, "IHDR",
       [](const fs::path& d) {
         put(d, "n.png", png(2, 2, 1, 2, 3).substr(0, 20));
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"json_syntax", BadInput::kParse, "tinygltf",
       [](const fs::path& d) { return put(d, "q.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {"); }},
      {"obj_bad_face", BadInput::kParse, "", [](const fs::path& d) { return put(d, "m.obj", "v 0 0 0\nvt 0 0\nf 0/0 0/0 0/0\n"); }},
      {"schema_position_is_vec2", BadInput::kSchema, "expected VEC3",
       [](const fs::path& d) {
         return gltfWith(d, "{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\"",
                         "{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC2\"");
       }},
      {"schema_no_position", BadInput::kSchema, "no POSITION", [](const fs::path& d) { return gltfWith(d, "\"POSITION\":0,", ""); }},
      {"schema_version_1", BadInput::kSchema, "asset.version",
       [](const fs::path& d) { return gltfWith(d, "\"version\":\"2.0\"", "\"version\":\"1.0\""); }},
      {"schema_counts_differ", BadInput::kSchema, "TEXCOORD_0 has 3",
       [](const fs::path& d) {
         return gltfWith(d, "{\"bufferView\":2,\"componentType\":5126,\"count\":4", "{\"bufferView\":2,\"componentType\":5126,\"count\":3");
       }},
      {"schema_byte_stride", BadInput::kSchema, "byteStride",
       [](const fs::path& d) {
         return gltfWith(d, "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48}",
                         "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48,\"byteStride\":6}");
       }},
      {"accessor_past_view", BadInput::kAccessorRange, "reads past the end of buffer view 0 (needs 48 bytes, has 24)",
       [](const fs::path& d) {
         return gltfWith(d, "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48}", "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":24}");
       }},
      {"accessor_offset_past_view", BadInput::kAccessorRange, "accessor 4 (indices)",
       [](const fs::path& d) {
         return gltfWith(d, "{\"bufferView\":4,\"componentType\":5123,\"count\":6,",
                         "{\"bufferView\":4,\"byteOffset\":4,\"componentType\":5123,\"count\":6,");
       }},
      {"view_past_buffer", BadInput::kBufferViewRange, "which has 204",
       [](const fs::path& d) {
         return gltfWith(d, "{\"buffer\":0,\"byteOffset\":192,\"byteLength\":12}", "{\"buffer\":0,\"byteOffset\":200,\"byteLength\":12}");
       }},
      {"accessor_does_not_exist", BadInput::kBadReference, "accessor 9",
       [](const fs::path& d) { return gltfWith(d, "\"TANGENT\":3", "\"TANGENT\":9"); }},
      {"view_does_not_exist", BadInput::kBadReference, "buffer view 7",
       [](const fs::path& d) { return gltfWith(d, "{\"bufferView\":3,", "{\"bufferView\":7,"); }},
      {"material_does_not_exist", BadInput::kBadReference, "material 3",
       [](const fs::path& d) { return gltfWith(d, "\"mode\":4", "\"mode\":4,\"material\":3"); }},
      {"gltf_index_past_vertices", BadInput::kIndexRange, "index 5 is 4",
       [](const fs::path& d) {
         std::string b = quadBuffer();
         b[192 + 10] = 4;  // the last index: 3 -> 4, one past the four vertices
         return put(d, "q.gltf", replaceOnce(quadJson("data"), io::base64(quadBuffer()), io::base64(b)));
       }},
      {"obj_index_past_vertices", BadInput::kIndexRange, "vertex index 9",
       [](const fs::path& d) { return put(d, "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 9/1\n"); }},
      {"obj_texcoord_past_end", BadInput::kIndexRange, "texcoord index 5",
       [](const fs::path& d) { return put(d, "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/5\n"); }},
      {"gltf_lines", BadInput::kNotTriangles, "LINES", [](const fs::path& d) { return gltfWith(d, "\"mode\":4", "\"mode\":1"); }},
      {"gltf_points_only", BadInput::kNotTriangles, "POINTS", [](const fs::path& d) { return gltfWith(d, "\"mode\":4", "\"mode\":0"); }},
      {"gltf_index_count_not_3n", BadInput::kNotTriangles, "not a multiple of 3",
       [](const fs::path& d) { return gltfWith(d, "\"componentType\":5123,\"count\":6", "\"componentType\":5123,\"count\":5"); }},
      {"obj_lines_only", BadInput::kNotTriangles, "1 line and 1 point elements",
       [](const fs::path& d) { return put(d, "m.obj", "v 0 0 0\nv 1 0 0\nvt 0 0\nl 1 2\np 1\n"); }},
      {"gltf_nan_position", BadInput::kNonFinite, "vertex 1 position",
       [](const fs::path& d) {
         std::string b = quadBuffer();
         b.replace(12, 4, floatBits(NAN));
         return put(d, "q.gltf", replaceOnce(quadJson("data"), io::base64(quadBuffer()), io::base64(b)));
       }},
      {"gltf_inf_texcoord", BadInput::kNonFinite, "texcoord",
       [](const fs::path& d) {
         std::string b = quadBuffer();
         b.replace(96 + 8, 4, floatBits(INFINITY));
         return put(d, "q.gltf", replaceOnce(quadJson("data"), io::base64(quadBuffer()), io::base64(b)));
       }},
      {"obj_inf_position", BadInput::kNonFinite, "position",
       [](const fs::path& d) { return put(d, "m.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n"); }},
      {"gltf_huge_count", BadInput::kAbsurdCount, "claims 1000000",
       [](const fs::path& d) {
         return gltfWith(d, "{\"bufferView\":1,\"componentType\":5126,\"count\":4",
                         "{\"bufferView\":1,\"componentType\":5126,\"count\":1000000");
       }},
      {"gltf_count_over_limit", BadInput::kAbsurdCount, "the limit is",
       [](const fs::path& d) { return gltfWith(d, "\"componentType\":5123,\"count\":6", "\"componentType\":5123,\"count\":4000000000"); }},
      {"tangent_w_half", BadInput::kBadTangent, "w is 0.5",
       [](const fs::path& d) {
         std::string b = quadBuffer();
         b.replace(128 + 12, 4, floatBits(0.5f));
         return put(d, "q.gltf", replaceOnce(quadJson("data"), io::base64(quadBuffer()), io::base64(b)));
       }},
      {"joint_past_the_skin", BadInput::kJointRange, "uses joint 5, but the skin has 2",
       [](const fs::path& d) {
         GltfBuilder g;
         const std::string m = skinnedQuadMembers(g, {0, 0, 0, 0, 0, 0, 0, 0, 5, 0, 0, 0, 1, 0, 0, 0});
         return put(d, "s.gltf", g.json(m));
       }},
      {"weight_negative", BadInput::kBadWeight, "vertex 1 weight 0 is -0.5",
       [](const fs::path& d) {
         GltfBuilder g;
         const std::string m = skinnedQuadMembers(g, {}, {1, 0, 0, 0, -0.5f, 1.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
         return put(d, "s.gltf", g.json(m));
       }},
      {"keyframes_not_increasing", BadInput::kBadKeyframes, "input is not increasing at key 2",
       [](const fs::path& d) {
         GltfBuilder g;
         const std::string anim = tipRotation(g, {0, 0.5f, 0.5f}, {0, 45, 90});
         return put(d, "s.gltf", g.json(skinnedQuadMembers(g, {}, {}, anim)));
       }},
      {"gltf_sparse_indices", BadInput::kUnsupported, "accessor 4 (indices) is sparse",
       [](const fs::path& d) {
         return gltfWith(d, "\"type\":\"SCALAR\"}",
                         "\"type\":\"SCALAR\",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":4,\"componentType\":5123},"
                         "\"values\":{\"bufferView\":4}}}");
       }},
      {"gltf_sparse_index_past_the_end", BadInput::kIndexRange, "sparse index 0 is 9 but there are 4 elements",
       [](const fs::path& d) {
         // TANGENT with one element replaced: its sparse index (from the index buffer view, 0 0 0 ...) made 9.
         GltfBuilder g;
         const int ix = g.add(std::vector<std::uint16_t>{9, 0}, 5123, "SCALAR");
         const std::string prim = quadPrimitive(g, true, false);
         std::string j = g.json("\"meshes\":[{\"primitives\":[" + prim + "]}]");
         j = replaceOnce(j, "\"count\":4,\"type\":\"VEC3\"}",
                         "\"count\":4,\"type\":\"VEC3\",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(ix) +
                             ",\"componentType\":5123},\"values\":{\"bufferView\":1}}}");
         return put(d, "s.gltf", j);
       }},
      {"gltf_required_extension", BadInput::kUnsupported, "KHR_draco_mesh_compression",
       [](const fs::path& d) {
         return gltfWith(
             d, "\"asset\":",
             "\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],\"extensionsRequired\":[\"KHR_draco_mesh_compression\"],\"asset\":");
       }},
      {"png_garbage", BadInput::kImageDecode, "cannot be decoded",
       [](const fs::path& d) {
         std::string p = png(8, 8, 1, 2, 3);
         for (std::size_t i = 40; i < p.size(); ++i) p[i] = char(i * 7);
         put(d, "n.png", p);
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"jpeg_garbage", BadInput::kImageDecode, "image/jpeg",
       [](const fs::path& d) {
         put(d, "n.png", std::string("\xff\xd8\xff\xe0") + " not really a jpeg");
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"png_0x0", BadInput::kImageEmpty, "0x0",
       [](const fs::path& d) {
         put(d, "n.png", pngHeaderOnly(0, 0));
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"png_too_large", BadInput::kImageTooLarge, "20000x20000",
       [](const fs::path& d) {
         put(d, "n.png", pngHeaderOnly(20000, 20000));
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"png_16385_wide", BadInput::kImageTooLarge, "16385x1",
       [](const fs::path& d) {
         put(d, "n.png", pngHeaderOnly(16385, 1));
         return put(d, "q.gltf", quadJson("data", true));
       }},
      {"gltf_no_meshes", BadInput::kEmpty, "no mesh primitives",
       [](const fs::path& d) { return put(d, "q.gltf", "{\"asset\":{\"version\":\"2.0\"},\"meshes\":[]}"); }},
      {"obj_no_faces", BadInput::kEmpty, "no faces", [](const fs::path& d) { return put(d, "m.obj", "v 0 0 0\nvt 0 0\n"); }},
      {"obj_utf16_le_bom", BadInput::kEncoding, "UTF-16 (little-endian BOM)",
       [](const fs::path& d) {
         std::string s = "\xFF\xFE";
         for (char c : mirroredObj()) s += c, s += '\0';
         return put(d, "m.obj", s);
       }},
      {"obj_utf16_be_no_bom", BadInput::kEncoding, "UTF-16 (big-endian, no BOM",
       [](const fs::path& d) {
         std::string s;
         for (char c : mirroredObj()) s += '\0', s += c;
         return put(d, "m.obj", s);
       }},
      {"mtl_utf16_be_bom", BadInput::kEncoding, "m.mtl' is UTF-16 (big-endian BOM)",
       [](const fs::path& d) {
         std::string s = "\xFE\xFF";
         for (char c : std::string("newmtl a\n")) s += '\0', s += c;
         put(d, "m.mtl", s);
         return put(d, "m.obj", "mtllib m.mtl\nusemtl a\n" + mirroredObj());
       }},
      {"obj_nul_bytes", BadInput::kEncoding, "NUL bytes",
       [](const fs::path& d) { return put(d, "m.obj", std::string("v 0 0 0\0\n", 9) + mirroredObj()); }},
  };
  return all;
}

class BadInputFiles : public ::testing::TestWithParam<std::size_t> {};

TEST_P(BadInputFiles, NamedErrorExit2OneLine) {
  const Case& c = cases()[GetParam()];
  const fs::path dir = fs::temp_directory_path() / ("gsbump-bad-" + std::to_string(::getpid()) + "-" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = c.make(dir);
  auto a = loadMesh(path);
  if (a.isOk()) {
    // The scene step is the last line of defence (e.g. bounds too large to frame).
    auto ms = sceneFromAsset(std::make_shared<const LoadedAsset>(a.value()), SceneOptions{});
    ASSERT_FALSE(ms.isOk()) << c.name << " loaded";
  }
  ASSERT_FALSE(a.isOk()) << c.name << " loaded";
  const Status& st = a.status();
  EXPECT_EQ(st.exitCode(), 2) << st.message;
  EXPECT_EQ(st.message.find('\n'), std::string::npos) << st.message;
  EXPECT_EQ(st.message.rfind(path + ": ", 0), 0u) << st.message;  // starts with the file
  EXPECT_NE(st.message.find(std::string(": ") + badInputName(c.kind) + ": "), std::string::npos) << c.name << ": " << st.message;
  EXPECT_NE(st.message.find(c.needle), std::string::npos) << c.name << ": " << st.message;
  std::error_code ec;
  fs::remove_all(dir, ec);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputFiles, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& i) { return std::string(cases()[i.param].name); });

TEST(BadInputCatalogue, EveryKindHasAFile) {
  std::set<BadInput> covered;
  for (const Case& c : cases()) covered.insert(c.kind);
  // No file makes a loader fail with no-texcoords any more (faces without texcoords load
  // as parts with hasTexcoords false); the kind is for the commands that need
  // texcoords, which test it themselves.
  covered.insert(BadInput::kNoTexcoords);
  int n = 0;
  const BadInput* all = allBadInputs(&n);
  for (int i = 0; i < n; ++i) EXPECT_TRUE(covered.count(all[i])) << badInputName(all[i]) << " has no test file";
  EXPECT_EQ(n, 26);
}

TEST(BadInputCatalogue, NamesAreDistinctAndMapToExit2) {
  std::set<std::string> names;
  int n = 0;
  const BadInput* all = allBadInputs(&n);
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(names.insert(badInputName(all[i])).second);
    EXPECT_EQ(exitCodeFor(badInputCode(all[i])), 2);
  }
}

TEST(ImageDecode, SizeIsCheckedBeforeDecoding) {
  // A header claiming 16384x16384 with no data: allowed by size, then fails to decode
  // (stb never allocates the 1 GiB the header asks for, since the data is missing).
  auto t = decodeImage("f", "image", pngHeaderOnly(16384, 16384));
  ASSERT_FALSE(t.isOk());
  EXPECT_NE(t.status().message.find("image-decode"), std::string::npos) << t.status().message;
  auto ok = decodeImage("f", "image", png(3, 2, 10, 20, 30, 40));
  ASSERT_TRUE(ok.isOk()) << ok.status().message;
  EXPECT_EQ(ok->image->at(2, 1), glm::u8vec4(10, 20, 30, 40));
}

}  // namespace
}  // namespace gsb::io
