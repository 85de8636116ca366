#include "check/bench_displacement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/svg_plot.h"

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
    for (int c = 0; c < 3; ++c) drop = std::max(drop, double(plain.data[4 * p + std::size_t(c)]) - double(shadowed.data[4 * p + std::size_t(c)]));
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

}  // namespace

Result<std::vector<DisplacementRow>> runDisplacementBench(Renderer& renderer, const BenchOptions& o) {
  const int side = o.quick ? 128 : 512;
  const int runs = o.runs > 0 ? o.runs : (o.quick ? 3 : 7);
  const std::vector<int> levels = o.quick ? std::vector<int>{8, 32} : std::vector<int>{16, 32, 64, 128, 256, 512, 1024};
  const auto build = [](SceneOptions so) { return buildScene("brick-wall", so); };
  SceneOptions bumpOptions;
  bumpOptions.bumpStrength = matchingBumpStrength(kBenchDisplaceAmount);
  auto bump = build(bumpOptions);
  bumpOptions.shadows = true;
  auto bumpShadowed = build(bumpOptions);
  if (!bump.isOk()) return bump.status();
  if (!bumpShadowed.isOk()) return bumpShadowed.status();
  auto bumpVis = renderer.renderVisibility(bump.value(), side, side);
  if (!bumpVis.isOk()) return bumpVis.status();
  auto bumpPass = renderer.prepare(bump.value(), Path::kGs, side, side);
  if (!bumpPass.isOk()) return bumpPass.status();
  bumpPass.value()->draw();
  const ImageF bumpImage = bumpPass.value()->read();
  const Scene bumpFar = headOn(bump.value());
  auto farVis = renderer.renderVisibility(bumpFar, side, side);
  if (!farVis.isOk()) return farVis.status();
  auto farImage = renderer.render(bumpFar, Path::kGs, side, side);
  if (!farImage.isOk()) return farImage.status();

  std::vector<DisplacementRow> rows;
  std::vector<double> bumpTimes;
  for (int level : levels) {
    SceneOptions so;
    so.displace = kBenchDisplaceAmount;
    so.tess = glm::ivec2(level, level);
    auto disp = build(so);
    so.shadows = true;
    auto dispShadowed = build(so);
    if (!disp.isOk()) return disp.status();
    if (!dispShadowed.isOk()) return dispShadowed.status();
    auto vis = renderer.renderVisibility(surfaceScene(disp.value()), side, side);
    if (!vis.isOk()) return vis.status();
    const std::vector<bool> mask = interiorMask(bumpVis.value(), vis.value(), kEdgeMargin);
    const Scene dispFar = headOn(disp.value());
    auto visFar = renderer.renderVisibility(surfaceScene(dispFar), side, side);
    if (!visFar.isOk()) return visFar.status();
    const std::vector<bool> maskFar = interiorMask(farVis.value(), visFar.value(), kEdgeMargin);
    // Prepare, then time interleaved: one frame of each per round.
    std::vector<std::unique_ptr<PreparedPass>> passes;
    for (const Scene* s : {&disp.value(), &dispShadowed.value()})
      for (Path p : {Path::kGs, Path::kCpu}) {
        auto pass = renderer.prepare(*s, p, side, side);
        if (!pass.isOk()) return pass.status();
        passes.push_back(std::move(pass.value()));
      }
    auto far = renderer.prepare(dispFar, Path::kGs, side, side);
    if (!far.isOk()) return far.status();
    passes.push_back(std::move(far.value()));
    for (const auto& p : passes) p->timedDraw();
    std::vector<std::vector<double>> times(passes.size());
    for (int r = 0; r < runs; ++r) {
      bumpTimes.push_back(bumpPass.value()->timedDraw());
      for (std::size_t i = 0; i < passes.size(); ++i) times[i].push_back(passes[i]->timedDraw());
    }
    for (std::size_t i = 0; i < 2; ++i) {
      DisplacementRow row;
      row.method = i == 0 ? "displaced-gs" : "displaced-cpu";
      row.tess = level;
      row.triangles = disp->meshes[0].triangleCount();
      row.pixels = std::size_t(side) * std::size_t(side);
      row.setupMs = passes[i]->setupMs;
      row.frameMsMedian = median(times[i]);
      row.shadowFrameMsMedian = median(times[i + 2]);
      row.runs = runs;
      const ImageF img = passes[i]->read();
      const Diff d = difference(img, bumpImage, mask);
      row.diffRmse = d.rmse, row.diffMax = d.max, row.comparedPixels = d.pixels;
      row.shadowedFraction = shadowedFraction(img, passes[i + 2]->read(), vis.value());
      rows.push_back(row);
    }
    DisplacementRow row;
    row.method = "displaced-gs-head-on";
    row.tess = level, row.triangles = disp->meshes[0].triangleCount(), row.pixels = std::size_t(side) * std::size_t(side);
    row.setupMs = passes[4]->setupMs, row.frameMsMedian = median(times[4]), row.runs = runs;
    const Diff d = difference(passes[4]->read(), farImage.value(), maskFar);
    row.diffRmse = d.rmse, row.diffMax = d.max, row.comparedPixels = d.pixels;
    row.shadowedFraction = NAN;
    rows.push_back(row);
    if (o.progress) o.progress(std::size_t(&level - &levels[0] + 1), levels.size());
    if (Status st = renderer.debugLog().take("displacement bench"); !st) return st;
  }
  DisplacementRow b;
  b.method = "bump-gs", b.tess = 1, b.triangles = bump->meshes[0].triangleCount();
  b.pixels = std::size_t(side) * std::size_t(side);
  b.setupMs = bumpPass.value()->setupMs, b.frameMsMedian = median(bumpTimes), b.runs = int(bumpTimes.size());
  auto shadowPass = renderer.prepare(bumpShadowed.value(), Path::kGs, side, side);
  if (!shadowPass.isOk()) return shadowPass.status();
  std::vector<double> st;
  for (int r = 0; r < runs; ++r) st.push_back(shadowPass.value()->timedDraw());
  b.shadowFrameMsMedian = median(st);
  b.shadowedFraction = shadowedFraction(bumpImage, shadowPass.value()->read(), bumpVis.value());
  rows.insert(rows.begin(), b);
  return rows;
}

std::string displacementCsv(const std::vector<DisplacementRow>& rows) {
  std::string s = "method,tess,triangles,pixels,compared_pixels,setup_ms,frame_ms_median,shadow_frame_ms_median,runs,"
                  "diff_rmse_vs_bump,diff_max_vs_bump,shadowed_fraction\n";
  char line[400];
  for (const DisplacementRow& r : rows) {
    char shadowed[32] = "";
    if (!std::isnan(r.shadowedFraction)) std::snprintf(shadowed, sizeof shadowed, "%.4g", r.shadowedFraction);
    std::snprintf(line, sizeof line, "%s,%d,%zu,%zu,%zu,%.4g,%.4g,%.4g,%d,%.4g,%.4g,%s\n", r.method.c_str(), r.tess, r.triangles,
                  r.pixels, r.comparedPixels, r.setupMs, r.frameMsMedian, r.shadowFrameMsMedian, r.runs, r.diffRmse, r.diffMax,
                  shadowed);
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
