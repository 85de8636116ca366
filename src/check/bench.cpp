#include "check/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <gsbump/core/method_tangents.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>
#include "verify/analytic_reference.h"
#include "verify/frame_check.h"
#include "verify/svg_plot.h"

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

std::vector<BenchConfig> headlineCases(bool quick) {
  if (quick) return {{"torus", {128, 64}, 64, 64, "geometry-bound"}, {"torus", {32, 16}, 256, 256, "fragment-bound"}};
  return {{"torus", {1024, 512}, 256, 256, "geometry-bound"}, {"torus", {256, 128}, 1024, 1024, "fragment-bound"}};
}

std::vector<BenchConfig> benchSweep(bool quick) {
  std::vector<BenchConfig> c;
  if (quick) {
    for (glm::ivec2 t : {glm::ivec2(16, 8), glm::ivec2(64, 32)}) c.push_back({"torus", t, 128, 128, ""});
    c.push_back({"sheared", {0, 0}, 128, 128, ""});
    for (const BenchConfig& h : headlineCases(true)) c.push_back(h);
    return c;
  }
  const std::vector<BenchConfig> headline = headlineCases(false);
  const glm::ivec2 tess[] = {{8, 4}, {16, 8}, {32, 16}, {64, 32}, {128, 64}, {256, 128}, {512, 256}, {1024, 512}};
  for (glm::ivec2 size : {glm::ivec2(256, 256), glm::ivec2(1024, 1024)})
    for (glm::ivec2 t : tess) {
      c.push_back({"torus", t, size.x, size.y, ""});
      for (const BenchConfig& h : headline)
        if (h.tess == t && h.width == size.x && h.height == size.y) c.back().headline = h.headline;
    }
  for (const char* s : {"brick-wall", "two-planes", "instances", "sheared"}) c.push_back({s, {0, 0}, 512, 512, ""});
  return c;
}

namespace {

std::string tessText(glm::ivec2 t) { return t.x > 0 ? std::to_string(t.x) + "x" + std::to_string(t.y) : "default"; }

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

namespace {

constexpr std::size_t kMaxRounds = 1000;

// One round: every pass drawn once, starting at pass `round` mod m.
void timeRound(const std::vector<std::unique_ptr<PreparedPass>>& passes, RoundTimes& t) {
  const std::size_t m = passes.size(), r = t.rounds();
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t i = (j + r) % m;
    t.ms[i].push_back(passes[i]->timedDraw());
  }
}

std::string percent(double relative) {
  if (std::isinf(relative)) return "unbounded";
  char b[32];
  std::snprintf(b, sizeof b, "±%.1f%%", 100 * relative);
  return b;
}

// Adds rounds while some ratio's interval is wider than ±maxHalfWidth, stopping before a
// round that would take the configuration past its budget (a round is expected to last as
// long as the last one, at first `roundS`); returns the note to print ("" when no round
// was needed).
std::string extendRounds(const std::vector<std::unique_ptr<PreparedPass>>& passes, RoundTimes& t, std::vector<RatioRow>& ratios,
                         const BenchConfig& cfg, double roundS, double budgetS, double maxHalfWidth) {
  const std::size_t before = t.rounds();
  const auto start = std::chrono::steady_clock::now();
  double lastRoundS = roundS, spentS = 0;
  while (!wideRatios(ratios, maxHalfWidth).empty() && t.rounds() < kMaxRounds && spentS + lastRoundS <= budgetS) {
    const auto r0 = std::chrono::steady_clock::now();
    timeRound(passes, t);
    const auto now = std::chrono::steady_clock::now();
    lastRoundS = std::chrono::duration<double>(now - r0).count(), spentS = std::chrono::duration<double>(now - start).count();
    ratios = configurationRatios(t, caseName(cfg), cfg.headline);
  }
  const std::vector<const RatioRow*> wide = wideRatios(ratios, maxHalfWidth);
  if (t.rounds() == before && wide.empty()) return "";
  char head[200];
  std::snprintf(head, sizeof head, "%s: %zu -> %zu rounds (%.1f s of the %.0f s budget): ", caseName(cfg).c_str(), before, t.rounds(),
                spentS, budgetS);
  if (wide.empty()) return std::string(head) + "every ratio's interval within " + percent(maxHalfWidth);
  std::string s = std::string(head) + std::to_string(wide.size()) + " of " + std::to_string(ratios.size()) +
                  " intervals still wider than " + percent(maxHalfWidth) + " (";
  for (std::size_t k = 0; k < wide.size() && k < 4; ++k)
    s += (k ? ", " : "") + wide[k]->a + "/" + wide[k]->b + " " + percent(wide[k]->ratio.relativeHalfWidth());
  return s + (wide.size() > 4 ? ", ...)" : ")");
}

Result<Scene> sceneOf(const BenchConfig& cfg, const BenchOptions& o) {
  if (o.scene) return *o.scene;
  SceneOptions so;
  if (cfg.tess.x > 0) so.tess = cfg.tess;
  return buildScene(cfg.scene, so);
}

}  // namespace

