// The fast float32 generators against their double references: identical decisions
// (flags, handedness, NaN), tangents within the derived budget (docs/cpu-tangents.md),
// the two compilations of the kernel bit-identical, and a fault test showing that the
// agreement check catches a wrong result. No test here measures time.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gsbump/core/fast_tangents.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>
#include "scene/scene.h"
#include "verify/stability_battery.h"

namespace gsb {
namespace {

bool sameBits(glm::vec4 a, glm::vec4 b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool finite4(glm::vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

// The agreement check: for every corner (or vertex), identical flags and w, NaN where and
// only where the reference has NaN, and |xyz - reference xyz| within its bound (a
// fallback's output is bit-identical, so it passes at any bound). Returns the number of
// entries that fail; `worst` receives the largest difference/bound ratio.
struct Agreement {
  std::size_t failures = 0;
  double worst = 0;    // largest |dT| / bound
  double maxDiff = 0;  // largest |dT|
  std::string first;   // the first failure, for the message
};

Agreement agree(const std::vector<glm::vec4>& fast, const std::vector<glm::vec4>& ref, const std::vector<double>& bound,
                const std::vector<int>* fastFlags = nullptr, const std::vector<int>* refFlags = nullptr) {
  Agreement a;
  const auto fail = [&](std::size_t i, const std::string& why) {
    if (a.failures++ == 0) a.first = "entry " + std::to_string(i) + ": " + why;
  };
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (fastFlags && (*fastFlags)[i] != (*refFlags)[i]) {
      fail(i, "flags " + frameFlagNames((*fastFlags)[i]) + " vs " + frameFlagNames((*refFlags)[i]));
      continue;
    }
    if (sameBits(fast[i], ref[i])) continue;
    if (finite4(fast[i]) != finite4(ref[i])) {
      fail(i, "finite in one output only");
      continue;
    }
    if (fast[i].w != ref[i].w) {
      fail(i, "handedness differs");
      continue;
    }
    const double d = glm::length(glm::dvec3(fast[i]) - glm::dvec3(ref[i]));
    const double ratio = d / bound[i];
    a.worst = std::max(a.worst, ratio);
    a.maxDiff = std::max(a.maxDiff, d);
    if (!(ratio <= 1.0)) fail(i, "|dT| = " + std::to_string(d) + " over its bound " + std::to_string(bound[i]));
  }
  return a;
}

std::vector<double> cornerBounds(const Mesh& m) {
  std::vector<double> b(m.indices.size());
  for (std::size_t t = 0; t < m.triangleCount(); ++t)
    for (int c = 0; c < 3; ++c) b[3 * t + std::size_t(c)] = fastCornerTangentBound(m, t, c);
  return b;
}

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

std::vector<NamedMesh> torusAndSceneMeshes() {
  std::vector<NamedMesh> out;
  for (int tess : {4, 16, 64, 181}) {
    TorusParams p;
    p.tessT = tess;
    p.tessS = 2 * tess;
    out.push_back({"torus-" + std::to_string(tess), makeTorus(p)});
  }
  for (const SceneInfo& i : sceneCatalog()) {
    auto s = buildScene(i.name, {});
    EXPECT_TRUE(s.isOk()) << s.status().message;
    if (!s.isOk()) continue;
    for (std::size_t k = 0; k < s.value().meshes.size(); ++k)
      out.push_back({std::string(i.name) + "#" + std::to_string(k), s.value().meshes[k]});
  }
  return out;
}

TEST(FastTangents, CornerAgreesWithCornerTangentsOnTorusAndScenes) {
  double worst = 0, maxDiff = 0;
  for (const NamedMesh& nm : torusAndSceneMeshes()) {
    std::vector<int> refFlags, fastFlags;
    const std::vector<glm::vec4> ref = cornerTangents(nm.mesh, Formulation::kRobust, nullptr, &refFlags);
    std::vector<glm::vec4> fast(nm.mesh.indices.size());
    fastFlags.assign(fast.size(), -1);
    const FastTangentStats st = fastCornerTangents(nm.mesh, fast, fastFlags);
    const Agreement a = agree(fast, ref, cornerBounds(nm.mesh), &fastFlags, &refFlags);
    EXPECT_EQ(a.failures, 0u) << nm.name << ": " << a.first;
    EXPECT_EQ(st.fastCount + st.fallbackCount, nm.mesh.triangleCount()) << nm.name;
    // Well-conditioned meshes: every triangle takes the fast path.
    EXPECT_EQ(st.fallbackCount, 0u) << nm.name;
    worst = std::max(worst, a.worst);
    maxDiff = std::max(maxDiff, a.maxDiff);
  }
  std::printf("fast per-corner: largest |dT| / bound on the torus and scene meshes = %.3g, largest |dT| = %.3g u\n", worst,
              maxDiff / std::ldexp(1.0, -24));
  // The bound is not vacuous: the worst entry uses the share of it that
  // docs/cpu-tangents.md ("Measured", per corner) reports, 0.151 (three digits, so at
  // least 0.151 less half the last digit); a bound that grew looser would lower it.
  EXPECT_GE(worst, 0.151 - 5e-4) << "the per-corner bound is looser than documented";
}

TEST(FastTangents, VertexAgreesWithSmoothVertexTangentsOnTorusAndScenes) {
  double worst = 0, maxDiff = 0;
  for (const NamedMesh& nm : torusAndSceneMeshes()) {
    const std::vector<glm::vec4> ref = smoothVertexTangents(nm.mesh);
    std::vector<glm::vec4> fast(nm.mesh.vertexCount());
    FastVertexWorkspace work;
    const FastTangentStats st = fastVertexTangents(nm.mesh, fast, work);
    const Agreement a = agree(fast, ref, fastVertexTangentBounds(nm.mesh));
    EXPECT_EQ(a.failures, 0u) << nm.name << ": " << a.first;
    EXPECT_EQ(st.fastCount + st.fallbackCount, nm.mesh.vertexCount()) << nm.name;
    worst = std::max(worst, a.worst);
    maxDiff = std::max(maxDiff, a.maxDiff);
  }
  std::printf("fast per-vertex: largest |dT| / bound on the torus and scene meshes = %.3g, largest |dT| = %.3g u\n", worst,
              maxDiff / std::ldexp(1.0, -24));
  // Likewise per vertex: docs/cpu-tangents.md ("Measured", per vertex) reports 0.094.
  EXPECT_GE(worst, 0.094 - 5e-4) << "the per-vertex bound is looser than documented";
}

TEST(FastTangents, TorusTakesTheFastPathAtEveryVertex) {
  TorusParams p;
  p.tessT = 90;
  p.tessS = 180;
  const Mesh m = makeTorus(p);
  std::vector<glm::vec4> out(m.vertexCount());
  FastVertexWorkspace work;
  const FastTangentStats st = fastVertexTangents(m, out, work);
  EXPECT_EQ(st.fallbackCount, 0u);
}

TEST(FastTangents, StabilityBatteryFlagsAreIdentical) {
  // Every case, the rejected (NaN/Inf) ones included: the fast generator is given them
  // anyway and must decide exactly like cornerTangents.
  int cases = 0;
  for (const StabilityCase& c : stabilityBattery()) {
    ++cases;
    std::vector<int> refFlags, fastFlags;
    const std::vector<glm::vec4> ref = cornerTangents(c.mesh, Formulation::kRobust, nullptr, &refFlags);
    const std::vector<glm::vec4> fast = fastCornerTangents(c.mesh, &fastFlags);
    const Agreement a = agree(fast, ref, cornerBounds(c.mesh), &fastFlags, &refFlags);
    EXPECT_EQ(a.failures, 0u) << c.name << ": " << a.first;
    if (!c.rejected && !c.upRule) {  // upRule: the expectation is the 'tangent = up' rule's
      for (std::size_t i = 0; i < fastFlags.size(); ++i) EXPECT_EQ(fastFlags[i], c.expectedFlags) << c.name;
    }
    for (std::size_t i = 0; i < ref.size(); ++i) {
      if (refFlags[i] != kFlagNone) {
        EXPECT_TRUE(sameBits(fast[i], ref[i])) << c.name << ": a fallback must be the reference's result";
      }
    }
    // Per-vertex: the same w and the same NaN as smoothVertexTangents (naive Lengyel).
    const std::vector<glm::vec4> vref = smoothVertexTangents(c.mesh);
    const std::vector<glm::vec4> vfast = fastVertexTangents(c.mesh);
    const Agreement va = agree(vfast, vref, fastVertexTangentBounds(c.mesh));
    EXPECT_EQ(va.failures, 0u) << c.name << " (per-vertex): " << va.first;
  }
  EXPECT_EQ(cases, int(stabilityBattery().size()));
}

// Random triangles crowded around every decision boundary of the robust formulation
// (UV determinant, area, Gram-Schmidt collapse, handedness sign, scale range, normal
// length), at scales from 2^-70 to 2^70: the flags and w must still be identical.
Mesh boundaryMesh(std::uint32_t seed, int triangles) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 7), expo(-70, 70);
  Mesh m;
  const auto logUni = [&](double lo, double hi) { return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * (uni(rng) * 0.5 + 0.5)); };
  for (int i = 0; i < triangles; ++i) {
    glm::dvec3 p0(uni(rng), uni(rng), uni(rng)), p1(uni(rng), uni(rng), uni(rng)), p2(uni(rng), uni(rng), uni(rng));
    glm::dvec2 w0(uni(rng), uni(rng)), w1(uni(rng), uni(rng)), w2(uni(rng), uni(rng));
    const glm::dvec3 face = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    glm::dvec3 n = face;
    double scale = 1.0, uvScale = 1.0, nScale = 1.0;
    switch (kind(rng)) {
      case 0:  // UV determinant near its relative threshold 2^-18
        w2 = w0 + (w1 - w0) * uni(rng) + glm::dvec2(1, -1) * logUni(1e-8, 1e-4);
        break;
      case 1:  // area near its threshold: a needle
        p2 = p0 + (p1 - p0) * uni(rng) + glm::dvec3(uni(rng), uni(rng), uni(rng)) * logUni(1e-8, 1e-4);
        n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
        break;
      case 2: {  // normal close to dP/ds (collapse test 2^-10)
        const TriangleDerivatives<double> d = lengyelTriangle<double>(p0, p1, p2, w0, w1, w2);
        n = glm::normalize(glm::normalize(d.sdir) + face * logUni(1e-5, 1e-1));
        break;
      }
      case 3: {  // normal nearly in the face plane: the handedness sign is fragile
        const glm::dvec3 inPlane = glm::normalize(p1 - p0);
        n = glm::normalize(inPlane + face * (uni(rng) * logUni(1e-9, 1e-2)));
        break;
      }
      case 4:  // scales outside and around the fast-path range
        scale = std::ldexp(1.0, expo(rng));
        uvScale = std::ldexp(1.0, expo(rng) / 2);
        break;
      case 5:  // normal lengths around the fast-path range
        nScale = std::ldexp(1.0, expo(rng) / 3);
        break;
      case 6:  // a zero normal (face-normal fallback) or a tilted one
        n = uni(rng) < 0 ? glm::dvec3(0) : glm::normalize(face + glm::dvec3(uni(rng), uni(rng), uni(rng)));
        break;
      default:  // ordinary
        break;
    }
    const std::uint32_t base = std::uint32_t(m.positions.size());
    for (const glm::dvec3& p : {p0, p1, p2}) m.positions.push_back(glm::vec3(p * scale));
    for (const glm::dvec2& w : {w0, w1, w2}) m.texcoords.push_back(glm::vec2(w * uvScale));
    for (int k = 0; k < 3; ++k) m.normals.push_back(glm::vec3(n * nScale));
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  return m;
}

TEST(FastTangents, DecisionsAreIdenticalNearEveryBoundary) {
  const std::uint32_t seed = 20261214;
  const Mesh m = boundaryMesh(seed, 200000);
  std::vector<int> refFlags, fastFlags;
  const std::vector<glm::vec4> ref = cornerTangents(m, Formulation::kRobust, nullptr, &refFlags);
  std::vector<glm::vec4> fast(m.indices.size());
  fastFlags.assign(fast.size(), -1);
  const FastTangentStats st = fastCornerTangents(m, fast, fastFlags);
  const Agreement a = agree(fast, ref, cornerBounds(m), &fastFlags, &refFlags);
  EXPECT_EQ(a.failures, 0u) << "seed " << seed << ": " << a.first;
  std::size_t flagged = 0;
  for (int f : refFlags) flagged += f != kFlagNone;
  std::printf("boundary mesh (seed %u): %zu triangles fast, %zu redone, %zu corners flagged; worst |dT|/bound %.3g\n", seed, st.fastCount,
              st.fallbackCount, flagged, a.worst);
  EXPECT_GT(st.fastCount, m.triangleCount() / 4);  // the test exercises the fast path too
  EXPECT_GT(flagged, 1000u);                       // and real fallbacks
  // Per-vertex on the same triangles (every vertex used once).
  const Agreement va = agree(fastVertexTangents(m), smoothVertexTangents(m), fastVertexTangentBounds(m));
  EXPECT_EQ(va.failures, 0u) << "seed " << seed << " (per-vertex): " << va.first;
}

// A boundary mesh whose corners are re-pointed at random to an eighth of its vertices:
// about 24 triangles at each vertex in no particular order, so each per-vertex sum
// depends on its summation order, with fast and redone vertices side by side.
Mesh sharedBoundaryMesh(std::uint32_t seed, int triangles) {
  Mesh m = boundaryMesh(seed, triangles);
  std::mt19937 rng(seed + 1);
  std::uniform_int_distribution<std::uint32_t> pick(0, std::uint32_t(m.vertexCount() / 8 - 1));
  for (std::uint32_t& i : m.indices) i = pick(rng);
  return m;
}

// A torus of tess x 2 tess quads.
Mesh torusOf(int tess) {
  TorusParams p;
  p.tessT = tess;
  p.tessS = 2 * tess;
  return makeTorus(p);
}

// The compilation `isa` against the portable one (the scalar loops: the reference of the
// vector data movement, scatter included) on a torus, a boundary mesh and a shared one:
// the same bits in every tangent and the same flags, per corner and per vertex.
void expectBitIdenticalToPortable(FastIsa isa) {
  const std::vector<Mesh> meshes = {torusOf(50), boundaryMesh(7, 20000), sharedBoundaryMesh(8, 20000)};
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const Mesh& m = meshes[k];
    std::vector<int> fa, fb;
    const std::vector<glm::vec4> a = fastCornerTangents(m, &fa, isa);
    const std::vector<glm::vec4> b = fastCornerTangents(m, &fb, FastIsa::kPortable);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec4)), 0) << fastTangentIsa(isa);
    EXPECT_EQ(fa, fb) << fastTangentIsa(isa);
    const std::vector<glm::vec4> va = fastVertexTangents(m, isa);
    const std::vector<glm::vec4> vb = fastVertexTangents(m, FastIsa::kPortable);
    EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.size() * sizeof(glm::vec4)), 0) << fastTangentIsa(isa) << ", mesh " << k;
  }
}

