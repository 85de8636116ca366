// Names from files reach every output as valid UTF-8: the UTF-8 checker against RFC 3629's
// edge cases, OBJ and MTL names in Latin-1 read as Latin-1 (one warning), and glTF JSON
// that is not UTF-8 refused as `encoding`, in a .gltf and in a GLB's JSON chunk.
#include <gtest/gtest.h>

#include <algorithm>

#include <gsbump/io/errors.h>
#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/obj_loader.h>
#include <gsbump/io/text_encoding.h>
#include "fixtures.h"

namespace gsb::io {
namespace {

TEST(Utf8, ValidTextPasses) {
  for (const char* s : {"", "plain", "Terraind\xC3\xA6k", "\xE2\x82\xAC", "\xF0\x9F\x99\x82", "\xED\x9F\xBF", "\xF4\x8F\xBF\xBF"})
    EXPECT_FALSE(firstInvalidUtf8(s)) << s;
}

TEST(Utf8, EveryInvalidFormIsFoundAtItsFirstByte) {
  const struct {
    const char* text;
    std::size_t at;
  } cases[] = {
      {"Terraind\xE6k", 8},     // Latin-1 æ: a lead byte without its continuation
      {"ab\x80", 2},            // a lone continuation byte
      {"\xC0\xAF", 0},          // overlong '/'
      {"\xE0\x80\xAF", 0},      // overlong, three bytes
      {"x\xED\xA0\x80", 1},     // a UTF-16 surrogate (U+D800)
      {"\xF4\x90\x80\x80", 0},  // above U+10FFFF
      {"\xF5\x80\x80\x80", 0},  // a lead byte that never occurs
      {"ok\xE2\x82", 2},        // truncated at the end
  };
  for (const auto& c : cases) {
    const auto at = firstInvalidUtf8(c.text);
    ASSERT_TRUE(at.has_value()) << c.text;
    EXPECT_EQ(*at, c.at) << c.text;
  }
}

TEST(Utf8, Latin1BecomesTheSameCodePoints) {
  EXPECT_EQ(latin1ToUtf8("Terraind\xE6k Glasrude_gr\xE5"), "Terraind\xC3\xA6k Glasrude_gr\xC3\xA5");
  bool converted = false;
  EXPECT_EQ(utf8Name("Terraind\xC3\xA6k", converted), "Terraind\xC3\xA6k");
  EXPECT_FALSE(converted) << "valid UTF-8 is never re-read";
  EXPECT_EQ(utf8Name("gr\xE5", converted), "gr\xC3\xA5");
  EXPECT_TRUE(converted);
}

TEST(Encoding, ObjAndMtlNamesInLatin1AreReadAsLatin1WithOneWarning) {
  const std::string obj =
      "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\ng Terraind\xE6k\nusemtl Glasrude_gr\xE5\n"
      "f 1/1 2/2 3/3\nusemtl Tr\xE6\nf 2/2 4/4 3/3\n";
  const std::string mtl = "newmtl Glasrude_gr\xE5\nKd 0.5 0.5 0.5\nnewmtl Tr\xE6\nKd 0.2 0.2 0.2\n";
  auto a = parseObj("latin1.obj", obj, mtl, ".", false);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  for (const LoadedPart& p : a->parts) EXPECT_FALSE(firstInvalidUtf8(p.name)) << p.name;
  for (const LoadedMaterial& m : a->materials) EXPECT_FALSE(firstInvalidUtf8(m.name)) << m.name;
  EXPECT_EQ(a->materials[0].name, "Glasrude_gr\xC3\xA5");
  EXPECT_EQ(std::count_if(a->warnings.begin(), a->warnings.end(),
                          [](const std::string& w) { return w == "latin1.obj: names that are not UTF-8 read as Latin-1"; }),
            1);
}

TEST(Encoding, Utf8NamesNeedNoWarning) {
  const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Glasrude_gr\xC3\xA5\nf 1 2 3\n";
  auto a = parseObj("utf8.obj", obj, "newmtl Glasrude_gr\xC3\xA5\n", ".", false);
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_TRUE(a->warnings.empty()) << a->warnings.front();
}

TEST(Encoding, GltfJsonThatIsNotUtf8IsAnEncodingError) {
  std::string json = fixtures::replaceOnce(fixtures::quadJson("data"), "\"name\":\"quad\"", "\"name\":\"Terraind\xE6k\"");
  auto a = parseGltf("latin1.gltf", json, false, ".");
  ASSERT_FALSE(a.isOk());
  EXPECT_TRUE(isBadInput(a.status(), "latin1.gltf", BadInput::kEncoding)) << a.status().message;
  EXPECT_NE(a.status().message.find("0xe6"), std::string::npos) << a.status().message;
  // The same JSON, valid, loads.
  auto ok = parseGltf("utf8.gltf", fixtures::replaceOnce(fixtures::quadJson("data"), "\"name\":\"quad\"", "\"name\":\"Terraind\xC3\xA6k\""),
                      false, ".");
  EXPECT_TRUE(ok.isOk()) << ok.status().message;
}

TEST(Encoding, GlbJsonChunkThatIsNotUtf8IsAnEncodingError) {
  const std::string bin = fixtures::quadBuffer();
  std::string json = fixtures::replaceOnce(fixtures::quadJson(""), "\"name\":\"quad\"", "\"name\":\"Tr\xE6__\"");
  auto a = parseGltf("latin1.glb", fixtures::glb(json, bin), true, ".");
  ASSERT_FALSE(a.isOk());
  EXPECT_TRUE(isBadInput(a.status(), "latin1.glb", BadInput::kEncoding)) << a.status().message;
}

}  // namespace
}  // namespace gsb::io