std::string caseName(const BenchConfig& c) {
  return c.scene + "/" + tessText(c.tess) + "/" + std::to_string(c.width) + "x" + std::to_string(c.height);
}

Result<BenchResult> runBench(Renderer& renderer, const BenchOptions& o) {
  const std::vector<BenchConfig> sweep = o.scene          ? std::vector<BenchConfig>{{o.scene->name, {0, 0}, 512, 512, ""}}
                                         : o.headlineOnly ? headlineCases(o.quick)
                                                          : benchSweep(o.quick);
  const std::size_t runs = std::size_t(o.runs > 0 ? o.runs : 7);
  const double budgetS = o.budgetS >= 0 ? o.budgetS : (o.quick ? 3.0 : 60.0);
  BenchResult result;
  result.loadStart = readLoadAverage();
  std::size_t done = 0;
  const std::size_t total = sweep.size() * benchMethods().size();
  for (const BenchConfig& cfg : sweep) {
    auto built = sceneOf(cfg, o);
    if (!built.isOk()) return built.status();
    const Scene& plain = built.value();
    Scene cube = plain;
    cube.features |= kFeatureCubeNormalize;
    cube.normalizeCube = makeNormalizationCubeMap(32);
    std::vector<const BenchMethod*> methods;
    for (const BenchMethod& m : benchMethods())
      if (pathAvailable(plain, m.path)) methods.push_back(&m);
      else done++;
    // Prepare every method first, then time them interleaved in rounds.
    std::vector<std::unique_ptr<PreparedPass>> passes;
    RoundTimes t;
    for (const BenchMethod* m : methods) {
      auto p = renderer.prepare(m->cubeNormalize ? cube : plain, m->path, cfg.width, cfg.height,
                                {Fault::kNone, m->formulation, m->passthroughGs});
      if (!p.isOk()) return p.status();
      passes.push_back(std::move(p.value()));
      t.names.push_back(m->name), t.paths.push_back(m->path);
      t.plain.push_back(!m->cubeNormalize && m->formulation == Formulation::kRobust && !m->passthroughGs);
    }
    t.ms.resize(passes.size());
    const LoadAverage loadStart = readLoadAverage();
    for (const auto& p : passes) p->timedDraw();  // warm-up
    const auto timed = std::chrono::steady_clock::now();
    while (t.rounds() < runs) timeRound(passes, t);
    const double roundS = std::chrono::duration<double>(std::chrono::steady_clock::now() - timed).count() / double(runs);
    std::vector<RatioRow> ratios = configurationRatios(t, caseName(cfg), cfg.headline);
    if (std::string note = extendRounds(passes, t, ratios, cfg, roundS, budgetS, o.maxHalfWidth); !note.empty())
      result.notes.push_back(note);
    const LoadAverage loadEnd = readLoadAverage();
    for (RatioRow& r : ratios) r.loadStart = loadStart, r.loadEnd = loadEnd;
    result.ratios.insert(result.ratios.end(), ratios.begin(), ratios.end());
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
      row.setupMs = passes[i]->setupMs, row.sharedSetupMs = passes[i]->sharedMs;
      const MedianInterval frame = medianInterval(t.ms[i]);
      row.frameMsMedian = frame.median, row.frameMsCiLow = frame.low, row.frameMsCiHigh = frame.high;
      row.frameMsMin = *std::min_element(t.ms[i].begin(), t.ms[i].end());
      row.frameMsMax = *std::max_element(t.ms[i].begin(), t.ms[i].end());
      row.runs = int(t.rounds());
      row.load1 = loadStart.one;
      const ShadedError e = shadedError(passes[i]->read(), reference, vis.value());
      row.shadeRmse = e.rmse, row.shadeMax = e.max;
      if (plain.draws.size() == 1) {
        auto te = tangentError(renderer, plain, m);
        if (!te.isOk()) return te.status();
        if (te->n) row.tangentErrMeanDeg = te->sum / double(te->n), row.tangentErrMaxDeg = te->max;
      }
      result.rows.push_back(row);
      if (o.progress) o.progress(++done, total);
    }
    passes.clear();
    if (Status st = renderer.debugLog().take("bench"); !st) return st;
  }
  result.loadEnd = readLoadAverage();
  return result;
}