// Each compilation is tested where the CPU runs it and skipped, saying why, where it does
// not: fastTangentIsa(kAvx512) resolves to "avx2" on an AVX2-only CPU, which the AVX2
// test already covers.
TEST(FastTangents, Avx2CompilationIsBitIdenticalToThePortableOne) {
  std::printf("kernel selected on this CPU: %s\n", fastTangentIsa());
  if (std::string(fastTangentIsa(FastIsa::kAvx2)) != "avx2")
    GTEST_SKIP() << "this CPU (or this build) has no AVX2: FastIsa::kAvx2 resolves to " << fastTangentIsa(FastIsa::kAvx2);
  expectBitIdenticalToPortable(FastIsa::kAvx2);
}

TEST(FastTangents, Avx512CompilationIsBitIdenticalToThePortableOne) {
  if (std::string(fastTangentIsa(FastIsa::kAvx512)) != "avx512")
    GTEST_SKIP() << "this CPU (or this build) lacks AVX-512 F/VL/DQ/BW: FastIsa::kAvx512 resolves to " << fastTangentIsa(FastIsa::kAvx512);
  expectBitIdenticalToPortable(FastIsa::kAvx512);
}

// One workspace through meshes of different sizes, with and without fallbacks, in both
// compilations: every result is bit-identical to one made with a fresh workspace, and the
// workspace is left all zero (each call clears the sums it has read instead of clearing
// the whole workspace first, so a sum or a valence left behind would show here). A
// workspace filled with garbage and marked so is cleared first.
TEST(FastTangents, ReusedWorkspaceGivesTheFreshResult) {
  const std::vector<Mesh> meshes = {torusOf(50), sharedBoundaryMesh(9, 20000), torusOf(20), boundaryMesh(7, 3000), torusOf(50)};
  for (FastIsa isa : {FastIsa::kAuto, FastIsa::kPortable}) {
    FastVertexWorkspace work;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const Mesh& m = meshes[k];
      std::vector<glm::vec4> out(m.vertexCount());
      const FastTangentStats st = fastVertexTangents(m, out, work, isa);
      const std::vector<glm::vec4> fresh = fastVertexTangents(m, isa);
      EXPECT_EQ(std::memcmp(out.data(), fresh.data(), out.size() * sizeof(glm::vec4)), 0) << "mesh " << k << ", " << fastTangentIsa(isa);
      EXPECT_TRUE(work.zero);
      EXPECT_TRUE(std::all_of(work.acc.begin(), work.acc.end(), [](float x) { return std::bit_cast<std::uint32_t>(x) == 0; }));
      EXPECT_TRUE(std::all_of(work.count.begin(), work.count.end(), [](std::uint32_t c) { return c == 0; }));
      if (k == 1) {
        EXPECT_GT(st.fallbackCount, 0u);  // the fallback's scratch is cleared too
      }
    }
    std::fill(work.acc.begin(), work.acc.end(), 1.0f);
    std::fill(work.count.begin(), work.count.end(), 7u);
    work.zero = false;
    std::vector<glm::vec4> out(meshes[0].vertexCount());
    fastVertexTangents(meshes[0], out, work, isa);
    const std::vector<glm::vec4> fresh = fastVertexTangents(meshes[0], isa);
    EXPECT_EQ(std::memcmp(out.data(), fresh.data(), out.size() * sizeof(glm::vec4)), 0) << "garbage workspace, " << fastTangentIsa(isa);
  }
}

