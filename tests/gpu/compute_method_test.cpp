// The compute method (shaders/tangent_setup.comp): its frames are gs's to the bit, what it
// draws is what it captured, its images pass compare against cpu and gs at gs:cpu's
// budget, and its setup runs once and again exactly when the geometry changes.
// - Frames: the compute stage's capture record against the geometry stage's transform
//   feedback, every field, 0 ulp and the same flags, on the stability battery, a random
//   sweep and displaced and placed scenes (docs/equivalence.md, "The compute method").
//   A one-ulp change or one flag bit in one corner is seen by the same comparison.
// - Staleness: a draw after the displacement changed equals a fresh prepare to the bit;
//   with the setup kept from rerunning (SetupOptions::computeOnce) it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include <gsbump/core/placement.h>
#include "check/comparison.h"
#include "geometry_stage_twin.h"
#include "gpu_fixture.h"
#include "random_sweep.h"
#include "verify/shading.h"
#include "verify/stability_battery.h"

namespace gsb {
namespace {

bool sameBits(glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Corners whose capture differs from the other's in any bit of any field, or in its flags.
struct FrameDiff {
  std::size_t corners = 0, differing = 0, flagDiffering = 0;
  std::size_t flushSensitive = 0, flushSensitiveDiffering = 0;  // naive: left out of `differing` (see below)
  std::string first;                                            // where the first difference is
};

// `flushSensitive` (may be empty): corners left out, counted apart.
void diffFrames(const std::vector<CapturedCorner>& a, const std::vector<CapturedCorner>& b, int lights, const std::string& what,
                FrameDiff& out, const std::vector<bool>& flushSensitive = {}) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t c = 0; c < a.size(); ++c) {
    ++out.corners;
    if (c < flushSensitive.size() && flushSensitive[c]) {
      ++out.flushSensitive;
      out.flushSensitiveDiffering += sameBits(a[c].t, b[c].t) && sameBits(a[c].b, b[c].b) && sameBits(a[c].n, b[c].n) ? 0 : 1;
      continue;
    }
    bool same = sameBits(a[c].t, b[c].t) && sameBits(a[c].b, b[c].b) && sameBits(a[c].n, b[c].n) && sameBits(a[c].viewTs, b[c].viewTs) &&
                sameBits(a[c].position, b[c].position);
    for (int k = 0; k < lights; ++k) same = same && sameBits(a[c].lightTs[std::size_t(k)], b[c].lightTs[std::size_t(k)]);
    if (a[c].flags != b[c].flags) ++out.flagDiffering;
    if (!same || a[c].flags != b[c].flags) {
      if (!out.differing++) out.first = what + " corner " + std::to_string(c);
    }
  }
}

using Captures = std::vector<std::vector<CapturedCorner>>;

Captures capture(Renderer& r, const Scene& s, Path p, Formulation f) {
  SetupOptions o;
  o.formulation = f;
  auto cap = r.captureFrames(s, p, o);
  EXPECT_TRUE(cap.isOk()) << s.name << " " << pathName(p) << ": " << cap.status().message;
  return cap.isOk() ? cap.value() : Captures{};
}

bool sameTwin(const TwinCorner& a, const TwinCorner& b) {
  return sameBits(a.t, b.t) && sameBits(a.b, b.b) && sameBits(a.n, b.n) && sameBits(a.viewTs, b.viewTs);
}

// The corners of a one-draw scene whose naive frame depends on whether subnormals are
// flushed: the C++ twin gives different bits in the two modes. llvmpipe's geometry stage
// flushes them and its compute stage keeps them (GLSL allows either), so only there may
// the naive frames differ. The robust formulation is written not to depend on it (no
// corner is left out for it).
std::vector<bool> flushSensitiveCorners(const Scene& s) {
  const Mesh& mesh = s.meshes[0];
  std::vector<bool> out(mesh.indices.size());
  TwinInputs in;
  in.eye = objectSpacePoints(s, s.draws[0]).eye;
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.indices[3 * tri + c];
      in.p[c] = mesh.positions[v], in.n[c] = mesh.normals[v], in.uv[c] = mesh.texcoords[v];
    }
    for (int c = 0; c < 3; ++c) {
      TwinCorner flushed, ieee = geometryStageTwin(in, c, false, true);
      {
        const FlushDenormals mode(true);
        flushed = geometryStageTwin(in, c, false, true);
      }
      out[3 * tri + std::size_t(c)] = !sameTwin(flushed, ieee);
    }
  }
  return out;
}

