#include "check/bench_displacement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "verify/svg_plot.h"

namespace gsb {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

// Covered by the visibility buffer and at least `margin` pixels from any background pixel.
std::vector<bool> interiorMask(const VisibilityBuffer& a, const VisibilityBuffer& b, int margin) {
  const int w = a.width, h = a.height;
  std::vector<bool> covered(std::size_t(w) * h), inner(covered.size(), false);
  for (std::size_t p = 0; p < covered.size(); ++p) covered[p] = a.texels[p].w > 0 && b.texels[p].w > 0;
  for (int y = margin; y < h - margin; ++y)
    for (int x = margin; x < w - margin; ++x) {
      bool ok = true;
      for (int dy = -margin; dy <= margin && ok; ++dy)
        for (int dx = -margin; dx <= margin && ok; ++dx) ok = covered[std::size_t(y + dy) * w + std::size_t(x + dx)];
      inner[std::size_t(y) * w + std::size_t(x)] = ok;
    }
  return inner;
}

struct Diff {
  double rmse = 0, max = 0;
  std::size_t pixels = 0;
};

Diff difference(const ImageF& a, const ImageF& b, const std::vector<bool>& mask) {
  Diff d;
  double sum = 0;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    ++d.pixels;
    for (int c = 0; c < 3; ++c) {
      const double e = double(a.data[4 * p + std::size_t(c)]) - double(b.data[4 * p + std::size_t(c)]);
      sum += e * e, d.max = std::max(d.max, std::abs(e));
    }
  }
  d.rmse = d.pixels ? std::sqrt(sum / double(3 * d.pixels)) : 0.0;
  return d;
}

double shadowedFraction(const ImageF& plain, const ImageF& shadowed, const VisibilityBuffer& vis) {
  std::size_t covered = 0, dark = 0;
  for (std::size_t p = 0; p < vis.texels.size(); ++p) {
    if (!(vis.texels[p].w > 0)) continue;
    ++covered;
    double drop = 0;
    for (int c = 0; c < 3; ++c)
      drop = std::max(drop, double(plain.data[4 * p + std::size_t(c)]) - double(shadowed.data[4 * p + std::size_t(c)]));
    dark += drop > 0.01 ? 1 : 0;
  }
  return covered ? double(dark) / double(covered) : 0.0;
}

