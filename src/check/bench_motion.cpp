#include "check/bench_motion.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <gsbump/core/mikktspace.h>
#include "verify/svg_plot.h"

namespace gsb {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxBendDeg = 120.0;
constexpr int kPoseCycle = 12;  // rounds per sweep of the bend angle

Mesh tubeMesh(int around, int along) {
  Mesh m;
  const float radius = 0.25f, length = 2.0f;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i <= around; ++i) {
      const double a = 2 * kPi * double(i) / around;
      const float y = length * float(j) / float(along);
      m.positions.emplace_back(radius * float(std::cos(a)), y, radius * float(std::sin(a)));
      m.normals.emplace_back(float(std::cos(a)), 0.0f, float(std::sin(a)));
      // u along the tube: the tangent runs the way the bend stretches and compresses it.
      m.texcoords.emplace_back(8.0f * float(j) / float(along), 4.0f * float(i) / float(around));
    }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (around + 1) + i); };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      // Counter-clockwise seen from outside: along y first, then around.
      m.indices.insert(m.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      m.indices.insert(m.indices.end(), {at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
    }
  return m;
}

std::shared_ptr<const Deformer> tubeDeformer(const Mesh& m) {
  auto d = std::make_shared<Deformer>();
  d->influences.resize(1);
  for (const glm::vec3& p : m.positions) {
    const float w1 = std::clamp((p.y - 0.6f) / 0.8f, 0.0f, 1.0f);
    d->influences[0].joints.emplace_back(0, 1, 0, 0);
    d->influences[0].weights.emplace_back(1.0f - w1, w1, 0.0f, 0.0f);
  }
  return d;
}

struct Angles {
  std::vector<double> deg;
  std::size_t otherSign = 0;
};

double percentile(const std::vector<double>& sorted, double q) {
  return sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, std::size_t(q * double(sorted.size())))];
}

MotionErrorRow carriedError(const Scene& s, const MethodTangents& bind, double degrees) {
  MotionErrorRow row;
  row.bendDeg = degrees;
  Scene posed = s;
  posed.draws[0].pose = tubePose(degrees);
  Mesh scratch;
  const Mesh& surf = surfaceMesh(posed, posed.draws[0], scratch);
  std::vector<std::uint8_t> flags;
  const std::vector<glm::vec4> derived = mikkTangents(surf, &flags);
  const MethodTangents carried = carriedMikkTangents(s.meshes[0], deformerOf(posed, posed.draws[0]), posed.draws[0].pose.get(),
                                                     glm::mat4(1.0f), &bind);
  std::vector<double> angles;
  for (std::size_t c = 0; c < surf.indices.size(); ++c) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(surf.normals[surf.indices[c]]));
    const auto onPlane = [&](glm::vec4 t) { return glm::normalize(glm::dvec3(t) - n * glm::dot(n, glm::dvec3(t))); };
    const glm::dvec3 a = onPlane(derived[c]), b = onPlane(carried.tangents[c]);
    angles.push_back(std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * 180.0 / kPi);
    row.otherSign += (derived[c].w < 0) != (carried.tangents[c].w < 0) ? 1 : 0;
  }
  std::sort(angles.begin(), angles.end());
  row.corners = angles.size();
  row.medianDeg = percentile(angles, 0.5);
  row.p99Deg = percentile(angles, 0.99);
  row.maxDeg = angles.empty() ? 0.0 : angles.back();
  return row;
}

std::string ms(const MedianInterval& m) {
  char b[96];
  if (m.bounded) std::snprintf(b, sizeof b, "%.3f [%.3f, %.3f]", m.median, m.low, m.high);
  else std::snprintf(b, sizeof b, "%.3f [unbounded]", m.median);
  return b;
}

}  // namespace

std::shared_ptr<const DrawPose> tubePose(double degrees) {
  const double r = degrees * kPi / 180.0;
  glm::dmat4 turn(1.0);
  turn[0] = {std::cos(r), std::sin(r), 0, 0};
  turn[1] = {-std::sin(r), std::cos(r), 0, 0};
  glm::dmat4 up(1.0), down(1.0);
  up[3] = {0, 1, 0, 1};
  down[3] = {0, -1, 0, 1};
  auto pose = std::make_shared<DrawPose>();
  jointMatricesOf({glm::dmat4(1.0), up * turn * down}, {glm::dmat4(1.0), glm::dmat4(1.0)}, *pose);
  return pose;
}