// fastCornerTangentsParallel against fastCornerTangents on a boundary mesh (fast path
// and fallbacks mixed) large enough to be split: the same bits, flags and counts for 1 to
// 7 threads. The outputs start as NaN and -1, so a triangle no thread wrote, or one
// written from another triangle's range, shows.
TEST(FastTangents, ParallelCornerIsBitIdenticalForAnyThreadCount) {
  const Mesh m = boundaryMesh(11, 60000);  // 469 blocks: up to 7 ranges of at least 64 blocks
  std::vector<glm::vec4> ref(m.indices.size());
  std::vector<int> refFlags(m.indices.size(), -1);
  const FastTangentStats rs = fastCornerTangents(m, ref, refFlags);
  ASSERT_GT(rs.fallbackCount, 0u);
  for (unsigned threads : {1u, 2u, 3u, 7u}) {
    std::vector<glm::vec4> out(m.indices.size(), glm::vec4(std::numeric_limits<float>::quiet_NaN()));
    std::vector<int> flags(m.indices.size(), -1);
    const FastTangentStats st = fastCornerTangentsParallel(m, out, flags, threads);
    EXPECT_EQ(std::memcmp(out.data(), ref.data(), out.size() * sizeof(glm::vec4)), 0) << threads << " threads";
    EXPECT_EQ(flags, refFlags) << threads << " threads";
    EXPECT_EQ(st.fastCount, rs.fastCount) << threads << " threads";
    EXPECT_EQ(st.fallbackCount, rs.fallbackCount) << threads << " threads";
  }
}