namespace {
std::string num(double v, const char* fmt = "%.4g") {
  if (std::isnan(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}
}  // namespace

std::string benchCsv(const std::vector<BenchRow>& rows) {
  std::string s =
      "method,scene,tess,triangles,pixels,setup_ms,frame_ms_median,frame_ms_min,frame_ms_max,runs,"
      "tangent_err_mean_deg,tangent_err_max_deg,shade_rmse,shade_max,reference,frame_ms_ci_low,frame_ms_ci_high,load1,shared_setup_ms\n";
  for (const BenchRow& r : rows)
    s += r.method + "," + r.scene + "," + tessText(r.tess) + "," + std::to_string(r.triangles) + "," + std::to_string(r.pixels) + "," +
         num(r.setupMs) + "," + num(r.frameMsMedian) + "," + num(r.frameMsMin) + "," + num(r.frameMsMax) + "," + std::to_string(r.runs) +
         "," + num(r.tangentErrMeanDeg) + "," + num(r.tangentErrMaxDeg) + "," + num(r.shadeRmse) + "," + num(r.shadeMax) + "," +
         r.reference + "," + num(r.frameMsCiLow) + "," + num(r.frameMsCiHigh) + "," + num(r.load1, "%.2f") + "," + num(r.sharedSetupMs) +
         "\n";
  return s;
}

std::string benchTable(const std::vector<BenchRow>& rows) {
  char line[400];
  std::snprintf(line, sizeof line, "%-12s %-11s %-9s %9s %9s %10s %10s %10s %21s %6s %11s %11s %10s %10s\n", "method", "scene", "tess",
                "triangles", "pixels", "setup_ms", "shared_ms", "frame_ms", "frame_ms 95%", "rounds", "tan_mean°", "tan_max°", "rmse",
                "max_err");
  std::string s = line;
  for (const BenchRow& r : rows) {
    char ci[64] = "-";
    if (!std::isnan(r.frameMsCiLow)) std::snprintf(ci, sizeof ci, "[%.3f, %.3f]", r.frameMsCiLow, r.frameMsCiHigh);
    std::snprintf(line, sizeof line, "%-12s %-11s %-9s %9zu %9zu %10.3f %10.3f %10.3f %21s %6d %11s %11s %10.3e %10.3e\n", r.method.c_str(),
                  r.scene.c_str(), tessText(r.tess).c_str(), r.triangles, r.pixels, r.setupMs, r.sharedSetupMs, r.frameMsMedian, ci, r.runs,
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