Scene skinnedTubeScene(int around, int along, double degrees) {
  Scene s = buildScene("torus", {}).value();
  s.name = "skinned-tube";
  s.description = "a tube skinned to two joints, bent at y = 1";
  s.torus.reset();
  s.meshes = {tubeMesh(around, along)};
  s.deformers = {tubeDeformer(s.meshes[0])};
  s.draws.resize(1);
  s.draws[0].mesh = 0;
  s.draws[0].model = glm::mat4(1.0f);
  s.draws[0].pose = tubePose(degrees);
  s.features |= kFeatureDeform;
  s.camera.eye = {0.6f, 1.2f, 4.2f};
  s.camera.target = {-0.25f, 1.0f, 0.0f};
  s.camera.up = {0, 1, 0};
  s.camera.nearPlane = 0.1f, s.camera.farPlane = 20.0f;
  s.lights.resize(1);
  s.lights[0].position = {2.0f, 3.0f, 4.0f};
  s.features = (s.features & ~(7u << kLightCountShift)) | lightCountBits(1);
  return s;
}

Result<MotionBenchResult> runMotionBench(Renderer& renderer, const BenchOptions& options) {
  MotionBenchResult out;
  const int around = options.quick ? 64 : 512, along = options.quick ? 128 : 1024;
  out.width = out.height = options.quick ? 128 : 256;
  out.rounds = options.runs > 0 ? options.runs : (options.quick ? 12 : 24);
  Scene s = skinnedTubeScene(around, along, 0.0);
  if (Status st = validateScene(s); !st) return st;
  out.triangles = s.meshes[0].triangleCount();
  // What an engine bakes once: the bind shape's MikkTSpace frames (not timed).
  const auto bind = std::make_shared<const MethodTangents>(carriedMikkTangents(s.meshes[0], nullptr, nullptr, glm::mat4(1.0f)));
  s.bindTangents = {bind};
  const std::vector<std::pair<const char*, Path>> methods = {
      {"gs", Path::kGs}, {"compute", Path::kCompute}, {"cpu", Path::kCpu}, {"mikk-carried", Path::kMikkCarried}, {"gs-static", Path::kGs}};
  auto gsPass = renderer.prepare(s, Path::kGs, out.width, out.height);
  if (!gsPass.isOk()) return gsPass.status();
  // The baseline: the same tube drawn by gs as a static mesh (no deformation in its vertex stage).
  Scene still = s;
  still.deformers.clear();
  still.bindTangents.clear();
  still.draws[0].pose.reset();
  still.features &= ~std::uint32_t(kFeatureDeform);
  auto staticPass = renderer.prepare(still, Path::kGs, out.width, out.height);
  if (!staticPass.isOk()) return staticPass.status();
  auto computePass = renderer.prepare(s, Path::kCompute, out.width, out.height);
  if (!computePass.isOk()) return computePass.status();
  const auto frame = [&](std::size_t i) -> Result<double> {
    const Path p = methods[i].second;
    if (i == 4) return staticPass.value()->timedDraw();
    if (p == Path::kGs) return gsPass.value()->timedDraw();
    if (p == Path::kCompute) return computePass.value()->timedDraw();
    auto pass = renderer.prepare(s, p, out.width, out.height);  // deform, derive or carry, upload
    if (!pass.isOk()) return pass.status();
    return pass.value()->setupMs - pass.value()->sharedMs + pass.value()->timedDraw();
  };
  for (std::size_t i = 0; i < methods.size(); ++i)  // warm-up
    if (auto t = frame(i); !t.isOk()) return t.status();
  std::vector<std::vector<double>> times(methods.size());
  out.loadStart = readLoadAverage();
  for (int r = 0; r < out.rounds; ++r) {
    s.draws[0].pose = tubePose(kMaxBendDeg * double(r % kPoseCycle) / double(kPoseCycle - 1));
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const std::size_t i = (k + std::size_t(r)) % methods.size();
      auto t = frame(i);
      if (!t.isOk()) return t.status();
      times[i].push_back(t.value());
    }
    if (options.progress) options.progress(std::size_t(r + 1), std::size_t(out.rounds));
  }
  out.loadEnd = readLoadAverage();
  for (std::size_t i = 0; i < methods.size(); ++i) out.rows.push_back({methods[i].first, out.triangles, medianInterval(times[i])});
  const auto ratio = [&](std::size_t a, std::size_t b) {
    std::vector<double> q;
    for (std::size_t r = 0; r < times[a].size(); ++r) q.push_back(times[a][r] / times[b][r]);
    out.ratios.push_back({methods[a].first, methods[b].first, medianInterval(q)});
  };
  ratio(0, 2), ratio(1, 2), ratio(3, 2), ratio(0, 3), ratio(1, 0), ratio(0, 4);
  // The carried frames' error, on the CPU, on a tube of the quick size.
  Scene small = skinnedTubeScene(64, 128, 0.0);
  const MethodTangents smallBind = carriedMikkTangents(small.meshes[0], nullptr, nullptr, glm::mat4(1.0f));
  out.errorTriangles = small.meshes[0].triangleCount();
  for (int deg = 10; deg <= int(kMaxBendDeg); deg += 10) out.errors.push_back(carriedError(small, smallBind, double(deg)));
  return out;
}

