// The generators on a MeshView (the caller's own arrays) against the same generators on a
// Mesh holding the same floats: bit-identical tangents, flags, normals and counts for an
// interleaved 32-byte vertex buffer with 32-bit, 16-bit or no indices, and for arrays at
// odd addresses; every precondition refused with its named error before anything is
// written; the parallel fast path bit-identical for any thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gsbump/core/fast_tangents.h>
#include <gsbump/core/mesh_view.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>
#include <gsbump/core/up_frame.h>

namespace gsb {
namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// A torus of 13 x 26 quads (676 triangles: five blocks of 128 and a tail that is not a
// multiple of 8), then triangles that take every fallback: UV-degenerate, zero area,
// a zero normal, a normal along dP/ds, all sharing vertices with the torus.
Mesh awkwardMesh() {
  TorusParams p;
  p.tessT = 13;
  p.tessS = 26;
  Mesh m = makeTorus(p);
  const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec2 ua, glm::vec2 ub, glm::vec2 uc, glm::vec3 n) {
    const std::uint32_t base = std::uint32_t(m.positions.size());
    for (glm::vec3 q : {a, b, c}) m.positions.push_back(q);
    for (glm::vec2 w : {ua, ub, uc}) m.texcoords.push_back(w);
    for (int k = 0; k < 3; ++k) m.normals.push_back(n);
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    m.indices.insert(m.indices.end(), {base, base + 2, 7});  // shares torus vertex 7
  };
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 1}, {2, 2}, {0, 0, 1});  // UV-degenerate
  add({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0}, {1, 0}, {0, 1}, {0, 0, 1});  // zero area
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, {0, 0, 0});  // zero normal
  add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, {1, 0, 0});  // N along dP/ds
  return m;
}

// Every vertex as 32 bytes: position, normal, texcoord; `offset` bytes into the storage
// (an odd offset leaves every float unaligned).
struct Interleaved {
  std::vector<unsigned char> bytes;
  std::size_t offset = 0;
  const unsigned char* base() const { return bytes.data() + offset; }
};
Interleaved interleave(const Mesh& m, std::size_t offset = 0) {
  Interleaved b;
  b.offset = offset;
  b.bytes.assign(offset + 32 * m.vertexCount(), 0xAB);
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    unsigned char* d = b.bytes.data() + offset + 32 * v;
    std::memcpy(d, &m.positions[v], 12);
    std::memcpy(d + 12, &m.normals[v], 12);
    std::memcpy(d + 24, &m.texcoords[v], 8);
  }
  return b;
}
MeshView viewOfInterleaved(const Interleaved& b, std::size_t vertices) {
  MeshView v;
  v.positions = b.base();
  v.normals = b.base() + 12;
  v.texcoords = b.base() + 24;
  v.positionStride = v.normalStride = v.texcoordStride = 32;
  v.vertexCount = vertices;
  return v;
}

// The same triangles with every corner its own vertex (the layout of a view without
// indices: corner c is vertex c).
Mesh deindexed(const Mesh& m) {
  Mesh d;
  for (std::uint32_t i : m.indices) {
    d.positions.push_back(m.positions[i]);
    d.normals.push_back(m.normals[i]);
    d.texcoords.push_back(m.texcoords[i]);
    d.indices.push_back(std::uint32_t(d.indices.size()));
  }
  return d;
}

