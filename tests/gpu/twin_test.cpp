// The C++ twins against the geometry stage, corner by corner: every frame the GPU
// captured (gs and gs-kilgard, robust and naive) is recomputed by geometryStageTwin in
// float from the same inputs and compared in ulps (docs/equivalence.md, section 9).
// - The stability battery: bit-identical, every variant (kBatteryUlpBound = 0).
// - A seeded random sweep of 20,000 triangles over many orders of magnitude (positions
//   1e-12..1e12, texcoords 1e-6..1e6, normals 1e-20..1e20, near-degenerate ones): the
//   same robust fallback at every corner and finite frames, and the ulp figures printed
//   (recorded in the doc). They are not zero: llvmpipe's inversesqrt is not the
//   correctly rounded 1/sqrt of the twin (GLSL allows it 2 ulp), and Gram-Schmidt
//   amplifies that on ill-conditioned triangles; no ulp bound is asserted there.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#define GSB_TWIN_CAN_FLUSH 1
#endif

#include "core/scene.h"
#include "core/shading.h"
#include "core/stability_battery.h"
#include "geometry_stage_twin.h"
#include "gpu_fixture.h"

namespace gsb {
namespace {

// The naive formulation normalises vectors whose squared components may be subnormal,
// which llvmpipe flushes to zero (its JIT code runs with FTZ and DAZ set); its twin is
// evaluated in the same mode, the SSE control bits FTZ (0x8000) and DAZ (0x0040). The
// robust formulation is written so that flushing changes nothing (safeNormalize's
// scaling), and its twin runs in the CPU's default IEEE mode, keeping subnormals.
class FlushDenormals {
 public:
#ifdef GSB_TWIN_CAN_FLUSH
  explicit FlushDenormals(bool on) : saved_(_mm_getcsr()) {
    if (on) _mm_setcsr(saved_ | 0x8040u);
  }
  ~FlushDenormals() { _mm_setcsr(saved_); }
  static constexpr bool kAvailable = true;

 private:
  unsigned saved_;
#else
  explicit FlushDenormals(bool) {}
  static constexpr bool kAvailable = false;
#endif
};

// docs/equivalence.md, section 9: on the battery's triangles llvmpipe's inversesqrt and
// the twin's 1/sqrt agree, and nothing else is evaluated differently (no contraction,
// IEEE division), so the frames are equal to the bit. Not a tolerance: any reordering,
// contraction or other reciprocal square root shows up as a nonzero distance.
constexpr double kBatteryUlpBound = 0;

struct TwinStats {
  std::size_t corners = 0, compared = 0, identical = 0;
  std::size_t flagMismatches = 0, finiteMismatches = 0, skippedNonFinite = 0;
  double maxUlp = 0;
  std::string worst;  // where maxUlp was seen
};

const char* variantName(bool kilgard, bool naive) {
  return kilgard ? (naive ? "gs-kilgard naive" : "gs-kilgard robust") : (naive ? "gs naive" : "gs robust");
}

bool finiteCorner(glm::vec3 t, glm::vec3 b, glm::vec3 n, glm::vec3 v) {
  return allFinite(t) && allFinite(b) && allFinite(n) && allFinite(v);
}

// Captures `mesh` on one variant and compares each corner with its twin. `fault`
// perturbs one twin step.
void compareTwin(Renderer& renderer, const Mesh& mesh, const std::string& name, bool kilgard, bool naive, TwinStats& st,
                 TwinFault fault = TwinFault::kNone) {
  const Scene s = makeCaseScene(name, mesh, false);
  SetupOptions setup;
  setup.formulation = naive ? Formulation::kNaive : Formulation::kRobust;
  auto cap = renderer.captureFrames(s, kilgard ? Path::kGsKilgard : Path::kGs, setup);
  ASSERT_TRUE(cap.isOk()) << name << ": " << cap.status().message;
  ASSERT_EQ(cap.value()[0].size(), mesh.indices.size()) << name;
  const glm::vec3 eye = objectSpacePoints(s, s.draws[0]).eye;
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    TwinInputs in;
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.indices[3 * tri + std::size_t(c)];
      in.p[std::size_t(c)] = mesh.positions[v], in.n[std::size_t(c)] = mesh.normals[v], in.uv[std::size_t(c)] = mesh.texcoords[v];
    }
    in.eye = eye;
    for (int c = 0; c < 3; ++c) {
      ++st.corners;
      const CapturedCorner& g = cap.value()[0][3 * tri + std::size_t(c)];
      TwinCorner w;
      {
        const FlushDenormals mode(naive);
        w = geometryStageTwin(in, c, kilgard, naive, fault);
      }
      if (!naive && g.flags != w.flags) ++st.flagMismatches;
      const bool gpuFinite = finiteCorner(g.t, g.b, g.n, g.viewTs), twinFinite = finiteCorner(w.t, w.b, w.n, w.viewTs);
      if (gpuFinite != twinFinite) ++st.finiteMismatches;
      if (!gpuFinite || !twinFinite) {
        ++st.skippedNonFinite;
        continue;
      }
      ++st.compared;
      const double d = std::max({ulpDistance(g.t, w.t), ulpDistance(g.b, w.b), ulpDistance(g.n, w.n), ulpDistance(g.viewTs, w.viewTs)});
      if (d == 0 && g.t == w.t && g.b == w.b && g.n == w.n && g.viewTs == w.viewTs) ++st.identical;
      if (d > st.maxUlp) {
        st.maxUlp = d;
        st.worst = name + " triangle " + std::to_string(tri) + " corner " + std::to_string(c);
      }
    }
  }
}

