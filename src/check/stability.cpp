#include "check/stability.h"

#include <gsbump/core/frame_kernel.h>

#include <algorithm>
#include <cmath>

#include <gsbump/core/height_map.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/up_frame.h>
#include "verify/frame_check.h"
#include "verify/shading.h"

namespace gsb {
namespace {

constexpr int kSize = 64;

bool finite3(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::size_t nonFinitePixels(const ImageF& img) {
  std::size_t n = 0;
  for (std::size_t p = 0; p < img.data.size() / 4; ++p)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(img.data[4 * p + std::size_t(c)])) {
        ++n;
        break;
      }
  return n;
}

// Largest chord angle 2*asin(|a - b| / 2) between two frames' rows, in degrees: the
// angle for unit vectors, and also counts a wrong length (a zero T reads as 60 degrees).
// NaN when either is not finite.
double frameAngle(glm::dvec3 t, glm::dvec3 b, glm::dvec3 n, const ReferenceCorner& r) {
  if (!finite3(t) || !finite3(b) || !finite3(n) || !finite3(r.t) || !finite3(r.b) || !finite3(r.n)) return NAN;
  const auto chord = [](glm::dvec3 x, glm::dvec3 y) {
    return 2.0 * std::asin(std::min(1.0, glm::length(x - y) / 2.0)) * 180.0 / 3.14159265358979323846;
  };
  return std::max({chord(t, r.t), chord(b, r.b), chord(n, r.n)});
}

// Robust frame in double from the intended (unrounded) geometry, against the one from
// the float inputs: what input rounding alone costs (the tangent row, in `convention`).
double inputError(const StabilityCase& c, const std::vector<ReferenceCorner>& ref, FrameConvention convention) {
  double worst = 0;
  for (std::size_t tri = 0; tri < c.mesh.triangleCount(); ++tri) {
    const auto P = [&](int k) { return c.intendedPositions[c.mesh.indices[3 * tri + std::size_t(k)]]; };
    const auto W = [&](int k) { return c.intendedTexcoords[c.mesh.indices[3 * tri + std::size_t(k)]]; };
    const FrameKernel& kernel = *frameKernelOf(convention);
    const KernelTriangle<double> kt = kernel.triangle<double>(Formulation::kRobust, P(0), P(1), P(2), W(0), W(1), W(2));
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 n(c.mesh.normals[c.mesh.indices[3 * tri + std::size_t(k)]]);
      const glm::dvec3 t = kernel.corner<double>(n, kt).rows.t;
      const ReferenceCorner& r = ref[3 * tri + std::size_t(k)];
      worst = std::max(worst, angleDegrees(t, r.t));
    }
  }
  return worst;
}

// Kilgard's C++ twin in float (the geometry stage's arithmetic) from the float inputs:
// rows and flags per corner, robust or as published.
struct FloatKilgardCorner {
  glm::vec3 t, b, n;
  int flags = 0;
};
std::vector<FloatKilgardCorner> floatKilgardTwin(const Mesh& m, Formulation f) {
  std::vector<FloatKilgardCorner> out(m.indices.size());
  for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
    const auto v = [&](int k) { return m.indices[3 * tri + std::size_t(k)]; };
    const glm::vec3 p0 = m.positions[v(0)], p1 = m.positions[v(1)], p2 = m.positions[v(2)];
    const glm::vec2 w0 = m.texcoords[v(0)], w1 = m.texcoords[v(1)], w2 = m.texcoords[v(2)];
    const RobustTriangle<float> rt = robustTriangle<float>(p0, p1, p2, w0, w1, w2);
    const KilgardGradients<float> g = kilgardGradients<float>(p0, p1, p2, w0, w1, w2);
    for (int k = 0; k < 3; ++k) {
      FloatKilgardCorner& o = out[3 * tri + std::size_t(k)];
      if (f == Formulation::kRobust) {
        const RobustKilgardCorner<float> kc = robustKilgardFrame<float>(m.normals[v(k)], rt);
        o = {kc.rows.t, kc.rows.b, kc.rows.n, kc.flags};
      } else {
        const FrameRows<float> r = kilgardFrame<float>(normalizeMirror<float>(m.normals[v(k)]), g.cn, g.dn);
        o = {r.t, r.b, r.n, 0};
      }
    }
  }
  return out;
}

std::size_t changedPixels(const ImageF& a, const ImageF& b) {
  std::size_t n = 0;
  for (std::size_t p = 0; p < a.data.size() / 4; ++p) {
    bool changed = false;
    for (int c = 0; c < 3; ++c) {
      const float x = a.data[4 * p + std::size_t(c)], y = b.data[4 * p + std::size_t(c)];
      changed = changed || !(std::abs(x - y) <= 1.0f / 255.0f);
    }
    n += changed ? 1 : 0;
  }
  return n;
}