// Every MeshView entry point on `view` against the Mesh overload on `mesh` (the same
// floats and triangles): the same bits everywhere.
void expectSameAsMesh(const MeshView& view, const Mesh& mesh, const std::string& what) {
  SCOPED_TRACE(what);
  const std::size_t corners = mesh.indices.size(), verts = mesh.vertexCount();
  ASSERT_EQ(view.cornerCount(), corners);
  ASSERT_EQ(view.vertexCount, verts);
  const glm::vec4 nan4(std::numeric_limits<float>::quiet_NaN());

  for (FastIsa isa : {FastIsa::kPortable, FastIsa::kAvx2, FastIsa::kAvx512}) {
    SCOPED_TRACE(fastTangentIsa(isa));
    std::vector<glm::vec4> ref(corners), out(corners, nan4);
    std::vector<int> refFlags(corners, -1), flags(corners, -1);
    const FastTangentStats rs = fastCornerTangents(mesh, ref, refFlags, isa);
    ASSERT_GT(rs.fallbackCount, 0u);  // the fallback reads through the view too
    const Result<FastTangentStats> st = fastCornerTangents(view, out, flags, isa);
    ASSERT_TRUE(st.isOk()) << st.status().message;
    EXPECT_TRUE(sameBits(out, ref));
    EXPECT_EQ(flags, refFlags);
    EXPECT_EQ(st->fastCount, rs.fastCount);
    EXPECT_EQ(st->fallbackCount, rs.fallbackCount);

    std::vector<glm::vec4> vref(verts), vout(verts, nan4);
    FastVertexWorkspace wr, wv;
    const FastTangentStats vrs = fastVertexTangents(mesh, vref, wr, isa);
    ASSERT_GT(vrs.fallbackCount, 0u);
    const Result<FastTangentStats> vst = fastVertexTangents(view, vout, wv, isa);
    ASSERT_TRUE(vst.isOk()) << vst.status().message;
    EXPECT_TRUE(sameBits(vout, vref));
    EXPECT_EQ(vst->fastCount, vrs.fastCount);
    EXPECT_EQ(vst->fallbackCount, vrs.fallbackCount);
  }

  for (Formulation f : {Formulation::kRobust, Formulation::kNaive}) {
    std::vector<glm::vec3> refNormals;
    std::vector<int> refFlags;
    const std::vector<glm::vec4> ref = cornerTangents(mesh, f, &refNormals, &refFlags);
    std::vector<glm::vec4> out(corners, nan4);
    std::vector<glm::vec3> normals(corners, glm::vec3(-7));
    std::vector<int> flags(corners, -1);
    ASSERT_TRUE(cornerTangents(view, out, f, flags, normals).isOk());
    EXPECT_TRUE(sameBits(out, ref)) << (f == Formulation::kNaive ? "naive" : "robust");
    EXPECT_TRUE(sameBits(normals, refNormals));
    EXPECT_EQ(flags, refFlags);
  }
  {
    std::vector<glm::vec3> refNormals;
    std::vector<int> refFlags;
    const std::vector<glm::vec4> ref = smoothVertexTangents(mesh, &refFlags, &refNormals);
    std::vector<glm::vec4> out(verts, nan4);
    std::vector<glm::vec3> normals(verts, glm::vec3(-7));
    std::vector<int> flags(verts, -1);
    ASSERT_TRUE(smoothVertexTangents(view, out, flags, normals).isOk());
    EXPECT_TRUE(sameBits(out, ref));
    EXPECT_TRUE(sameBits(normals, refNormals));
    EXPECT_EQ(flags, refFlags);
  }
  {
    std::vector<glm::vec3> refNormals;
    std::vector<int> refFlags;
    const std::vector<glm::vec4> ref = cornerUpTangents(mesh, &refNormals, &refFlags);
    std::vector<glm::vec4> out(corners, nan4);
    std::vector<glm::vec3> normals(corners, glm::vec3(-7));
    std::vector<int> flags(corners, -1);
    ASSERT_TRUE(cornerUpTangents(view, out, flags, normals).isOk());
    EXPECT_TRUE(sameBits(out, ref));
    EXPECT_TRUE(sameBits(normals, refNormals));
    EXPECT_EQ(flags, refFlags);
  }
  // The optional outputs left out: the same tangents.
  std::vector<glm::vec4> ref = cornerTangents(mesh), out(corners, nan4);
  ASSERT_TRUE(cornerTangents(view, out).isOk());
  EXPECT_TRUE(sameBits(out, ref));
}

