// Loaders on files gsbump makes itself: glTF (embedded, external .bin, GLB), OBJ with
// mirrored UV islands and seams, degenerate triangles; the round trip of exported
// tangents.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>
#include <gsbump/io/errors.h>
#include <gsbump/io/gltf_loader.h>
#include <gsbump/io/gltf_writer.h>
#include <gsbump/io/image_decode.h>
#include <gsbump/io/obj_loader.h>
#include <gsbump/io/tangent_export.h>
#include "fixtures.h"
#include "scene/mesh_scene.h"
#include "temp_dir.h"

namespace gsb::io {
namespace {
namespace fs = std::filesystem;
using namespace gsb::fixtures;

void expectQuad(const LoadedAsset& a) {
  ASSERT_EQ(a.parts.size(), 1u);
  const Mesh& m = a.parts[0].mesh;
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.positions[2], glm::vec3(1, 1, 0));
  // glTF (0,1) is the bottom-left of the image; gsbump's v runs up: (0,0).
  EXPECT_EQ(m.texcoords[0], glm::vec2(0, 0));
  EXPECT_EQ(m.texcoords[2], glm::vec2(1, 1));
  ASSERT_TRUE(a.parts[0].tangents);
  EXPECT_EQ((*a.parts[0].tangents)[3], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(a.parts[0].normals, NormalSource::kFile);
}

TEST(IoGltf, EmbeddedBufferLoads) {
  TempDir t;
  auto a = loadGltf(t.file("q.gltf", quadJson("data")));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  expectQuad(a.value());
  EXPECT_EQ(a->format, "gltf");
}

TEST(IoGltf, GlbLoads) {
  TempDir t;
  auto a = loadMesh(t.file("q.glb", quadGlb()));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  expectQuad(a.value());
  EXPECT_EQ(a->format, "glb");
}

TEST(IoGltf, ExternalBufferAndNormalTexture) {
  TempDir t;
  t.file("q.bin", quadBuffer());
  t.file("n.png", png(4, 2, 128, 200, 200));  // n = (0, 0.57, 0.57): tilted towards +Y
  auto a = loadGltf(t.file("q.gltf", quadJson("q.bin", true)));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  expectQuad(a.value());
  ASSERT_EQ(a->materials.size(), 1u);
  ASSERT_TRUE(a->materials[0].normalMap);
  EXPECT_EQ(a->materials[0].normalMap->image->width, 4);
  EXPECT_EQ(a->materials[0].normalMap->image->height, 2);
  EXPECT_EQ(a->materials[0].normalMap->mime, "image/png");
  EXPECT_FLOAT_EQ(a->materials[0].normalScale, 0.5f);
  // The scene bakes the scale into the texels: y halved, renormalised: (0, 0.45, 0.89), g = 185.
  auto ms = sceneFromAsset(std::make_shared<const LoadedAsset>(a.value()), SceneOptions{});
  ASSERT_TRUE(ms.isOk()) << ms.status().message;
  const glm::u8vec4 texel = ms->scene.materials[0].normalMap->at(0, 0);
  EXPECT_EQ(texel.r, 128);
  EXPECT_NEAR(texel.g, 185, 1);
  EXPECT_NEAR(texel.b, 242, 1);
  EXPECT_EQ(ms->scene.draws.size(), 1u);
  EXPECT_TRUE(ms->notes.empty());
}

TEST(IoGltf, MissingNormalsAreFlatAndUnwelded) {
  TempDir t;
  auto a = loadGltf(t.file("q.gltf", replaceOnce(quadJson("data"), "\"NORMAL\":1,", "")));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  const LoadedPart& p = a->parts[0];
  EXPECT_EQ(p.normals, NormalSource::kComputedFlat);
  EXPECT_EQ(p.mesh.positions.size(), 6u);  // 3 per triangle
  for (const glm::vec3& n : p.mesh.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
  ASSERT_TRUE(p.tangents);
  EXPECT_EQ(p.tangents->size(), 6u);
}

TEST(IoGltf, NonIndexedPrimitive) {
  TempDir t;
  std::string j = replaceOnce(quadJson("data"), ",\"indices\":4", "");
  j = replaceOnce(j, "\"count\":4,\"type\":\"VEC3\",\"min\"", "\"count\":3,\"type\":\"VEC3\",\"min\"");
  j = replaceOnce(j, "{\"bufferView\":1,\"componentType\":5126,\"count\":4", "{\"bufferView\":1,\"componentType\":5126,\"count\":3");
  j = replaceOnce(j, "{\"bufferView\":2,\"componentType\":5126,\"count\":4", "{\"bufferView\":2,\"componentType\":5126,\"count\":3");
  j = replaceOnce(j, "{\"bufferView\":3,\"componentType\":5126,\"count\":4", "{\"bufferView\":3,\"componentType\":5126,\"count\":3");
  auto a = loadGltf(t.file("q.gltf", j));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts[0].mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

// A torus written by gsbump's own glTF writer loads back bit for bit (texcoords within
// the rounding of 1 - (1 - v)).
TEST(IoGltf, WrittenByGsbumpLoadsBack) {
  TempDir t;
  LoadedAsset a;
  a.file = "torus";
  LoadedPart part;
  part.name = "torus";
  TorusParams tp;
  tp.tessS = 12, tp.tessT = 8;
  part.mesh = makeTorus(tp);
  a.parts.push_back(part);
  const std::vector<glm::vec4> tangents = smoothVertexTangents(part.mesh);
  auto back = loadGltf(t.file("torus.gltf", gltfText(a, {tangents})));
  ASSERT_TRUE(back.isOk()) << back.status().message;
  const Mesh& m = back->parts[0].mesh;
  EXPECT_EQ(m.positions, part.mesh.positions);
  EXPECT_EQ(m.normals, part.mesh.normals);
  EXPECT_EQ(m.indices, part.mesh.indices);
  ASSERT_EQ(m.texcoords.size(), part.mesh.texcoords.size());
  for (std::size_t i = 0; i < m.texcoords.size(); ++i)
    EXPECT_NEAR(m.texcoords[i].y, part.mesh.texcoords[i].y, 1e-6 * (1 + std::abs(part.mesh.texcoords[i].y)));
  ASSERT_TRUE(back->parts[0].tangents);
  EXPECT_EQ(*back->parts[0].tangents, tangents);
}

TEST(IoObj, MirroredIslandsAndSeam) {
  auto a = parseObj("m.obj", mirroredObj(), "", "");
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->parts.size(), 1u);
  const Mesh& m = a->parts[0].mesh;
  // 6 positions, but the seam's two positions carry two texcoords each: 8 vertices.
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.triangleCount(), 4u);
  const std::vector<glm::vec4> t = cornerTangents(m);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(t[std::size_t(c)].w, 1.0f) << c;    // left island
  for (int c = 6; c < 12; ++c) EXPECT_EQ(t[std::size_t(c)].w, -1.0f) << c;  // mirrored island
  EXPECT_NEAR(t[0].x, 1.0f, 1e-6f);                                         // u along +x on the left
  EXPECT_NEAR(t[6].x, -1.0f, 1e-6f);                                        // and along -x on the right
}

TEST(IoObj, DegenerateTrianglesLoadAndGiveFiniteFlaggedFrames) {
  auto a = parseObj("d.obj", degenerateObj(), "", "");
  ASSERT_TRUE(a.isOk()) << a.status().message;
  const LoadedPart& p = a->parts[0];
  EXPECT_EQ(p.normals, NormalSource::kComputedSmooth);
  EXPECT_EQ(p.mesh.triangleCount(), 4u);
  std::vector<int> flags;
  const std::vector<glm::vec4> t = cornerTangents(p.mesh, Formulation::kRobust, nullptr, &flags);
  for (const glm::vec4& v : t)
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(v[c]));
  EXPECT_EQ(flags[0], kFlagNone);
  EXPECT_NE(flags[3] & kFlagAreaDegenerate, 0);  // the repeated corner
  EXPECT_NE(flags[9] & kFlagUvDegenerate, 0);    // collinear texcoords
}

TEST(IoObj, PolygonsAreFanTriangulatedAndNormalsComputed) {
  auto a = parseObj("p.obj",
                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0.5 1.5\nvt 0 1\nf 1/1 2/2 3/3 4/4 5/5\n",
                    "", "");
  ASSERT_TRUE(a.isOk()) << a.status().message;
  EXPECT_EQ(a->parts[0].mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  for (const glm::vec3& n : a->parts[0].mesh.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(IoObj, MaterialsAndTextures) {
  TempDir t;
  t.file("n.png", png(2, 2, 128, 128, 255));
  t.file("c.png", png(2, 2, 200, 10, 10));
  t.file("m.mtl", "newmtl wall\nKd 0.5 0.25 1\nnorm n.png\nmap_Kd c.png\n");
  auto a = loadObj(t.file("m.obj", "mtllib m.mtl\nusemtl wall\n" + mirroredObj()));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->materials.size(), 1u);
  EXPECT_EQ(a->parts[0].material, 0);
  EXPECT_TRUE(a->materials[0].normalMap);
  ASSERT_TRUE(a->materials[0].baseColor);
  EXPECT_EQ(a->materials[0].baseColor->image->at(0, 0), glm::u8vec4(200, 10, 10, 255));
  EXPECT_EQ(a->materials[0].baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  auto ms = sceneFromAsset(std::make_shared<const LoadedAsset>(a.value()), SceneOptions{});
  ASSERT_TRUE(ms.isOk()) << ms.status().message;
  EXPECT_NE(ms->scene.features & kFeatureBaseTexture, 0u);
}

TEST(IoObj, GreyBumpMapIsAHeightMap) {
  TempDir t;
  t.file("h.png", png(4, 4, 90, 90, 90));
  t.file("m.mtl", "newmtl b\nmap_Bump -bm 2 h.png\n");
  auto a = loadObj(t.file("m.obj", "mtllib m.mtl\nusemtl b\n" + mirroredObj()));
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_TRUE(a->materials[0].normalMap);
  // A constant height has no slope: the flat normal (0.5, 0.5, 1) encoded.
  const glm::u8vec4 n = a->materials[0].normalMap->image->at(1, 1);
  EXPECT_EQ(n.b, 255);
  EXPECT_NEAR(n.r, 128, 1);
}

TEST(IoScene, MeshSceneIsFramedAndValid) {
  auto a = parseObj("m.obj", mirroredObj(), "", "");
  ASSERT_TRUE(a.isOk());
  auto ms = sceneFromAsset(std::make_shared<const LoadedAsset>(a.value()), SceneOptions{});
  ASSERT_TRUE(ms.isOk()) << ms.status().message;
  const Scene& s = ms->scene;
  EXPECT_EQ(s.name, "m");
  EXPECT_EQ(s.camera.target, glm::vec3(0, 0, 0));
  EXPECT_GT(glm::length(s.camera.eye), 2.0f);
  EXPECT_NE(s.features & kFeatureNormalMap, 0u);
  EXPECT_EQ(ms->notes.size(), 1u);  // the brick fallback (normals came from the file)
  EXPECT_TRUE(validateScene(s).isOk());
  EXPECT_FALSE(pathAvailable(s, Path::kAnalytic).isOk());
}

TEST(IoScene, MeshAndTessAreExclusive) {
  SceneOptions o;
  o.meshFile = "x.obj";
  o.tess = glm::ivec2(2, 2);
  auto ms = buildSceneOrMesh("", o);
  ASSERT_FALSE(ms.isOk());
  EXPECT_EQ(ms.status().code, ErrorCode::kUsage);
}

// ------------------------------------------------------------ tangent export

TEST(IoTangents, CsvRoundTrip) {
  auto a = parseObj("m.obj", mirroredObj(), "", "");
  ASSERT_TRUE(a.isOk());
  TangentSet set;
  set.method = "cpu";
  std::vector<int> flags;
  set.tangents.push_back(cornerTangents(a->parts[0].mesh, Formulation::kRobust, nullptr, &flags));
  set.flags.push_back(flags);
  const std::string csv = tangentCsv(a.value(), set);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "part,kind,index,vertex,tx,ty,tz,w,flags");
  auto rows = parseTangentCsv(csv);
  ASSERT_TRUE(rows.isOk()) << rows.status().message;
  ASSERT_EQ(rows->size(), 12u);
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const TangentRow& r = rows.value()[i];
    EXPECT_TRUE(r.corner);
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.vertex, a->parts[0].mesh.indices[i]);
    EXPECT_EQ(r.tangent, tangentForExport(set.tangents[0][i])) << i;  // %.9g: float exact
  }
  EXPECT_FALSE(parseTangentCsv("part,kind\n").isOk());
  EXPECT_FALSE(parseTangentCsv(csv + "0,corner,1,2,x,0,0,1,0\n").isOk());
}

TEST(IoTangents, PerCornerGltfCopyUnweldsAndRoundTrips) {
  auto a = parseObj("m.obj", mirroredObj(), "", "");
  ASSERT_TRUE(a.isOk());
  TangentSet set;
  set.method = "cpu";
  set.tangents.push_back(cornerTangents(a->parts[0].mesh));
  std::vector<std::optional<std::vector<glm::vec4>>> tangents;
  const LoadedAsset copy = assetWithTangents(a.value(), set, &tangents);
  EXPECT_EQ(copy.parts[0].mesh.positions.size(), 12u);
  auto back = parseGltf("copy.gltf", gltfText(copy, tangents), false, "");
  ASSERT_TRUE(back.isOk()) << back.status().message;
  ASSERT_TRUE(back->parts[0].tangents);
  EXPECT_EQ(*back->parts[0].tangents, *tangents[0]);
  EXPECT_EQ(back->parts[0].mesh.positions, copy.parts[0].mesh.positions);
  // Per corner, the copy's tangent at vertex c is the method's tangent at corner c.
  for (std::size_t c = 0; c < 12; ++c) EXPECT_EQ((*back->parts[0].tangents)[c], tangentForExport(set.tangents[0][c]));
}

TEST(IoTangents, PerVertexGltfCopyKeepsVertices) {
  auto a = parseObj("m.obj", mirroredObj(), "", "");
  ASSERT_TRUE(a.isOk());
  TangentSet set;
  set.method = "cpu-smooth";
  set.perCorner = false;
  set.tangents.push_back(smoothVertexTangents(a->parts[0].mesh));
  std::vector<std::optional<std::vector<glm::vec4>>> tangents;
  const LoadedAsset copy = assetWithTangents(a.value(), set, &tangents);
  auto back = parseGltf("copy.gltf", gltfText(copy, tangents), false, "");
  ASSERT_TRUE(back.isOk()) << back.status().message;
  EXPECT_EQ(back->parts[0].mesh.indices, a->parts[0].mesh.indices);
  EXPECT_EQ(*back->parts[0].tangents, *tangents[0]);
}

}  // namespace
}  // namespace gsb::io

