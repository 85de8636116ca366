#include "check/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/analytic_reference.h"
#include "core/frame_check.h"
#include "core/method_tangents.h"
#include "core/svg_plot.h"
#include "core/tangent_frame.h"
#include "core/torus.h"

namespace gsb {

const std::vector<BenchMethod>& benchMethods() {
  static const std::vector<BenchMethod> m = [] {
    std::vector<BenchMethod> list;  // every method the registry offers to bench, then the diagnostics
    for (const Method& row : kMethods)
      if (row.available & kInBench) list.push_back({row.name.data(), row.id, false});
    list.push_back({"cpu-cubemap", Path::kCpu, true});
    list.push_back({"gs-naive", Path::kGs, false, Formulation::kNaive});             // what the robust formulation costs
    list.push_back({"cpu+gs-pass", Path::kCpu, false, Formulation::kRobust, true});  // what a geometry stage costs by itself
    return list;
  }();
  return m;
}

std::vector<BenchConfig> benchSweep(bool quick) {
  std::vector<BenchConfig> c;
  if (quick) {
    for (glm::ivec2 t : {glm::ivec2(16, 8), glm::ivec2(64, 32)}) c.push_back({"torus", t, 128, 128});
    c.push_back({"sheared", {0, 0}, 128, 128});
    return c;
  }
  const glm::ivec2 tess[] = {{8, 4}, {16, 8}, {32, 16}, {64, 32}, {128, 64}, {256, 128}, {512, 256}, {1024, 512}};
  for (glm::ivec2 size : {glm::ivec2(256, 256), glm::ivec2(1024, 1024)})
    for (glm::ivec2 t : tess) c.push_back({"torus", t, size.x, size.y});
  for (const char* s : {"brick-wall", "two-planes", "instances", "sheared"}) c.push_back({s, {0, 0}, 512, 512});
  return c;
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

struct AngleAccum {
  double sum = 0, max = 0;
  std::size_t n = 0;
  void add(double a) { sum += a, max = std::max(max, a), ++n; }
};

// Angle between each corner's tangent and the ground truth at that corner.
Result<AngleAccum> tangentError(Renderer& renderer, const Scene& scene, const BenchMethod& m) {
  AngleAccum acc;
  const Method& row = method(m.path);
  if (row.stage == SetupStage::kFragment) return acc;  // a per-pixel frame: no corner tangent to compare
  const Mesh& mesh = scene.meshes[0];
  std::vector<glm::dvec3> truth(mesh.indices.size());
  if (scene.torus) {
    const TorusParams& p = *scene.torus;
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
      const std::uint32_t v = mesh.indices[c];
      const int i = int(v % std::uint32_t(p.tessS + 1)), j = int(v / std::uint32_t(p.tessS + 1));
      truth[c] = torusFrame(p, double(i) / p.tessS, double(j) / p.tessT).t;
    }
  } else {
    const std::vector<ReferenceCorner> ref = referenceCorners(scene, scene.draws[0], FrameConvention::kLengyel);
    for (std::size_t c = 0; c < ref.size(); ++c) truth[c] = ref[c].t;
  }
  std::vector<glm::dvec3> got(mesh.indices.size());
  if (row.capture) {
    auto cap = renderer.captureFrames(scene, m.path, {Fault::kNone, m.formulation});
    if (!cap.isOk()) return cap.status();
    for (std::size_t c = 0; c < got.size(); ++c) got[c] = glm::dvec3(cap.value()[0][c].t);
  } else {
    Result<MethodTangents> t = attributeTangents(row, mesh, m.formulation, scene.torus ? &*scene.torus : nullptr);
    if (!t.isOk()) return t.status();
    for (std::size_t c = 0; c < got.size(); ++c) got[c] = glm::dvec3(t->tangents[t->perCorner ? c : mesh.indices[c]]);
  }
  for (std::size_t c = 0; c < got.size(); ++c) acc.add(angleDegrees(got[c], truth[c]));
  return acc;
}

}  // namespace