TEST(MeshView, InterleavedWith32BitIndicesGivesTheMeshBits) {
  const Mesh m = awkwardMesh();
  const Interleaved b = interleave(m);
  MeshView v = viewOfInterleaved(b, m.vertexCount());
  v.indices = m.indices.data();
  v.indexType = IndexType::kUint32;
  v.indexCount = m.indices.size();
  expectSameAsMesh(v, m, "interleaved, 32-bit indices");
}

TEST(MeshView, InterleavedWith16BitIndicesGivesTheMeshBits) {
  const Mesh m = awkwardMesh();
  ASSERT_LT(m.vertexCount(), 65536u);
  const Interleaved b = interleave(m);
  std::vector<std::uint16_t> idx(m.indices.begin(), m.indices.end());
  MeshView v = viewOfInterleaved(b, m.vertexCount());
  v.indices = idx.data();
  v.indexType = IndexType::kUint16;
  v.indexCount = idx.size();
  expectSameAsMesh(v, m, "interleaved, 16-bit indices");
}

TEST(MeshView, TriangleListWithoutIndicesGivesTheMeshBits) {
  const Mesh m = deindexed(awkwardMesh());
  const Interleaved b = interleave(m);
  const MeshView v = viewOfInterleaved(b, m.vertexCount());  // indexType kNone
  expectSameAsMesh(v, m, "interleaved triangle list, no indices");
  // Per corner, the triangle list gives the indexed mesh's own results.
  const Mesh indexed = awkwardMesh();
  std::vector<glm::vec4> out(v.cornerCount());
  ASSERT_TRUE(fastCornerTangents(v, out).isOk());
  EXPECT_TRUE(sameBits(out, fastCornerTangents(indexed)));
}

TEST(MeshView, UnalignedArraysGiveTheMeshBits) {
  // Vertices at an odd address; 32-bit indices at an address that is not a multiple of 4
  // (converted per block), and packed separate arrays at odd addresses (the packed-stride
  // gathers).
  const Mesh m = awkwardMesh();
  const Interleaved b = interleave(m, 3);
  std::vector<unsigned char> idx(1 + 4 * m.indices.size());
  std::memcpy(idx.data() + 1, m.indices.data(), 4 * m.indices.size());
  MeshView v = viewOfInterleaved(b, m.vertexCount());
  v.indices = idx.data() + 1;
  v.indexType = IndexType::kUint32;
  v.indexCount = m.indices.size();
  expectSameAsMesh(v, m, "interleaved at offset 3, indices at offset 1");

  std::vector<unsigned char> packed(1 + 32 * m.vertexCount());
  unsigned char* p = packed.data() + 1;
  std::memcpy(p, m.positions.data(), 12 * m.vertexCount());
  std::memcpy(p + 12 * m.vertexCount(), m.normals.data(), 12 * m.vertexCount());
  std::memcpy(p + 24 * m.vertexCount(), m.texcoords.data(), 8 * m.vertexCount());
  MeshView s;
  s.positions = p;
  s.normals = p + 12 * m.vertexCount();
  s.texcoords = p + 24 * m.vertexCount();
  s.positionStride = 12;  // explicit, as 0 would mean
  s.vertexCount = m.vertexCount();
  s.indices = m.indices.data();
  s.indexType = IndexType::kUint32;
  s.indexCount = m.indices.size();
  expectSameAsMesh(s, m, "separate packed arrays at offset 1");
}