std::string motionTable(const MotionBenchResult& r) {
  std::string t;
  char b[256];
  std::snprintf(b, sizeof b, "a moving mesh: skinned tube, %zu triangles at %dx%d, %d rounds (a new bend angle each), load %s -> %s\n",
                r.triangles, r.width, r.height, r.rounds, loadText(r.loadStart).c_str(), loadText(r.loadEnd).c_str());
  t += b;
  t += "  method         frame ms, median [95% interval]\n";
  for (const MotionRow& row : r.rows) {
    std::snprintf(b, sizeof b, "  %-13s  %s\n", row.method.c_str(), ms(row.frameMs).c_str());
    t += b;
  }
  t += "  ratio (per round)\n";
  for (const MotionRatio& q : r.ratios) {
    std::snprintf(b, sizeof b, "  %-13s / %-13s %s\n", q.a.c_str(), q.b.c_str(), ms(q.ratio).c_str());
    t += b;
  }
  std::snprintf(b, sizeof b, "carried tangents against MikkTSpace re-derived on the posed tube (%zu triangles), per corner:\n",
                r.errorTriangles);
  t += b;
  t += "  bend°  median°    p99°    max°  other sign\n";
  for (const MotionErrorRow& e : r.errors) {
    std::snprintf(b, sizeof b, "  %5.0f  %7.3f %7.3f %7.3f  %10zu\n", e.bendDeg, e.medianDeg, e.p99Deg, e.maxDeg, e.otherSign);
    t += b;
  }
  return t;
}

std::string motionCsv(const MotionBenchResult& r) {
  std::string c = "kind,a,b,triangles,median,ci_low,ci_high,rounds\n";
  char b[256];
  for (const MotionRow& row : r.rows) {
    std::snprintf(b, sizeof b, "frame_ms,%s,,%zu,%.6g,%.6g,%.6g,%zu\n", row.method.c_str(), row.triangles, row.frameMs.median,
                  row.frameMs.low, row.frameMs.high, row.frameMs.n);
    c += b;
  }
  for (const MotionRatio& q : r.ratios) {
    std::snprintf(b, sizeof b, "ratio,%s,%s,%zu,%.6g,%.6g,%.6g,%zu\n", q.a.c_str(), q.b.c_str(), r.triangles, q.ratio.median, q.ratio.low,
                  q.ratio.high, q.ratio.n);
    c += b;
  }
  return c;
}

std::string motionErrorCsv(const MotionBenchResult& r) {
  std::string c = "bend_deg,corners,median_deg,p99_deg,max_deg,other_sign\n";
  char b[160];
  for (const MotionErrorRow& e : r.errors) {
    std::snprintf(b, sizeof b, "%.0f,%zu,%.6g,%.6g,%.6g,%zu\n", e.bendDeg, e.corners, e.medianDeg, e.p99Deg, e.maxDeg, e.otherSign);
    c += b;
  }
  return c;
}

std::string motionErrorPlotSvg(const MotionBenchResult& r) {
  PlotSeries p99{"p99", {}, {}, {}}, mx{"max", {}, {}, {}}, med{"median", {}, {}, {}};
  for (const MotionErrorRow& e : r.errors) {
    p99.x.push_back(e.bendDeg), p99.y.push_back(e.p99Deg);
    mx.x.push_back(e.bendDeg), mx.y.push_back(e.maxDeg);
    med.x.push_back(e.bendDeg), med.y.push_back(e.medianDeg);
  }
  return logLogPlotSvg("mikk-carried against MikkTSpace re-derived, skinned tube", "bend angle (degrees)", "tangent error (degrees)",
                       {med, p99, mx});
}

}  // namespace gsb