// Uniform in [0, 1) from the generator's bits alone (std:: distributions differ between
// standard libraries; this sweep is the same everywhere).
double unit(std::mt19937_64& r) { return double(r() >> 11) * 0x1p-53; }
double signedUnit(std::mt19937_64& r) { return 2 * unit(r) - 1; }
double decades(std::mt19937_64& r, int lo, int hi) { return std::pow(10.0, lo + (hi - lo) * unit(r)); }
glm::dvec3 randomVec(std::mt19937_64& r) { return {signedUnit(r), signedUnit(r), signedUnit(r)}; }

// `count` independent triangles: positions at scales 1e-12..1e12 (a quarter far from
// the origin), texcoords at scales 1e-6..1e6 (a quarter offset by up to 1e5, tiled),
// normals of length 1e-20..1e20 (some zero, some along the face normal), and an eighth
// each of nearly collinear positions and of nearly collinear texcoords.
Mesh randomSweep(std::uint64_t seed, std::size_t count) {
  std::mt19937_64 r(seed);
  Mesh m;
  for (std::size_t i = 0; i < count; ++i) {
    const double s = decades(r, -12, 12);
    const glm::dvec3 offset = unit(r) < 0.25 ? randomVec(r) * s * decades(r, 0, 6) : glm::dvec3(0);
    glm::dvec3 p[3] = {offset + s * randomVec(r), offset + s * randomVec(r), offset + s * randomVec(r)};
    if (unit(r) < 0.125) p[2] = p[0] + unit(r) * (p[1] - p[0]) + s * decades(r, -9, -3) * randomVec(r);
    const double us = decades(r, -6, 6);
    const glm::dvec2 uoff = unit(r) < 0.25 ? glm::dvec2(signedUnit(r), signedUnit(r)) * decades(r, 0, 5) : glm::dvec2(0);
    glm::dvec2 uv[3];
    for (glm::dvec2& w : uv) w = uoff + us * glm::dvec2(signedUnit(r), signedUnit(r));
    if (unit(r) < 0.125) uv[2] = uv[0] + unit(r) * (uv[1] - uv[0]) + us * decades(r, -9, -4) * glm::dvec2(signedUnit(r), signedUnit(r));
    const glm::dvec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
    for (int c = 0; c < 3; ++c) {
      const double kind = unit(r);
      glm::dvec3 n = randomVec(r) * decades(r, -20, 20);
      if (kind < 0.05) n = glm::dvec3(0);
      else if (kind < 0.25 && glm::length(face) > 0) n = glm::normalize(face) + 1e-3 * randomVec(r);
      m.positions.push_back(glm::vec3(p[c]));
      m.normals.push_back(glm::vec3(n));
      m.texcoords.push_back(glm::vec2(uv[c]));
      m.indices.push_back(std::uint32_t(m.positions.size() - 1));
    }
  }
  return m;
}

