// The 'tangent = up' frame (core/up_frame.h) and the method registry (core/path.h):
// hand-checked frames, the parallel fallback, the handedness rule, the float twin against
// the double one within dtheta_up, and the frame check catching a wrong up frame.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <gsbump/core/path.h>
#include <gsbump/core/up_frame.h>
#include "verify/error_budget.h"
#include "verify/frame_check.h"
#include "verify/shading.h"

namespace gsb {
namespace {

RobustTriangle<double> triangle(glm::dvec2 uv1, glm::dvec2 uv2) {
  return robustTriangle<double>({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, uv1, uv2);
}

// Up made orthogonal to n, in double, written differently from the twin (projection).
glm::dvec3 projectedUp(glm::dvec3 n, glm::dvec3 axis) { return glm::normalize(axis - n * glm::dot(n, axis)); }

TEST(UpFrame, TangentIsUpMadeOrthogonalToTheNormal) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    int flags = 0;
    const glm::dvec3 t = upTangent<double>(n, flags);
    const bool parallel = glm::length(glm::cross(glm::dvec3(0, 1, 0), n)) <= kCollapseEps;
    EXPECT_EQ(flags, parallel ? kFlagUpParallel : kFlagNone);
    EXPECT_NEAR(glm::length(t), 1.0, 1e-15);
    EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-15);
    EXPECT_LT(glm::length(t - projectedUp(n, parallel ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0))), 1e-12);
  }
}

TEST(UpFrame, NormalParallelToUpTakesTheSecondAxisFlagged) {
  for (const glm::dvec3 n : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(0.5e-3, 1, 0.5e-3))}) {
    int flags = 0;
    const glm::dvec3 t = upTangent<double>(n, flags);
    EXPECT_EQ(flags, kFlagUpParallel) << n.x;
    EXPECT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
    EXPECT_LT(glm::length(t - projectedUp(n, {1, 0, 0})), 1e-12);
  }
  // Just outside the collapse threshold (sine 2^-10 * 1.01): the slide's rule, no flag.
  const double s = kCollapseEps * 1.01;
  const glm::dvec3 n(s, std::sqrt(1 - s * s), 0);
  int flags = 0;
  const glm::dvec3 t = upTangent<double>(n, flags);
  EXPECT_EQ(flags, kFlagNone);
  EXPECT_LT(glm::length(t - projectedUp(n, {0, 1, 0})), 1e-9);
  // The slide as written has no answer there: what the fallback buys.
  EXPECT_TRUE(std::isnan(upTangentNaive({0, 1, 0}).x));
}

TEST(UpFrame, HandednessFollowsTheTexcoords) {
  const glm::dvec3 n(0, 0, 1);
  const RobustCorner<double> plain = upFrame<double>(n, triangle({1, 0}, {0, 1}));
  const RobustCorner<double> mirrored = upFrame<double>(n, triangle({-1, 0}, {0, 1}));
  EXPECT_EQ(plain.tangent.w, 1.0);
  EXPECT_EQ(mirrored.tangent.w, -1.0);
  EXPECT_EQ(glm::dvec3(plain.tangent), glm::dvec3(mirrored.tangent)) << "T ignores the texcoords";
  const FrameRows<double> f = lengyelFrame<double>(plain.normal, plain.tangent);
  EXPECT_NEAR(glm::dot(glm::cross(f.t, f.b), f.n), 1.0, 1e-15) << "an unmirrored chart gives a right-handed frame";
  // Unusable UVs: w = +1, flagged by the triangle step.
  const RobustCorner<double> degenerate = upFrame<double>(n, triangle({0, 0}, {0, 1}));
  EXPECT_EQ(degenerate.tangent.w, 1.0);
  EXPECT_EQ(degenerate.flags, kFlagUvDegenerate);
}

TEST(UpFrame, UnusableNormalsTakeTheFaceNormalOrTheIdentity) {
  const RobustCorner<double> face = upFrame<double>({0, 0, 0}, triangle({1, 0}, {0, 1}));
  EXPECT_EQ(face.flags, kFlagFaceNormal);
  EXPECT_EQ(face.normal, glm::dvec3(0, 0, 1));
  EXPECT_LT(glm::length(glm::dvec3(face.tangent) - glm::dvec3(0, 1, 0)), 1e-15);
  const RobustTriangle<double> flat = robustTriangle<double>({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0}, {1, 0}, {0, 1});
  const RobustCorner<double> none = upFrame<double>({0, 0, 0}, flat);
  EXPECT_EQ(none.flags, kFlagAreaDegenerate | kFlagUnperturbed);
  EXPECT_EQ(none.tangent, glm::dvec4(1, 0, 0, 1));
}