TEST(FastTangents, AgreementCheckCatchesInjectedFaults) {
  // The check above is only worth something if a wrong result fails it. Perturb the fast
  // output of a torus in the ways a broken kernel would and require a failure each time.
  TorusParams p;
  p.tessT = 16;
  p.tessS = 32;
  const Mesh m = makeTorus(p);
  std::vector<int> refFlags, fastFlags;
  const std::vector<glm::vec4> ref = cornerTangents(m, Formulation::kRobust, nullptr, &refFlags);
  const std::vector<glm::vec4> good = fastCornerTangents(m, &fastFlags);
  const std::vector<double> bound = cornerBounds(m);
  ASSERT_EQ(agree(good, ref, bound, &fastFlags, &refFlags).failures, 0u);
  const std::size_t k = 3 * 77 + 1;  // some corner
  struct Fault {
    const char* name;
    void (*apply)(glm::vec4&);
  };
  const Fault faults[] = {
      {"flipped handedness", [](glm::vec4& t) { t.w = -t.w; }},
      {"unnormalised tangent (length 1 + 1e-4)", [](glm::vec4& t) { t = glm::vec4(glm::vec3(t) * 1.0001f, t.w); }},
      {"tangent rotated 1e-4 rad about z",
       [](glm::vec4& t) {
         const float c = std::cos(1e-4f), s = std::sin(1e-4f);
         t = glm::vec4(c * t.x - s * t.y, s * t.x + c * t.y, t.z, t.w);
       }},
      {"negated tangent", [](glm::vec4& t) { t = glm::vec4(-glm::vec3(t), t.w); }},
      {"NaN", [](glm::vec4& t) { t.x = NAN; }},
  };
  for (const Fault& f : faults) {
    std::vector<glm::vec4> bad = good;
    f.apply(bad[k]);
    EXPECT_EQ(agree(bad, ref, bound, &fastFlags, &refFlags).failures, 1u) << f.name;
  }
  std::vector<int> badFlags = fastFlags;
  badFlags[k] = kFlagFromBitangent;
  EXPECT_EQ(agree(good, ref, bound, &badFlags, &refFlags).failures, 1u) << "wrong flag";
  // The budget itself is small here: a torus corner may differ by a few float ulps only.
  EXPECT_LT(bound[k], 1e-5);

  // Per-vertex likewise.
  const std::vector<glm::vec4> vref = smoothVertexTangents(m);
  const std::vector<glm::vec4> vgood = fastVertexTangents(m);
  const std::vector<double> vbound = fastVertexTangentBounds(m);
  ASSERT_EQ(agree(vgood, vref, vbound).failures, 0u);
  for (const Fault& f : faults) {
    std::vector<glm::vec4> bad = vgood;
    f.apply(bad[123]);
    EXPECT_EQ(agree(bad, vref, vbound).failures, 1u) << f.name << " (per-vertex)";
  }
}