std::string naiveVerdict(const StabilityRow& r) {
  if (r.nanFramesGs || r.nanFramesCpu || r.nanPixelsGs || r.nanPixelsCpu || std::isnan(r.gsErrorDeg) || std::isnan(r.cpuErrorDeg))
    return "nan";
  // Finite but not the robust picture: where the robust formulation falls back, the naive
  // one shades an ill-conditioned frame ("differs"); elsewhere its float32 evaluation
  // itself broke ("wrong").
  if (r.gsErrorDeg > 1.0 || r.cpuErrorDeg > 1.0 || r.changedPixelsGs || r.changedPixelsCpu)
    return r.expectedFlags != kFlagNone ? "differs" : "wrong";
  return "ok";
}

StabilityRow tangentUpRow(const StabilityCase& c, Formulation f) {
  StabilityRow r;
  r.caseName = c.name, r.what = c.what, r.path = Path::kCpuUp, r.formulation = f, r.expectedFlags = c.expectedFlags;
  for (const glm::vec3& nv : c.mesh.normals) {
    int flags = 0;
    const glm::dvec3 n = glm::normalize(glm::dvec3(nv));
    const glm::dvec3 t = f == Formulation::kRobust ? upTangent<double>(n, flags) : upTangentNaive(n);
    if (!finite3(t)) ++r.nanFramesCpu;
    r.cpuFlags = (r.cpuFlags < 0 ? 0 : r.cpuFlags) | flags;
  }
  r.note = f == Formulation::kRobust ? "cpu-up's rule (core/up_frame.h)" : "the slide as written";
  if (f == Formulation::kRobust) {
    r.pass = r.nanFramesCpu == 0 && r.cpuFlags == c.expectedFlags;
    r.verdict = r.pass ? "pass" : "FAIL";
  } else {
    r.verdict = naiveVerdict(r);
  }
  return r;
}

// The CPU reference shading at a texel corner of the zero-texel map, where bilinear
// filtering gives exactly (0.5, 0.5, 0.5): n = 0.
std::size_t zeroTexelCpuNaNs(bool naive) {
  const glm::dvec3 n = glm::dvec3(127.5 / 255.0) * 2.0 - 1.0;
  std::array<glm::dvec3, kMaxLights> l{glm::dvec3(0.3, 0.2, 1.0)}, c{glm::dvec3(1.0)};
  const glm::dvec3 s = shadeTangentSpace<double>(n, glm::dvec3(0.5), {0.1, 0.2, 1.0}, l, c, 1, 0.1, glm::dvec3(0.35), 32.0, true, naive);
  return finite3(s) ? 0 : 1;
}

// expectedFlags of the --mesh case: decided by the CPU twin, compared corner by corner.
constexpr int kUserMeshFlags = -2;

// A corner's frame from the CPU side of a row (the cpu path, or gs-kilgard's float twin).
struct CornerFrame {
  glm::dvec3 t, b, n;
  int flags = 0;
};

// The gs and cpu columns of `r` over the corners (errors against `ref`, NaN frames, OR of
// the flags, whether every corner took the same flags); returns how many corners took
// different fallbacks on the two sides. Corners past the shorter list are left out (the
// verdict reports a count mismatch).
std::size_t compareCorners(StabilityRow& r, const std::vector<CapturedCorner>& g, const std::vector<CornerFrame>& cpu,
                           const std::vector<ReferenceCorner>& ref) {
  r.gsFlags = r.cpuFlags = 0;
  std::size_t flagMismatches = 0;
  for (std::size_t i = 0; i < g.size() && i < cpu.size(); ++i) {
    flagMismatches += g[i].flags != cpu[i].flags ? 1 : 0;
    const double eg = frameAngle(glm::dvec3(g[i].t), glm::dvec3(g[i].b), glm::dvec3(g[i].n), ref[i]);
    const double ec = frameAngle(cpu[i].t, cpu[i].b, cpu[i].n, ref[i]);
    if (std::isnan(eg)) ++r.nanFramesGs;
    else r.gsErrorDeg = std::max(r.gsErrorDeg, eg);
    if (std::isnan(ec)) ++r.nanFramesCpu;
    else r.cpuErrorDeg = std::max(r.cpuErrorDeg, ec);
    r.gsFlags |= g[i].flags;
    r.cpuFlags |= cpu[i].flags;
    r.flagsUniform = r.flagsUniform && g[i].flags == g[0].flags && cpu[i].flags == cpu[0].flags;
  }
  return flagMismatches;
}

// What a row's verdict is decided from, beyond the row itself.
struct RowEvidence {
  const char* gsName;                      // "gs", "gs-kilgard"
  const char* cpuName;                     // "cpu", "twin": in "fallback gs ..., cpu ..."
  const char* cpuPhrase;                   // "cpu", "its twin": in "where gs and cpu took"
  std::size_t captured = 0, expected = 0;  // corners from the geometry stage and on the CPU side
  std::size_t flagMismatches = 0;
  bool userMesh = false;
  int caseFlags = 0;                        // the case's expected flags
  const FrameCheckReport* check = nullptr;  // robust rows only
};