Result<std::vector<BenchRow>> runBench(Renderer& renderer, const BenchOptions& o) {
  const std::vector<BenchConfig> sweep = o.scene ? std::vector<BenchConfig>{{o.scene->name, {0, 0}, 512, 512}} : benchSweep(o.quick);
  const int runs = o.runs > 0 ? o.runs : (o.quick ? 3 : 7);
  std::vector<BenchRow> rows;
  std::size_t done = 0;
  const std::size_t total = sweep.size() * benchMethods().size();
  for (const BenchConfig& cfg : sweep) {
    Scene plain;
    if (o.scene) {
      plain = *o.scene;
    } else {
      SceneOptions so;
      if (cfg.tess.x > 0) so.tess = cfg.tess;
      auto built = buildScene(cfg.scene, so);
      if (!built.isOk()) return built.status();
      plain = std::move(built.value());
    }
    Scene cube = plain;
    cube.features |= kFeatureCubeNormalize;
    cube.normalizeCube = makeNormalizationCubeMap(32);
    std::vector<const BenchMethod*> methods;
    for (const BenchMethod& m : benchMethods())
      if (pathAvailable(plain, m.path)) methods.push_back(&m);
      else done++;
    // Prepare every method first, then time them interleaved: one frame of each per round.
    std::vector<std::unique_ptr<PreparedPass>> passes;
    for (const BenchMethod* m : methods) {
      auto p = renderer.prepare(m->cubeNormalize ? cube : plain, m->path, cfg.width, cfg.height,
                                {Fault::kNone, m->formulation, m->passthroughGs});
      if (!p.isOk()) return p.status();
      passes.push_back(std::move(p.value()));
    }
    for (const auto& p : passes) p->timedDraw();  // warm-up
    std::vector<std::vector<double>> times(passes.size());
    for (int r = 0; r < runs; ++r)
      for (std::size_t i = 0; i < passes.size(); ++i) times[i].push_back(passes[i]->timedDraw());
    auto vis = renderer.renderVisibility(plain, cfg.width, cfg.height);
    if (!vis.isOk()) return vis.status();
    const std::vector<glm::dvec4> reference = plain.torus ? shadeTorusAnalytic(plain, vis.value())
                                                          : shadeReference(plain, FrameConvention::kLengyel, vis.value()).color;
    for (std::size_t i = 0; i < passes.size(); ++i) {
      const BenchMethod& m = *methods[i];
      BenchRow row;
      row.method = m.name, row.scene = cfg.scene, row.reference = plain.torus ? "analytic" : "lengyel-double";
      row.tess = cfg.tess;
      for (const Mesh& mesh : plain.meshes) row.triangles += mesh.triangleCount() * 1;
      row.triangles *= plain.draws.size();
      row.pixels = std::size_t(cfg.width) * std::size_t(cfg.height);
      row.setupMs = passes[i]->setupMs;
      row.frameMsMedian = median(times[i]);
      row.frameMsMin = *std::min_element(times[i].begin(), times[i].end());
      row.frameMsMax = *std::max_element(times[i].begin(), times[i].end());
      row.runs = runs;
      const ShadedError e = shadedError(passes[i]->read(), reference, vis.value());
      row.shadeRmse = e.rmse, row.shadeMax = e.max;
      if (plain.draws.size() == 1) {
        auto te = tangentError(renderer, plain, m);
        if (!te.isOk()) return te.status();
        if (te->n) row.tangentErrMeanDeg = te->sum / double(te->n), row.tangentErrMaxDeg = te->max;
      }
      rows.push_back(row);
      if (o.progress) o.progress(++done, total);
    }
    passes.clear();
    if (Status st = renderer.debugLog().take("bench"); !st) return st;
  }
  return rows;
}

namespace {
std::string num(double v, const char* fmt = "%.4g") {
  if (std::isnan(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}
std::string tessText(glm::ivec2 t) { return t.x > 0 ? std::to_string(t.x) + "x" + std::to_string(t.y) : "default"; }
}  // namespace

std::string benchCsv(const std::vector<BenchRow>& rows) {
  std::string s =
      "method,scene,tess,triangles,pixels,setup_ms,frame_ms_median,frame_ms_min,frame_ms_max,runs,"
      "tangent_err_mean_deg,tangent_err_max_deg,shade_rmse,shade_max,reference\n";
  for (const BenchRow& r : rows)
    s += r.method + "," + r.scene + "," + tessText(r.tess) + "," + std::to_string(r.triangles) + "," + std::to_string(r.pixels) + "," +
         num(r.setupMs) + "," + num(r.frameMsMedian) + "," + num(r.frameMsMin) + "," + num(r.frameMsMax) + "," + std::to_string(r.runs) +
         "," + num(r.tangentErrMeanDeg) + "," + num(r.tangentErrMaxDeg) + "," + num(r.shadeRmse) + "," + num(r.shadeMax) + "," +
         r.reference + "\n";
  return s;
}

std::string benchTable(const std::vector<BenchRow>& rows) {
  char line[400];
  std::snprintf(line, sizeof line, "%-12s %-11s %-9s %9s %9s %10s %10s %11s %11s %10s %10s\n", "method", "scene", "tess", "triangles",
                "pixels", "setup_ms", "frame_ms", "tan_mean°", "tan_max°", "rmse", "max_err");
  std::string s = line;
  for (const BenchRow& r : rows) {
    std::snprintf(line, sizeof line, "%-12s %-11s %-9s %9zu %9zu %10.3f %10.3f %11s %11s %10.3e %10.3e\n", r.method.c_str(),
                  r.scene.c_str(), tessText(r.tess).c_str(), r.triangles, r.pixels, r.setupMs, r.frameMsMedian,
                  std::isnan(r.tangentErrMeanDeg) ? "-" : num(r.tangentErrMeanDeg, "%.3e").c_str(),
                  std::isnan(r.tangentErrMaxDeg) ? "-" : num(r.tangentErrMaxDeg, "%.3e").c_str(), r.shadeRmse, r.shadeMax);
    s += line;
  }
  return s;
}

std::string benchPlotSvg(const std::vector<BenchRow>& rows, int width, int height) {
  std::vector<PlotSeries> series;
  for (const BenchMethod& m : benchMethods()) {
    PlotSeries s;
    s.name = m.name;
    for (const BenchRow& r : rows)
      if (r.method == m.name && r.scene == "torus" && r.pixels == std::size_t(width) * std::size_t(height)) {
        s.x.push_back(r.frameMsMedian);
        s.y.push_back(r.shadeRmse);
        s.labels.push_back(std::to_string(r.triangles));
      }
    if (!s.x.empty()) series.push_back(std::move(s));
  }
  return logLogPlotSvg("torus at " + std::to_string(width) + "x" + std::to_string(height) +
                           ": shaded error vs analytic reference against frame time (labels: triangles)",
                       "median frame time, ms (llvmpipe)", "shaded RMSE", series);
}

}  // namespace gsb