// Compute's captured frames against gs's on `s`, and what compute draws (its corner
// buffers, read back) against what it captured. Naive (one-draw scenes only): the
// flush-sensitive corners are counted apart.
void compareWithGs(Renderer& r, const Scene& s, Formulation f, FrameDiff& diff) {
  const Captures gs = capture(r, s, Path::kGs, f), cs = capture(r, s, Path::kCompute, f);
  ASSERT_EQ(gs.size(), cs.size()) << s.name;
  const std::vector<bool> sensitive = f == Formulation::kNaive ? flushSensitiveCorners(s) : std::vector<bool>{};
  for (std::size_t d = 0; d < gs.size(); ++d)
    diffFrames(cs[d], gs[d], int(s.lights.size()), s.name + " draw " + std::to_string(d), diff, sensitive);
  SetupOptions o;
  o.formulation = f;
  auto pass = r.prepare(s, Path::kCompute, 8, 8, o);
  ASSERT_TRUE(pass.isOk()) << pass.status().message;
  for (std::size_t d = 0; d < cs.size(); ++d) {
    const std::vector<ComputedCorner> drawn = pass.value()->computedCorners(d);
    ASSERT_EQ(drawn.size(), cs[d].size()) << s.name;
    std::size_t bad = 0;
    for (std::size_t c = 0; c < drawn.size(); ++c) {
      const Vertex& v = drawn[c].vertex;
      const bool same = sameBits(v.position, cs[d][c].position) && sameBits(v.normal, cs[d][c].n) &&
                        sameBits(glm::vec3(v.tangent), cs[d][c].t) && drawn[c].flags == cs[d][c].flags;
      bad += same ? 0 : 1;
    }
    EXPECT_EQ(bad, 0u) << s.name << " draw " << d << ": the drawn buffer is not what the setup captured";
  }
}

const char* formulationName(Formulation f) { return f == Formulation::kNaive ? "naive" : "robust"; }

void report(const char* what, Formulation f, const FrameDiff& d) {
  std::printf("compute vs gs, %s, %s: %zu corners, %zu differing; flush-sensitive: %zu (%zu of them differing)\n", what, formulationName(f),
              d.corners, d.differing, d.flushSensitive, d.flushSensitiveDiffering);
}

// Whether the naive formulation can run here: its flush-sensitive corners need the twin
// in flush mode (x86 only).
bool formulationTestable(Formulation f) { return f == Formulation::kRobust || FlushDenormals::kAvailable; }

TEST_F(GpuTest, ComputeFramesAreGsFramesOverTheStabilityBattery) {
  for (Formulation f : {Formulation::kRobust, Formulation::kNaive}) {
    if (!formulationTestable(f)) continue;
    FrameDiff diff;
    for (const StabilityCase& c : stabilityBattery())
      if (!c.rejected) compareWithGs(*renderer_, makeCaseScene(c.name, c.mesh, false), f, diff);
    report("battery", f, diff);
    EXPECT_GT(diff.corners, 0u);
    EXPECT_EQ(diff.differing, 0u) << formulationName(f) << ": first at " << diff.first;
    EXPECT_EQ(diff.flagDiffering, 0u) << formulationName(f);
    if (f == Formulation::kRobust) EXPECT_EQ(diff.flushSensitive, 0u);
    else EXPECT_LT(diff.flushSensitive, diff.corners / 10) << "most naive corners must be compared";
  }
}