// Robust rows pass when the corner counts match, the fallbacks are the expected ones
// (the --mesh case: the same on both sides, corner by corner), the frame check passes
// and nothing is NaN or Inf; the first failure is the note. Naive rows: naiveVerdict.
void decideVerdict(StabilityRow& r, const RowEvidence& e) {
  if (r.formulation != Formulation::kRobust) {
    r.verdict = naiveVerdict(r);
    return;
  }
  r.maxErrorOverBudget = e.check->maxErrorOverBudget;
  if (e.userMesh) r.expectedFlags = r.cpuFlags;  // reported as what the CPU twin decided
  std::string why;
  if (e.captured != e.expected) why = "captured " + std::to_string(e.captured) + " corners, expected " + std::to_string(e.expected);
  else if (e.userMesh && e.flagMismatches > 0)
    why = std::to_string(e.flagMismatches) + " corners where " + e.gsName + " and " + e.cpuPhrase + " took different fallbacks";
  else if (!e.userMesh && (r.gsFlags != e.caseFlags || r.cpuFlags != e.caseFlags || !r.flagsUniform))
    why = std::string("fallback ") + e.gsName + " " + frameFlagNames(r.gsFlags) + ", " + e.cpuName + " " + frameFlagNames(r.cpuFlags) +
          ", expected " + frameFlagNames(e.caseFlags);
  else if (!e.check->pass()) why = e.check->firstFailure;
  else if (r.nanFramesGs + r.nanFramesCpu + r.nanPixelsGs + r.nanPixelsCpu > 0) why = "non-finite output";
  r.pass = why.empty();
  r.verdict = r.pass ? "pass" : "FAIL";
  r.note = why;
}

// What the rows of one rendered case share.
struct CaseContext {
  const StabilityCase& c;
  const Scene& scene;
  double condition = 0;  // UV-Jacobian condition number, max over triangles
  bool userMesh = false;
};

StabilityRow newRow(const CaseContext& k, Path path, Formulation f, double inputErr) {
  StabilityRow r;
  r.caseName = k.c.name, r.what = k.c.what, r.path = path, r.formulation = f;
  r.condition = k.condition, r.expectedFlags = k.c.expectedFlags, r.inputErrorDeg = inputErr;
  return r;
}

std::vector<ReferenceCorner> referenceFor(const CaseContext& k, FrameConvention convention, Formulation f,
                                          const std::vector<ReferenceCorner>& robustRef) {
  return f == Formulation::kRobust ? robustRef : referenceCorners(k.scene, k.scene.draws[0], convention, f);
}

// The cpu path's frames as the row compares them: T, w * cross(N, T), N per corner.
std::vector<CornerFrame> cpuFrames(const Mesh& mesh, Formulation f) {
  std::vector<glm::vec3> normals;
  std::vector<int> flags;
  const std::vector<glm::vec4> t = cornerTangents(mesh, f, &normals, &flags);
  std::vector<CornerFrame> out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const glm::dvec3 n(normals[i]), ti(t[i]);
    out[i] = {ti, double(t[i].w) * glm::cross(n, ti), n, flags[i]};
  }
  return out;
}

std::vector<CornerFrame> kilgardTwinFrames(const Mesh& mesh, Formulation f) {
  std::vector<CornerFrame> out;
  for (const FloatKilgardCorner& k : floatKilgardTwin(mesh, f)) out.push_back({glm::dvec3(k.t), glm::dvec3(k.b), glm::dvec3(k.n), k.flags});
  return out;
}

// How the rows of one geometry-stage path are made: gs against the cpu path (Lengyel),
// gs-kilgard against Kilgard's C++ twin in float (the "cpu" columns; no image of its own).
struct PathCheck {
  Path path;
  FrameConvention convention;
  std::vector<CornerFrame> (*cpuSide)(const Mesh&, Formulation);
  bool cpuImage;                             // the cpu path is rendered too (its NaN and changed pixels)
  const char *gsName, *cpuName, *cpuPhrase;  // RowEvidence's
};
const PathCheck kLengyelCheck{Path::kGs, FrameConvention::kLengyel, cpuFrames, true, "gs", "cpu", "cpu"};
const PathCheck kKilgardCheck{Path::kGsKilgard, FrameConvention::kKilgard, kilgardTwinFrames, false, "gs-kilgard", "twin", "its twin"};