namespace gsb::io {
namespace {

std::string jpeg(int w, int h, std::uint8_t grey) {
  std::vector<std::uint8_t> px(std::size_t(w) * h * 3, grey);
  std::string out;
  stbi_write_jpg_to_func([](void* ctx, void* data,
                            int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), std::size_t(size)); },
                         &out, w, h, 3, px.data(), 95);
  return out;
}

// A JPEG base-colour texture as a data URI and a PNG normal map in the GLB's BIN chunk
// (image.bufferView), the two other ways glTF stores images.
TEST(IoGltf, JpegDataUriAndPngInGlbBufferView) {
  const std::string normal = png(2, 2, 128, 128, 255);
  std::string bin = quadBuffer();  // 204 bytes; the PNG follows at 204
  bin += normal;
  std::string j = quadJson("", true);
  j = replaceOnce(j, "\"images\":[{\"uri\":\"n.png\"}]",
                  "\"images\":[{\"bufferView\":5,\"mimeType\":\"image/png\"},{\"uri\":\"data:image/jpeg;base64," + base64(jpeg(4, 4, 200)) +
                      "\"}]");
  j = replaceOnce(j, "\"textures\":[{\"source\":0}]", "\"textures\":[{\"source\":0},{\"source\":1}]");
  j = replaceOnce(j, "\"normalTexture\":{\"index\":0,\"scale\":0.5}}",
                  "\"normalTexture\":{\"index\":0,\"scale\":0.5},\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":1}}}");
  j = replaceOnce(j, "\"byteLength\":204}", "\"byteLength\":" + std::to_string(bin.size()) + "}");
  j = replaceOnce(j, "{\"buffer\":0,\"byteOffset\":192,\"byteLength\":12}]",
                  "{\"buffer\":0,\"byteOffset\":192,\"byteLength\":12},{\"buffer\":0,\"byteOffset\":204,\"byteLength\":" +
                      std::to_string(normal.size()) + "}]");
  auto a = parseGltf("q.glb", glb(j, bin), true, "");
  ASSERT_TRUE(a.isOk()) << a.status().message;
  ASSERT_EQ(a->materials.size(), 1u);
  ASSERT_TRUE(a->materials[0].normalMap);
  EXPECT_EQ(a->materials[0].normalMap->mime, "image/png");
  EXPECT_EQ(a->materials[0].normalMap->image->at(1, 1), glm::u8vec4(128, 128, 255, 255));
  ASSERT_TRUE(a->materials[0].baseColor);
  EXPECT_EQ(a->materials[0].baseColor->mime, "image/jpeg");
  EXPECT_EQ(a->materials[0].baseColor->image->width, 4);
  EXPECT_NEAR(a->materials[0].baseColor->image->at(2, 2).r, 200, 3);  // JPEG is lossy

  // The same image view reaching 8 bytes past the buffer is refused before a byte is read.
  std::string bad = replaceOnce(j, "\"byteOffset\":204,\"byteLength\":" + std::to_string(normal.size()),
                                "\"byteOffset\":204,\"byteLength\":" + std::to_string(normal.size() + 8));
  auto b = parseGltf("q.glb", glb(bad, bin), true, "");
  ASSERT_FALSE(b.isOk());
  EXPECT_NE(b.status().message.find("buffer-view-range"), std::string::npos) << b.status().message;
}