TEST(MeshView, ArraysOfDifferentStridesGiveTheMeshBits) {
  // Positions as vec4s (16 bytes), normals 24 bytes apart, texcoords packed (stride 0):
  // the gathers for any strides.
  const Mesh m = awkwardMesh();
  const std::size_t n = m.vertexCount();
  std::vector<float> p4(4 * n, 9.0f), n6(6 * n, 9.0f);
  for (std::size_t v = 0; v < n; ++v) {
    std::memcpy(&p4[4 * v], &m.positions[v], 12);
    std::memcpy(&n6[6 * v], &m.normals[v], 12);
  }
  MeshView v;
  v.positions = p4.data();
  v.positionStride = 16;
  v.normals = n6.data();
  v.normalStride = 24;
  v.texcoords = m.texcoords.data();
  v.vertexCount = n;
  v.indices = m.indices.data();
  v.indexType = IndexType::kUint32;
  v.indexCount = m.indices.size();
  expectSameAsMesh(v, m, "strides 16, 24, 0");
}

TEST(MeshView, ViewOfAMeshGivesTheMeshBits) {
  const Mesh m = awkwardMesh();
  expectSameAsMesh(viewOf(m), m, "viewOf(mesh)");
}

// fastCornerTangentsParallel on a view split into several ranges: threads 2 (and 0, the
// hardware's count) give the bits, flags and counts of threads 1.
TEST(MeshView, ParallelFastCornerIsBitIdenticalForAnyThreadCount) {
  TorusParams p;
  p.tessT = 100;
  p.tessS = 200;  // 40,000 triangles: 313 blocks, two ranges or more
  Mesh m = makeTorus(p);
  const Mesh extra = awkwardMesh();
  appendMesh(m, extra);  // fallbacks, at the end (the last range)
  const Interleaved b = interleave(m);
  MeshView v = viewOfInterleaved(b, m.vertexCount());
  v.indices = m.indices.data();
  v.indexType = IndexType::kUint32;
  v.indexCount = m.indices.size();
  const std::size_t corners = m.indices.size();
  std::vector<glm::vec4> one(corners, glm::vec4(-1));
  std::vector<int> oneFlags(corners, -1);
  const Result<FastTangentStats> r1 = fastCornerTangentsParallel(v, one, oneFlags, 1);
  ASSERT_TRUE(r1.isOk()) << r1.status().message;
  ASSERT_GT(r1->fallbackCount, 0u);
  for (unsigned threads : {2u, 0u, 5u}) {
    std::vector<glm::vec4> out(corners, glm::vec4(std::numeric_limits<float>::quiet_NaN()));
    std::vector<int> flags(corners, -1);
    const Result<FastTangentStats> r = fastCornerTangentsParallel(v, out, flags, threads);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    EXPECT_TRUE(sameBits(out, one)) << threads << " threads";
    EXPECT_EQ(flags, oneFlags) << threads << " threads";
    EXPECT_EQ(r->fastCount, r1->fastCount) << threads << " threads";
    EXPECT_EQ(r->fallbackCount, r1->fallbackCount) << threads << " threads";
  }
  // And the single-threaded entry point, and the Mesh.
  std::vector<glm::vec4> single(corners);
  ASSERT_TRUE(fastCornerTangents(v, single).isOk());
  EXPECT_TRUE(sameBits(single, one));
  EXPECT_TRUE(sameBits(fastCornerTangents(m), one));
}

// ---------------------------------------------------------------- preconditions

// A unit quad, two triangles, interleaved, 32-bit indices: valid.
struct Quad {
  float v[4][8] = {{0, 0, 0, 0, 0, 1, 0, 0}, {1, 0, 0, 0, 0, 1, 1, 0}, {1, 1, 0, 0, 0, 1, 1, 1}, {0, 1, 0, 0, 0, 1, 0, 1}};
  std::uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
  MeshView view() const {
    MeshView m;
    m.positions = &v[0][0];
    m.normals = &v[0][3];
    m.texcoords = &v[0][6];
    m.positionStride = m.normalStride = m.texcoordStride = 32;
    m.vertexCount = 4;
    m.indices = idx;
    m.indexType = IndexType::kUint32;
    m.indexCount = 6;
    return m;
  }
};