// The float twin (what the geometry stage computes, up to GLSL's normalize) against the
// double one, within the documented dtheta_up without the CPU-side terms.
TEST(UpFrame, FloatTwinStaysWithinItsBudget) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  double worst = 0;
  const RobustTriangle<float> tf = robustTriangle<float>({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1});
  const RobustTriangle<double> td = triangle({1, 0}, {0, 1});
  for (int i = 0; i < 20000; ++i) {
    // Half the normals near +-Y, where 1/sinUp amplifies.
    glm::dvec3 n(g(rng), g(rng), g(rng));
    if (i % 2) n = glm::dvec3(n.x * 1e-2, 1.0, n.z * 1e-2);
    const glm::vec3 nf(n);
    const RobustCorner<float> a = upFrame<float>(nf, tf);
    const RobustCorner<double> b = upFrame<double>(glm::dvec3(nf), td);
    ASSERT_EQ(a.flags, b.flags);
    const glm::dvec3 nd = glm::normalize(glm::dvec3(nf));
    int axisFlags = 0;
    (void)upTangent<double>(nd, axisFlags);  // which axis the corner's rule takes
    const double s = glm::length(glm::cross(axisFlags ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), nd));
    const double budget = kUnitRoundoff * (kUpNormalUlps / s + kUpFrameOps);
    const double err = glm::length(glm::dvec3(glm::vec3(a.tangent)) - glm::dvec3(b.tangent));
    EXPECT_LE(err, budget) << "normal " << n.x << "," << n.y << "," << n.z;
    worst = std::max(worst, err / budget);
  }
  std::printf("up float twin: largest error / budget %.3g\n", worst);
  EXPECT_GT(worst, 0.05) << "the budget is vacuous if float rounding never reaches a visible share of it";
}

TEST(UpFrame, CornerTangentsAreTheTwinPerCorner) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 1, 1e-4f}, {0, 0, 0}, {0.3f, 0.2f, 1}};  // vertex 1 within 2^-10 of +Y
  m.texcoords = {{0, 0}, {-1, 0}, {0, 1}, {-1, 1}};
  m.indices = {0, 1, 2, 1, 3, 2};
  std::vector<glm::vec3> normals;
  std::vector<int> flags;
  const std::vector<glm::vec4> t = cornerUpTangents(m, &normals, &flags);
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) {
    const std::size_t tri = c / 3;
    const auto p = [&](int k) { return glm::dvec3(m.positions[m.indices[3 * tri + std::size_t(k)]]); };
    const auto w = [&](int k) { return glm::dvec2(m.texcoords[m.indices[3 * tri + std::size_t(k)]]); };
    const RobustCorner<double> u = upFrame<double>(glm::dvec3(m.normals[m.indices[c]]),
                                                   robustTriangle<double>(p(0), p(1), p(2), w(0), w(1), w(2)));
    EXPECT_EQ(t[c], glm::vec4(u.tangent)) << c;
    EXPECT_EQ(normals[c], glm::vec3(u.normal)) << c;
    EXPECT_EQ(flags[c], u.flags) << c;
    EXPECT_EQ(t[c].w, -1.0f) << "mirrored chart";
  }
  EXPECT_EQ(flags[1], kFlagUpParallel);
  EXPECT_EQ(flags[2], kFlagFaceNormal);
}

// What the geometry stage would capture, emulated in float with the twin (`fault` set:
// the slide's bitangent B' = normalize(cross(up, N)) instead of w * cross(N, T)).
std::vector<std::vector<CapturedCorner>> emulatedCapture(const Scene& s, bool fault) {
  std::vector<std::vector<CapturedCorner>> out;
  for (const Draw& d : s.draws) {
    const Mesh& m = s.meshes[std::size_t(d.mesh)];
    const ObjectSpacePoints pts = objectSpacePoints(s, d);
    std::vector<CapturedCorner> corners;
    for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
      const auto v = [&](int k) { return m.indices[3 * tri + std::size_t(k)]; };
      const RobustTriangle<float> rt = robustTriangle<float>(m.positions[v(0)], m.positions[v(1)], m.positions[v(2)], m.texcoords[v(0)],
                                                             m.texcoords[v(1)], m.texcoords[v(2)]);
      for (int k = 0; k < 3; ++k) {
        const RobustCorner<float> u = upFrame<float>(m.normals[v(k)], rt);
        FrameRows<float> f = lengyelFrame<float>(u.normal, u.tangent);
        if (fault) f.b = normalizeMirror<float>(glm::cross(glm::vec3(0, 1, 0), f.n));
        CapturedCorner c;
        c.t = f.t, c.b = f.b, c.n = f.n, c.flags = u.flags;
        c.viewTs = toTangentSpace<float>(f, pts.eye - m.positions[v(k)]);
        for (std::size_t l = 0; l < s.lights.size(); ++l) c.lightTs[l] = toTangentSpace<float>(f, pts.lights[l] - m.positions[v(k)]);
        c.position = m.positions[v(k)];
        corners.push_back(c);
      }
    }
    out.push_back(std::move(corners));
  }
  return out;
}