// The brick wall seen head-on from far away through a narrow frustum: nearly
// orthographic, so displacing along the view direction moves no pixel (parallax below
// 1/300 of the displacement) and what is left of the difference is the normals.
Scene headOn(Scene s) {
  s.camera.eye = {0.0f, 0.0f, 300.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.up = {0.0f, 1.0f, 0.0f};
  s.camera.fovyDegrees = 2.0f * glm::degrees(std::atan(1.05f / 300.0f));
  s.camera.nearPlane = 250.0f, s.camera.farPlane = 350.0f;
  return s;
}

// The brick wall with `so`, and the same with --shadows.
Status buildWall(SceneOptions so, Scene& plain, Scene& shadowed) {
  auto a = buildScene("brick-wall", so);
  so.shadows = true;
  auto b = buildScene("brick-wall", so);
  if (!a.isOk()) return a.status();
  if (!b.isOk()) return b.status();
  plain = std::move(a.value()), shadowed = std::move(b.value());
  return Status::ok();
}

// The bump-mapped wall every displaced row is measured against: its scene (plain and
// shadowed), visibility, prepared pass and image, and the same seen head-on. Filled in
// place and never moved: the prepared pass points at `scene` (renderer.h).
struct BumpReference {
  BumpReference() = default;
  BumpReference(const BumpReference&) = delete;
  BumpReference& operator=(const BumpReference&) = delete;
  Scene scene, shadowed, farScene;
  VisibilityBuffer vis, farVis;
  std::unique_ptr<PreparedPass> pass;
  ImageF image, farImage;
  std::vector<double> times;  // the pass's frame times, one per timing round of every level
};

Status prepareBumpReference(Renderer& renderer, int side, BumpReference& ref) {
  SceneOptions so;
  so.bumpStrength = matchingBumpStrength(kBenchDisplaceAmount);
  if (Status st = buildWall(so, ref.scene, ref.shadowed); !st) return st;
  auto vis = renderer.renderVisibility(ref.scene, side, side);
  if (!vis.isOk()) return vis.status();
  ref.vis = std::move(vis.value());
  auto pass = renderer.prepare(ref.scene, Path::kGs, side, side);
  if (!pass.isOk()) return pass.status();
  ref.pass = std::move(pass.value());
  ref.pass->draw();
  ref.image = ref.pass->read();
  ref.farScene = headOn(ref.scene);
  auto farVis = renderer.renderVisibility(ref.farScene, side, side);
  if (!farVis.isOk()) return farVis.status();
  ref.farVis = std::move(farVis.value());
  auto farImage = renderer.render(ref.farScene, Path::kGs, side, side);
  if (!farImage.isOk()) return farImage.status();
  ref.farImage = std::move(farImage.value());
  return Status::ok();
}

// The displaced wall at one tessellation, plain and shadowed, and its visibility near and
// head-on with the interior masks against the bump-mapped wall. Passes prepared from it
// (displacedPasses) point at its scenes: they must not outlive it or see it moved.
struct DisplacedWall {
  Scene scene, shadowed, farScene;
  VisibilityBuffer vis;
  std::vector<bool> mask, maskFar;
};

Result<DisplacedWall> displacedWall(Renderer& renderer, const BumpReference& ref, int level, int side) {
  SceneOptions so;
  so.displace = kBenchDisplaceAmount;
  so.tess = glm::ivec2(level, level);
  DisplacedWall w;
  if (Status st = buildWall(so, w.scene, w.shadowed); !st) return st;
  auto vis = renderer.renderVisibility(surfaceScene(w.scene), side, side);
  if (!vis.isOk()) return vis.status();
  w.vis = std::move(vis.value());
  w.mask = interiorMask(ref.vis, w.vis, kEdgeMargin);
  w.farScene = headOn(w.scene);
  auto visFar = renderer.renderVisibility(surfaceScene(w.farScene), side, side);
  if (!visFar.isOk()) return visFar.status();
  w.maskFar = interiorMask(ref.farVis, visFar.value(), kEdgeMargin);
  return w;
}

// Passes 0, 1: gs, cpu; 2, 3: the same with shadows; 4: gs head-on.
Result<std::vector<std::unique_ptr<PreparedPass>>> displacedPasses(Renderer& renderer, const DisplacedWall& w, int side) {
  std::vector<std::unique_ptr<PreparedPass>> passes;
  for (const Scene* s : {&w.scene, &w.shadowed})
    for (Path p : {Path::kGs, Path::kCpu}) {
      auto pass = renderer.prepare(*s, p, side, side);
      if (!pass.isOk()) return pass.status();
      passes.push_back(std::move(pass.value()));
    }
  auto far = renderer.prepare(w.farScene, Path::kGs, side, side);
  if (!far.isOk()) return far.status();
  passes.push_back(std::move(far.value()));
  return passes;
}

// The three rows of one tessellation (displaced-gs, displaced-cpu, displaced-gs-head-on),
// timed interleaved with the bump-mapped pass: one frame of each per round.
Status levelRows(Renderer& renderer, BumpReference& ref, int level, int side, int runs, std::vector<DisplacementRow>& rows) {
  auto wall = displacedWall(renderer, ref, level, side);
  if (!wall.isOk()) return wall.status();
  auto prepared = displacedPasses(renderer, wall.value(), side);
  if (!prepared.isOk()) return prepared.status();
  const std::vector<std::unique_ptr<PreparedPass>>& passes = prepared.value();
  for (const auto& p : passes) p->timedDraw();
  std::vector<std::vector<double>> times(passes.size());
  for (int r = 0; r < runs; ++r) {
    ref.times.push_back(ref.pass->timedDraw());
    for (std::size_t i = 0; i < passes.size(); ++i) times[i].push_back(passes[i]->timedDraw());
  }
  DisplacementRow row;
  row.tess = level, row.triangles = wall->scene.meshes[0].triangleCount(), row.pixels = std::size_t(side) * std::size_t(side);
  row.runs = runs;
  for (std::size_t i = 0; i < 2; ++i) {
    row.method = i == 0 ? "displaced-gs" : "displaced-cpu";
    row.setupMs = passes[i]->setupMs;
    row.frameMsMedian = median(times[i]);
    row.shadowFrameMsMedian = median(times[i + 2]);
    const ImageF img = passes[i]->read();
    const Diff d = difference(img, ref.image, wall->mask);
    row.diffRmse = d.rmse, row.diffMax = d.max, row.comparedPixels = d.pixels;
    row.shadowedFraction = shadowedFraction(img, passes[i + 2]->read(), wall->vis);
    rows.push_back(row);
  }
  row.method = "displaced-gs-head-on";
  row.setupMs = passes[4]->setupMs, row.frameMsMedian = median(times[4]), row.shadowFrameMsMedian = 0;
  const Diff d = difference(passes[4]->read(), ref.farImage, wall->maskFar);
  row.diffRmse = d.rmse, row.diffMax = d.max, row.comparedPixels = d.pixels;
  row.shadowedFraction = NAN;
  rows.push_back(row);
  return Status::ok();
}

// The bump-gs row: the reference's own times over every level, and its shadowed pass.
Result<DisplacementRow> bumpRow(Renderer& renderer, const BumpReference& ref, int side, int runs) {
  DisplacementRow b;
  b.method = "bump-gs", b.tess = 1, b.triangles = ref.scene.meshes[0].triangleCount();
  b.pixels = std::size_t(side) * std::size_t(side);
  b.setupMs = ref.pass->setupMs, b.frameMsMedian = median(ref.times), b.runs = int(ref.times.size());
  auto shadowPass = renderer.prepare(ref.shadowed, Path::kGs, side, side);
  if (!shadowPass.isOk()) return shadowPass.status();
  std::vector<double> st;
  for (int r = 0; r < runs; ++r) st.push_back(shadowPass.value()->timedDraw());
  b.shadowFrameMsMedian = median(st);
  b.shadowedFraction = shadowedFraction(ref.image, shadowPass.value()->read(), ref.vis);
  return b;
}

}  // namespace