// fuzz_image found it: a 3x2 PNG whose 19 bytes of IDAT made stb_image's inflate ask for
// 2 GiB. The stream is inflated first into the size the IHDR implies, and refused.
TEST(ImageDecode, AnIdatStreamThatInflatesPastItsImageIsRefusedWithoutAllocatingIt) {
  const std::string png(
      "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x03\x00\x00\x00\x02\x08\x06\x00\x00\x00\x9d\x74\x76\x1a"
      "\x00\x00\x00\x13\x49\x44\x41\x54\x78\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\x00\xff\xff\xff\xff\xff\xff\xff\x89\x50\x4e"
      "\x00\x13\x49\x44\x41\x54\x78\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\x00\x47\x0d\x0a\x1a\x0a\x0a\x00\x00\x00\xff\xff"
      "\x00",
      99);
  // Its first 64 bytes (signature, IHDR, the IDAT chunk) and an IEND, so that every chunk
  // lies inside the file and the inflate check is the one that refuses it.
  const std::string bomb = png.substr(0, 64) + std::string("\x00\x00\x00\x00IEND\xae\x42\x60\x82", 12);
  auto t = decodeImage("bomb.png", "image 'bomb.png'", bomb, 16384);
  ASSERT_FALSE(t.isOk());
  EXPECT_TRUE(isBadInput(t.status(), "bomb.png", BadInput::kImageDecode)) << t.status().message;
  EXPECT_NE(t.status().message.find("does not inflate to the 26 bytes its IHDR declares"), std::string::npos) << t.status().message;
}