TEST(UpFrame, FrameCheckPassesTheTwinAndCatchesTheSlidesBitangent) {
  auto s = buildScene("brick-wall", {});
  ASSERT_TRUE(s.isOk()) << s.status().message;
  const FrameCheckReport good = checkFrames(s.value(), FrameConvention::kUp, emulatedCapture(s.value(), false));
  EXPECT_TRUE(good.pass()) << good.firstFailure;
  EXPECT_GT(good.corners, 0u);
  const FrameCheckReport bad = checkFrames(s.value(), FrameConvention::kUp, emulatedCapture(s.value(), true));
  EXPECT_FALSE(bad.pass());
  EXPECT_EQ(bad.handednessMismatches, bad.corners) << "B' = cross(up, N) is -cross(N, T) on an unmirrored chart";
  // Against gs's convention the up frame is a different frame, not a rounding error.
  EXPECT_FALSE(checkFrames(s.value(), FrameConvention::kLengyel, emulatedCapture(s.value(), false)).pass());
}

// ------------------------------------------------------------------ the registry

TEST(MethodRegistry, EveryRowRoundTripsAndIsListedWhereAvailable) {
  for (const Method& m : kMethods) {
    EXPECT_EQ(parsePath(m.name), m.id);
    EXPECT_EQ(pathName(m.id), m.name);
    for (Command c : {kInRender, kInCompare, kInBench, kInTangents, kInStudy, kInDemo}) {
      const std::string list = ", " + methodList(c) + ",";
      EXPECT_EQ(list.find(", " + std::string(m.name) + ",") != std::string::npos, (m.available & c) != 0) << m.name << " " << int(c);
    }
  }
  EXPECT_EQ(allPaths().size(), kMethods.size());
  for (Command c : {kInRender, kInCompare, kInBench, kInTangents, kInStudy, kInDemo})
    EXPECT_NE(methodList(c).find("up, cpu-up"), std::string::npos) << "up and cpu-up are offered by every command";
}

TEST(MethodRegistry, UnknownOrUnofferedMethodIsAnErrorNamingIt) {
  const MethodLookup unknown = findMethod("sideways", kInRender, "--path");
  EXPECT_FALSE(unknown.path);
  EXPECT_NE(unknown.error.find("--path: unknown path 'sideways'"), std::string::npos) << unknown.error;
  EXPECT_NE(unknown.error.find(
                "(known: gs, gs-kilgard, cpu, cpu-smooth, analytic, derivative, up, cpu-up, mikktspace, compute, mikk-carried)"),
            std::string::npos)
      << unknown.error;
  const MethodLookup offered = findMethod("analytic", kInTangents, "--method", "method");
  EXPECT_FALSE(offered.path);
  EXPECT_NE(offered.error.find("method 'analytic' is not offered by this command"), std::string::npos) << offered.error;
  EXPECT_EQ(offered.error.find("analytic,"), std::string::npos) << "the list names only what the command offers";
  EXPECT_EQ(findMethod("cpu-up", kInTangents, "--method").path, Path::kCpuUp);
}

TEST(MethodRegistry, UpIsComparedWithItsTwinAndWithGs) {
  const Method& up = method(Path::kUp);
  EXPECT_EQ(up.pairs[0].with, Path::kCpuUp);
  EXPECT_EQ(up.pairs[0].expect, PairExpectation::kEqual);
  EXPECT_EQ(up.pairs[1].with, Path::kGs);
  EXPECT_EQ(up.pairs[1].expect, PairExpectation::kDiffersByDesign);
  EXPECT_EQ(method(Path::kCpuUp).frameShownAs, Path::kUp);
  EXPECT_TRUE(up.capture);
  EXPECT_FALSE(method(Path::kCpuUp).capture);
}

TEST(MethodRegistry, PathAvailabilityFollowsTheNeedsColumn) {
  auto wall = buildScene("brick-wall", {});
  ASSERT_TRUE(wall.isOk());
  for (const Method& m : kMethods) EXPECT_EQ(pathAvailable(wall.value(), m.id).isOk(), !(m.needs & kNeedsAnalyticSurface)) << m.name;
}

}  // namespace
}  // namespace gsb