// The rows of one case for one path, robust then naive: the geometry stage's frames and
// the CPU side's against the twin in double from the same float inputs (what float32
// evaluation adds; a naive twin that is itself NaN counts as NaN), their decisions
// against the expectation, the frame check, and the 64x64 renders (NaN pixels; for
// naive, pixels visibly different from robust).
Status pathRows(Renderer& renderer, const CaseContext& k, const PathCheck& pc, std::vector<StabilityRow>& rows) {
  const std::vector<ReferenceCorner> robustRef = referenceCorners(k.scene, k.scene.draws[0], pc.convention, Formulation::kRobust);
  const double inputErr = inputError(k.c, robustRef, pc.convention);
  std::vector<Path> rendered = {pc.path};
  if (pc.cpuImage) rendered.push_back(Path::kCpu);
  ImageF robustImage[2];
  for (Formulation f : {Formulation::kRobust, Formulation::kNaive}) {
    StabilityRow r = newRow(k, pc.path, f, inputErr);
    const SetupOptions setup{Fault::kNone, f};
    auto cap = renderer.captureFrames(k.scene, pc.path, setup);
    if (!cap.isOk()) return cap.status();
    const std::vector<CapturedCorner>& g = cap.value()[0];
    const std::vector<CornerFrame> cpu = pc.cpuSide(k.c.mesh, f);
    const std::size_t mismatches = compareCorners(r, g, cpu, referenceFor(k, pc.convention, f, robustRef));
    for (std::size_t i = 0; i < rendered.size(); ++i) {
      auto img = renderer.render(k.scene, rendered[i], kSize, kSize, setup);
      if (!img.isOk()) return img.status();
      (i == 0 ? r.nanPixelsGs : r.nanPixelsCpu) = nonFinitePixels(img.value());
      if (f == Formulation::kRobust) robustImage[i] = std::move(img.value());
      else (i == 0 ? r.changedPixelsGs : r.changedPixelsCpu) = changedPixels(img.value(), robustImage[i]);
    }
    if (pc.cpuImage && k.c.zeroTexelMap) r.nanPixelsCpu += zeroTexelCpuNaNs(f == Formulation::kNaive);
    const FrameCheckReport check = f == Formulation::kRobust ? checkFrames(k.scene, pc.convention, cap.value(), Formulation::kRobust)
                                                             : FrameCheckReport{};
    decideVerdict(r, {pc.gsName, pc.cpuName, pc.cpuPhrase, g.size(), cpu.size(), mismatches, k.userMesh, k.c.expectedFlags, &check});
    rows.push_back(r);
  }
  return Status::ok();
}

// --mesh FILE as one more case: no fallback known in advance.
StabilityCase userMeshCase(const Mesh& mesh, const std::string& name) {
  StabilityCase u;
  u.name = name, u.what = "a mesh file (--mesh): the fallbacks it needs are not known in advance";
  u.mesh = mesh;
  for (const glm::vec3& p : mesh.positions) u.intendedPositions.push_back(glm::dvec3(p));
  for (const glm::vec2& t : mesh.texcoords) u.intendedTexcoords.push_back(glm::dvec2(t));
  u.expectedFlags = kUserMeshFlags;
  return u;
}

// A case the validator must reject: passes when it does, with the expected error code.
StabilityRow rejectedRow(const StabilityCase& c) {
  StabilityRow r;
  r.caseName = c.name, r.what = c.what;
  const Status st = validateMesh(c.mesh, c.name);
  r.pass = !st.isOk() && st.code == c.expectedError;
  r.verdict = r.pass ? "rejected" : "FAIL";
  r.note = st.isOk() ? "accepted a non-finite mesh" : st.message + " (exit " + std::to_string(st.exitCode()) + ")";
  return r;
}

double maxCondition(const Mesh& mesh) {
  double condition = 0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) condition = std::max(condition, uvJacobianCondition(mesh, t));
  return condition;
}

}  // namespace

Result<std::vector<StabilityRow>> runStability(Renderer& renderer, const Mesh* extra, const std::string& extraName) {
  std::vector<StabilityRow> rows;
  std::vector<StabilityCase> cases = stabilityBattery();
  if (extra) cases.push_back(userMeshCase(*extra, extraName));
  for (const StabilityCase& c : cases) {
    if (c.rejected) {
      rows.push_back(rejectedRow(c));
      continue;
    }
    if (c.upRule) {
      rows.push_back(tangentUpRow(c, Formulation::kRobust));
      rows.push_back(tangentUpRow(c, Formulation::kNaive));
      continue;
    }
    const Scene scene = makeCaseScene(c.name, c.mesh, c.zeroTexelMap);
    const CaseContext k{c, scene, maxCondition(c.mesh), c.expectedFlags == kUserMeshFlags};
    for (const PathCheck* pc : {&kLengyelCheck, &kKilgardCheck})
      if (Status st = pathRows(renderer, k, *pc, rows); !st) return st;
  }
  return rows;
}

}  // namespace gsb