// Calls every MeshView generator with outputs of the given sizes (a per-vertex generator
// gets `vertexOut` tangents, the per-corner ones `cornerOut`) and checks that each is
// refused as kInvalidInput with `expected` in its message and its name in front, and
// that nothing was written.
void expectRefused(const MeshView& view, const std::string& expected, std::size_t cornerOut = 6, std::size_t vertexOut = 4,
                   std::size_t flags = 0, std::size_t normals = 0) {
  SCOPED_TRACE(expected);
  const glm::vec4 mark(-3.0f);
  std::vector<glm::vec4> co(cornerOut, mark), vo(vertexOut, mark);
  std::vector<int> cf(flags, -5), vf(flags, -5);
  std::vector<glm::vec3> cn(normals, glm::vec3(-5)), vn(normals, glm::vec3(-5));
  const auto check = [&](const Status& s, const char* fn) {
    EXPECT_EQ(s.code, ErrorCode::kInvalidInput) << fn << ": " << s.message;
    EXPECT_EQ(s.message.rfind(std::string(fn) + ": ", 0), 0u) << s.message;
    EXPECT_NE(s.message.find(expected), std::string::npos) << fn << ": " << s.message;
  };
  FastVertexWorkspace work;
  check(fastCornerTangents(view, co, cf).status(), "fastCornerTangents");
  check(fastCornerTangentsParallel(view, co, cf, 2).status(), "fastCornerTangentsParallel");
  if (flags == 0 && normals == 0) {  // the fast per-vertex generator has neither
    check(fastVertexTangents(view, vo, work).status(), "fastVertexTangents");
    check(fastVertexTangents(view, vo).status(), "fastVertexTangents");
  }
  check(cornerTangents(view, co, Formulation::kRobust, cf, cn), "cornerTangents");
  check(cornerTangents(view, co, Formulation::kNaive, cf, cn), "cornerTangents");
  check(smoothVertexTangents(view, vo, vf, vn), "smoothVertexTangents");
  check(cornerUpTangents(view, co, cf, cn), "cornerUpTangents");
  for (const glm::vec4& t : co) EXPECT_EQ(t, mark);
  for (const glm::vec4& t : vo) EXPECT_EQ(t, mark);
  for (int f : cf) EXPECT_EQ(f, -5);
  for (int f : vf) EXPECT_EQ(f, -5);
  for (const glm::vec3& n : cn) EXPECT_EQ(n, glm::vec3(-5));
}

TEST(MeshView, TheQuadIsAccepted) {
  const Quad q;
  std::vector<glm::vec4> t(6);
  std::vector<int> f(6, -1);
  ASSERT_TRUE(fastCornerTangents(q.view(), t, f).isOk());
  for (const glm::vec4& c : t) {
    EXPECT_NEAR(c.x, 1.0f, 1e-6f);
    EXPECT_NEAR(c.y, 0.0f, 1e-6f);
    EXPECT_NEAR(c.z, 0.0f, 1e-6f);
    EXPECT_EQ(c.w, 1.0f);
  }
  EXPECT_EQ(f, std::vector<int>(6, 0));
}

TEST(MeshView, NullPointersAreRefusedByName) {
  const Quad q;
  MeshView v = q.view();
  v.positions = nullptr;
  expectRefused(v, "mesh view: positions is null");
  v = q.view();
  v.normals = nullptr;
  expectRefused(v, "mesh view: normals is null");
  v = q.view();
  v.texcoords = nullptr;
  expectRefused(v, "mesh view: texcoords is null");
  v = q.view();
  v.indices = nullptr;
  expectRefused(v, "mesh view: indices is null");
}

TEST(MeshView, ShortStridesAreRefusedByName) {
  const Quad q;
  MeshView v = q.view();
  v.positionStride = 8;
  expectRefused(v, "mesh view: positionStride 8 is smaller than a vec3 (12 bytes)");
  v = q.view();
  v.normalStride = 11;
  expectRefused(v, "mesh view: normalStride 11 is smaller than a vec3 (12 bytes)");
  v = q.view();
  v.texcoordStride = 4;
  expectRefused(v, "mesh view: texcoordStride 4 is smaller than a vec2 (8 bytes)");
}