TEST_F(GpuTest, ComputeFramesAreGsFramesOverARandomSweep) {
  const Mesh sweep = randomSweep(kSweepSeed, kSweepTriangles);
  for (Formulation f : {Formulation::kRobust, Formulation::kNaive}) {
    if (!formulationTestable(f)) continue;
    FrameDiff diff;
    compareWithGs(*renderer_, makeCaseScene("random-sweep", sweep, false), f, diff);
    report("sweep", f, diff);
    EXPECT_EQ(diff.corners, 3 * kSweepTriangles);
    EXPECT_EQ(diff.differing, 0u) << formulationName(f) << ": first at " << diff.first;
    EXPECT_EQ(diff.flagDiffering, 0u) << formulationName(f);
    if (f == Formulation::kRobust) EXPECT_EQ(diff.flushSensitive, 0u);
    else EXPECT_LT(diff.flushSensitive, diff.corners / 10) << "most naive corners must be compared";
  }
}

Scene placedScene(Scene s) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -0.2f, 0.1f));
  m = glm::rotate(m, 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  m = glm::scale(m, glm::vec3(1.3f, 0.6f, 0.9f));
  for (Draw& d : s.draws) d.placement = m;
  s.features |= kFeaturePlacement;
  return s;
}

SceneOptions displaced(float amount) {
  SceneOptions o;
  o.displace = amount;
  o.tess = glm::ivec2(37, 23);
  return o;
}

TEST_F(GpuTest, ComputeFramesAreGsFramesOnDisplacedAndPlacedScenes) {
  const Scene scenes[] = {scene("brick-wall", displaced(0.07f)), scene("torus", displaced(0.05f)), placedScene(scene("instances")),
                          placedScene(scene("torus"))};
  for (const Scene& s : scenes) {
    FrameDiff diff;
    compareWithGs(*renderer_, s, Formulation::kRobust, diff);
    EXPECT_GT(diff.corners, 0u) << s.name;
    EXPECT_EQ(diff.differing, 0u) << s.name << ": first at " << diff.first;
  }
}

// The comparison above sees the smallest change: one ulp of one component, or one flag
// bit, in one corner of the battery.
TEST_F(GpuTest, AOneUlpOrFlagChangeInComputeFramesIsCaught) {
  const std::vector<StabilityCase> battery = stabilityBattery();
  const StabilityCase& c = battery.front();
  const Scene s = makeCaseScene(c.name, c.mesh, false);
  const Captures gs = capture(*renderer_, s, Path::kGs, Formulation::kRobust);
  Captures cs = capture(*renderer_, s, Path::kCompute, Formulation::kRobust);
  ASSERT_FALSE(cs.empty());
  ASSERT_FALSE(cs[0].empty());
  FrameDiff clean;
  diffFrames(cs[0], gs[0], int(s.lights.size()), "clean", clean);
  ASSERT_EQ(clean.differing, 0u);
  Captures ulp = cs;
  ulp[0][1].b.y = std::nextafter(ulp[0][1].b.y, INFINITY);
  FrameDiff u;
  diffFrames(ulp[0], gs[0], int(s.lights.size()), "one ulp", u);
  EXPECT_EQ(u.differing, 1u);
  Captures flag = cs;
  flag[0][2].flags ^= kFlagFaceNormal;
  FrameDiff fl;
  diffFrames(flag[0], gs[0], int(s.lights.size()), "one flag", fl);
  EXPECT_EQ(fl.differing, 1u);
  EXPECT_EQ(fl.flagDiffering, 1u);
}

void expectPairPasses(const ComparisonReport& r, Path a, Path b) {
  for (const PairResult& p : r.pairs)
    if (p.a == a && p.b == b) {
      EXPECT_TRUE(p.expectEqual) << r.scene;
      EXPECT_TRUE(p.pass()) << r.scene << " " << pathName(a) << ":" << pathName(b) << ": " << p.judged.why();
      EXPECT_STREQ(p.budgetName, "pixel pair") << r.scene << ": the per-pixel pair budget applies, as to gs:cpu";
      return;
    }
  ADD_FAILURE() << r.scene << ": no pair " << pathName(a) << ":" << pathName(b);
}