TEST(FastTangents, WorkIsPerTriangleAndMemoryIsLinear) {
  // Linearity without a clock: the per-corner result of a mesh made of two meshes is the
  // two results side by side (each triangle is computed from its own data only, in
  // fixed-size blocks), and the per-vertex workspace is 36 bytes per vertex (plus 64 for
  // alignment).
  TorusParams p;
  p.tessT = 20;
  p.tessS = 40;
  Mesh a = makeTorus(p);
  const Mesh b = boundaryMesh(11, 3000);
  const std::vector<glm::vec4> ta = fastCornerTangents(a), tb = fastCornerTangents(b);
  Mesh ab = a;
  appendMesh(ab, b);
  const std::vector<glm::vec4> tab = fastCornerTangents(ab);
  ASSERT_EQ(tab.size(), ta.size() + tb.size());
  EXPECT_EQ(std::memcmp(tab.data(), ta.data(), ta.size() * sizeof(glm::vec4)), 0);
  EXPECT_EQ(std::memcmp(tab.data() + ta.size(), tb.data(), tb.size() * sizeof(glm::vec4)), 0);
  FastVertexWorkspace work;
  std::vector<glm::vec4> out(ab.vertexCount());
  fastVertexTangents(ab, out, work);
  EXPECT_EQ(work.acc.size() * sizeof(float) + work.count.size() * sizeof(std::uint32_t), 36 * ab.vertexCount() + 64);
  EXPECT_LT(fastCornerStagingBytes(), std::size_t(64) * 1024);  // fixed, independent of the mesh
}

TEST(FastTangents, EmptyMeshIsFine) {
  Mesh m;
  EXPECT_TRUE(fastCornerTangents(m).empty());
  EXPECT_TRUE(fastVertexTangents(m).empty());
}

}  // namespace
}  // namespace gsb