TEST(MeshView, IndicesOutOfRangeAreRefusedByName) {
  Quad q;
  q.idx[4] = 40;
  expectRefused(q.view(), "mesh view: index 4 is 40, not below vertexCount 4");
  std::uint16_t idx16[6] = {0, 1, 2, 0, 2, 4};
  MeshView v = Quad().view();
  v.indices = idx16;
  v.indexType = IndexType::kUint16;
  expectRefused(v, "mesh view: index 5 is 4, not below vertexCount 4");
  v = Quad().view();
  v.indexType = IndexType::kNone;  // indices given with kNone
  expectRefused(v, "mesh view: indices given with indexType none", 3, 4);
}

TEST(MeshView, CornerCountsNotAMultipleOf3AreRefusedByName) {
  const Quad q;
  MeshView v = q.view();
  v.indexCount = 5;
  expectRefused(v, "mesh view: indexCount 5 is not a multiple of 3 (triangles)", 3, 4);
  v = q.view();
  v.indices = nullptr;
  v.indexType = IndexType::kNone;
  v.indexCount = 0;  // a triangle list of 4 vertices
  expectRefused(v, "mesh view: vertexCount 4 is not a multiple of 3 (triangles)", 3, 4);
}

TEST(MeshView, WrongOutputSizesAreRefusedByName) {
  const Quad q;
  expectRefused(q.view(), "out has 5 tangents, not ", 5, 5);
  // Per corner "not 3 * triangleCount = 6", per vertex "not vertexCount = 4".
  std::vector<glm::vec4> five(5), three(3);
  EXPECT_NE(fastCornerTangents(q.view(), five).status().message.find("out has 5 tangents, not 3 * triangleCount = 6"), std::string::npos);
  EXPECT_NE(smoothVertexTangents(q.view(), three).message.find("out has 3 tangents, not vertexCount = 4"), std::string::npos);
  EXPECT_NE(fastVertexTangents(q.view(), three).status().message.find("out has 3 tangents, not vertexCount = 4"), std::string::npos);
}

TEST(MeshView, WrongFlagsAndNormalsSizesAreRefusedByName) {
  const Quad q;
  // Flags of 5 entries against 6 corners and 4 vertices: wrong for both.
  expectRefused(q.view(), "flags has 5 entries, not 0 or ", 6, 4, 5);
  std::vector<glm::vec4> t(6), tv(4);
  std::vector<int> f5(5);
  EXPECT_EQ(cornerTangents(q.view(), t, Formulation::kRobust, f5).message,
            "cornerTangents: flags has 5 entries, not 0 or 6 (one per tangent)");
  EXPECT_EQ(smoothVertexTangents(q.view(), tv, f5).message, "smoothVertexTangents: flags has 5 entries, not 0 or 4 (one per tangent)");
  std::vector<glm::vec3> n5(5);
  EXPECT_EQ(cornerUpTangents(q.view(), t, {}, n5).message, "cornerUpTangents: normals has 5 entries, not 0 or 6 (one per tangent)");
}

TEST(MeshView, AnEmptyViewIsFine) {
  const MeshView v;  // no vertices, no indices: nothing to do, nothing refused
  EXPECT_TRUE(checkMeshView(v).isOk());
  std::vector<glm::vec4> none;
  EXPECT_TRUE(fastCornerTangents(v, none).isOk());
  EXPECT_TRUE(fastCornerTangentsParallel(v, none, {}, 0).isOk());
  EXPECT_TRUE(fastVertexTangents(v, none).isOk());
  EXPECT_TRUE(cornerTangents(v, none).isOk());
  EXPECT_TRUE(smoothVertexTangents(v, none).isOk());
  EXPECT_TRUE(cornerUpTangents(v, none).isOk());
}

}  // namespace
}  // namespace gsb
