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

#include "geometry_stage_twin.h"
#include "gpu_fixture.h"
#include "random_sweep.h"
#include "scene/scene.h"
#include "verify/shading.h"
#include "verify/stability_battery.h"

namespace gsb {
namespace {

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