// compute:cpu and compute:gs at the budget compare derives for gs:cpu, and the frame,
// pixel and reference checks of a captured method.
TEST_F(GpuTest, ComputeRendersPassCompareAgainstCpuAndGs) {
  const Scene scenes[] = {scene("brick-wall"), scene("sheared"), scene("torus"), scene("brick-wall", displaced(0.05f))};
  for (const Scene& s : scenes) {
    auto r = runComparison(*renderer_, s, 96, 96);
    ASSERT_TRUE(r.isOk()) << r.status().message;
    expectPairPasses(r.value(), Path::kCompute, Path::kCpu);
    expectPairPasses(r.value(), Path::kCompute, Path::kGs);
    for (const char* check : {"frames:compute", "pixels:compute:cpu", "pixels:compute:gs"}) {
      const BudgetCheck* c = findCheck(r.value(), check);
      ASSERT_NE(c, nullptr) << s.name << " " << check;
      EXPECT_TRUE(c->pass()) << s.name << " " << check << ": " << c->maxErrorOverBudget();
    }
    EXPECT_TRUE(r->pass()) << s.name;
  }
}

std::size_t differingFloats(const ImageF& a, const ImageF& b) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.data.size(); ++k) n += std::memcmp(&a.data[k], &b.data[k], sizeof(float)) ? 1 : 0;
  return n;
}

// Once per draw when prepared, never again while nothing changes, again after the
// displacement amount or its height map changes: the frame then equals a fresh
// prepare's to the bit. With the rerun suppressed (the stale-buffer fault) the same
// check fails.
TEST_F(GpuTest, ComputeSetupRerunsExactlyWhenTheDisplacementChanges) {
  for (bool stale : {false, true}) {
    Scene s = scene("brick-wall", displaced(0.05f));
    SetupOptions o;
    o.computeOnce = stale;
    auto pass = renderer_->prepare(s, Path::kCompute, 96, 96, o);
    ASSERT_TRUE(pass.isOk()) << pass.status().message;
    PreparedPass& p = *pass.value();
    const std::size_t draws = s.draws.size();
    EXPECT_EQ(p.computeRuns(), draws);
    for (int k = 0; k < 3; ++k) p.draw();
    EXPECT_EQ(p.computeRuns(), draws) << "the setup reran with nothing changed";
    const ImageF before = p.read();
    s.displacement->amount = 0.09f;  // the prepared pass points at `s`
    p.draw();
    EXPECT_EQ(p.computeRuns(), stale ? draws : 2 * draws);
    const ImageF after = p.read();
    auto fresh = renderer_->prepare(s, Path::kCompute, 96, 96);
    ASSERT_TRUE(fresh.isOk()) << fresh.status().message;
    fresh.value()->draw();
    const ImageF expected = fresh.value()->read();
    EXPECT_GT(differingFloats(before, expected), 100u) << "the change must show in the image";
    bool buffersEqual = true;
    for (std::size_t d = 0; d < draws; ++d) {
      const std::vector<ComputedCorner> a = p.computedCorners(d), b = fresh.value()->computedCorners(d);
      buffersEqual = buffersEqual && a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(ComputedCorner)) == 0;
    }
    if (stale) {  // the fault: the stale buffer is drawn, and both checks see it
      EXPECT_GT(differingFloats(after, expected), 100u);
      EXPECT_FALSE(buffersEqual);
      continue;
    }
    EXPECT_EQ(differingFloats(after, expected), 0u);
    EXPECT_TRUE(buffersEqual);
    // Another height map: the setup reruns with it uploaded.
    auto flipped = std::make_shared<ImageF>(*s.displacement->height);
    for (float& h : flipped->data) h = 1.0f - h;
    s.displacement->height = flipped;
    p.draw();
    EXPECT_EQ(p.computeRuns(), 3 * draws);
    auto fresh2 = renderer_->prepare(s, Path::kCompute, 96, 96);
    ASSERT_TRUE(fresh2.isOk()) << fresh2.status().message;
    fresh2.value()->draw();
    EXPECT_GT(differingFloats(after, fresh2.value()->read()), 100u) << "the new height map must show";
    EXPECT_EQ(differingFloats(p.read(), fresh2.value()->read()), 0u);
  }
}

}  // namespace
}  // namespace gsb