Result<std::vector<DisplacementRow>> runDisplacementBench(Renderer& renderer, const BenchOptions& o) {
  const int side = o.quick ? 128 : 512;
  const int runs = o.runs > 0 ? o.runs : (o.quick ? 3 : 7);
  const std::vector<int> levels = o.quick ? std::vector<int>{8, 32} : std::vector<int>{16, 32, 64, 128, 256, 512, 1024};
  BumpReference ref;
  if (Status st = prepareBumpReference(renderer, side, ref); !st) return st;
  std::vector<DisplacementRow> rows;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (Status st = levelRows(renderer, ref, levels[i], side, runs, rows); !st) return st;
    if (o.progress) o.progress(i + 1, levels.size());
    if (Status st = renderer.debugLog().take("displacement bench"); !st) return st;
  }
  auto bump = bumpRow(renderer, ref, side, runs);
  if (!bump.isOk()) return bump.status();
  rows.insert(rows.begin(), bump.value());
  return rows;
}

std::string displacementCsv(const std::vector<DisplacementRow>& rows) {
  std::string s =
      "method,tess,triangles,pixels,compared_pixels,setup_ms,frame_ms_median,shadow_frame_ms_median,runs,"
      "diff_rmse_vs_bump,diff_max_vs_bump,shadowed_fraction\n";
  char line[400];
  for (const DisplacementRow& r : rows) {
    char shadowed[32] = "";
    if (!std::isnan(r.shadowedFraction)) std::snprintf(shadowed, sizeof shadowed, "%.4g", r.shadowedFraction);
    std::snprintf(line, sizeof line, "%s,%d,%zu,%zu,%zu,%.4g,%.4g,%.4g,%d,%.4g,%.4g,%s\n", r.method.c_str(), r.tess, r.triangles, r.pixels,
                  r.comparedPixels, r.setupMs, r.frameMsMedian, r.shadowFrameMsMedian, r.runs, r.diffRmse, r.diffMax, shadowed);
    s += line;
  }
  return s;
}

std::string displacementTable(const std::vector<DisplacementRow>& rows) {
  char line[400];
  std::snprintf(line, sizeof line, "%-20s %6s %9s %10s %10s %12s %11s %11s %9s\n", "method", "tess", "triangles", "setup_ms", "frame_ms",
                "shadow_ms", "rmse_vs_bump", "max_vs_bump", "shadowed");
  std::string s = line;
  for (const DisplacementRow& r : rows) {
    char shadowMs[32] = "-", shadowed[32] = "-";
    if (r.shadowFrameMsMedian > 0) std::snprintf(shadowMs, sizeof shadowMs, "%.3f", r.shadowFrameMsMedian);
    if (!std::isnan(r.shadowedFraction)) std::snprintf(shadowed, sizeof shadowed, "%.2f%%", 100.0 * r.shadowedFraction);
    std::snprintf(line, sizeof line, "%-20s %6d %9zu %10.3f %10.3f %12s %11.3e %11.3e %9s\n", r.method.c_str(), r.tess, r.triangles,
                  r.setupMs, r.frameMsMedian, shadowMs, r.diffRmse, r.diffMax, shadowed);
    s += line;
  }
  return s;
}

std::string displacementPlotSvg(const std::vector<DisplacementRow>& rows) {
  std::vector<PlotSeries> series;
  for (const char* m : {"displaced-gs", "displaced-cpu", "displaced-gs-head-on"}) {
    PlotSeries s;
    s.name = m;
    for (const DisplacementRow& r : rows)
      if (r.method == m) s.x.push_back(r.frameMsMedian), s.y.push_back(r.diffRmse), s.labels.push_back(std::to_string(r.triangles));
    series.push_back(std::move(s));
  }
  const int side = rows.empty() ? 0 : int(std::lround(std::sqrt(double(rows[0].pixels))));
  return logLogPlotSvg("brick wall " + std::to_string(side) + "x" + std::to_string(side) +
                           ": displaced (1/64) vs bump mapped (labels: triangles)",
                       "median frame time, ms (llvmpipe)", "RMSE against the bump-mapped image", series);
}

}  // namespace gsb