constexpr std::uint64_t kSweepSeed = 20070125;  // fixed: the same triangles on every run
constexpr std::size_t kSweepTriangles = 20000;

void report(const char* what, bool kilgard, bool naive, const TwinStats& st) {
  std::printf("twin %s %s: %zu corners, %zu compared, %zu bit-identical, max %.3g ulp%s%s\n", what, variantName(kilgard, naive), st.corners,
              st.compared, st.identical, st.maxUlp, st.worst.empty() ? "" : " at ", st.worst.c_str());
}

// What every comparison must show, whatever the ulps: the same robust fallback at every
// corner, and frames finite exactly where the twin's are (robust: everywhere).
void expectSameDecisions(const TwinStats& st, bool kilgard, bool naive, const char* what) {
  const std::string v = std::string(what) + ", " + variantName(kilgard, naive);
  EXPECT_EQ(st.flagMismatches, 0u) << v;
  if (!naive) {
    EXPECT_EQ(st.finiteMismatches, 0u) << v;
    EXPECT_EQ(st.skippedNonFinite, 0u) << v << ": the robust formulation is finite for finite input";
  }
  EXPECT_GT(st.compared, st.corners / 2) << v << ": most corners must be compared";
}

TEST_F(GpuTest, TwinsMatchTheGeometryStageOverTheStabilityBattery) {
  for (bool kilgard : {false, true})
    for (bool naive : {false, true}) {
      if (naive && !FlushDenormals::kAvailable) continue;  // no way to run the twin in the GPU's flush mode here
      TwinStats st;
      for (const StabilityCase& c : stabilityBattery()) {
        if (c.rejected) continue;  // refused on load: no frame is built
        compareTwin(*renderer_, c.mesh, c.name, kilgard, naive, st);
      }
      report("battery", kilgard, naive, st);
      expectSameDecisions(st, kilgard, naive, "battery");
      EXPECT_LE(st.maxUlp, kBatteryUlpBound) << variantName(kilgard, naive) << ": worst at " << st.worst;
      EXPECT_EQ(st.identical, st.compared) << variantName(kilgard, naive);
    }
}

TEST_F(GpuTest, TwinsMatchTheGeometryStageOverARandomSweep) {
  const Mesh sweep = randomSweep(kSweepSeed, kSweepTriangles);
  for (bool kilgard : {false, true})
    for (bool naive : {false, true}) {
      if (naive && !FlushDenormals::kAvailable) continue;  // no way to run the twin in the GPU's flush mode here
      TwinStats st;
      compareTwin(*renderer_, sweep, "random-sweep", kilgard, naive, st);
      report("sweep", kilgard, naive, st);
      expectSameDecisions(st, kilgard, naive, "sweep");
      EXPECT_GT(st.identical, st.compared / 10) << variantName(kilgard, naive) << ": bit-identical corners must remain common";
    }
}

// One twin step changed by the smallest amount (T's x one ulp up): on the battery, where
// the twins are bit-identical, the comparison must see it for every variant.
TEST_F(GpuTest, APerturbedTwinStepIsCaught) {
  for (bool kilgard : {false, true})
    for (bool naive : {false, true}) {
      if (naive && !FlushDenormals::kAvailable) continue;
      TwinStats st;
      for (const StabilityCase& c : stabilityBattery())
        if (!c.rejected) compareTwin(*renderer_, c.mesh, c.name, kilgard, naive, st, TwinFault::kTangentOneUlp);
      report("battery, tangent one ulp up", kilgard, naive, st);
      EXPECT_GT(st.maxUlp, kBatteryUlpBound) << variantName(kilgard, naive);
      EXPECT_EQ(st.identical, 0u) << variantName(kilgard, naive);
    }
}

}  // namespace
}  // namespace gsb