// fuzz_image found it too: a 4x4 PNG whose second IDAT chunk declares 1229472850 bytes in
// a file of 143. stb sizes its buffer from the declared length before reading the chunk,
// so the chunk is refused before stb runs.
TEST(ImageDecode, AChunkThatRunsPastTheEndOfTheFileIsRefusedBeforeStbSizesABufferForIt) {
  const std::string png(
      "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x04\x00\x00\x00\x04\x08\x06\x00\x00\x00\xa9\xf1\x9e\x7e"
      "\x00\x00\x00\x15\x49\x44\x41\x54\x78\x5e\x63\x8c\x8a\x8a\xfa\xcf\x80\x04\x98\x18\xd0\x00\x61\x01\x00\x86\xb0\x02\x15\x00\x00\x00\x0d"
      "\x49\x48\x44\x52\x49\x44\x41\x54\x00\x00\x00\x04\x08\x06\x00\x00\x00\xa9\xf1\x9e\x7e\x00\x00\x00\x15\x49\x44\x41\x54\x78\x5e\x63\x8c"
      "\x8a\x8a\xfa\xcf\x80\x04\x98\x18\xd0\x00\x61\x01\x00\x86\xb0\x02\x15\x41\x10\x78\x05\x00\x00\x00\x00\x49\x45\x4e\x41\x10\x78\x05\x00"
      "\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
      143);
  auto t = decodeImage("long-chunk.png", "image 'long-chunk.png'", png, 16384);
  ASSERT_FALSE(t.isOk());
  EXPECT_TRUE(isBadInput(t.status(), "long-chunk.png", BadInput::kImageDecode)) << t.status().message;
  EXPECT_NE(t.status().message.find("chunk 'IDAT' at byte 66 declares 1229472850 bytes"), std::string::npos) << t.status().message;
}

}  // namespace
}  // namespace gsb::io
