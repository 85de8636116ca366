#include "app/study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include <gsbump/core/height_map.h>
#include "app/demo.h"
#include "app/png_io.h"
#include "app/scene_options.h"
#include "app/session.h"
#include "check/comparison.h"
#include "platform/context.h"
#include "render/debug_views.h"
#include "render/renderer.h"
#include "scene/mesh_scene.h"
#include "verify/error_budget.h"
#include "verify/image_compare.h"
#include "verify/reference_shading.h"

namespace gsb {
namespace fs = std::filesystem;

std::vector<StudyImage> studyImageList() {
  std::vector<StudyImage> list = {
      {"height.png", "height map of the first material (grey, 1 = high)"},
      {"normal-map.png", "the normal map made from it: rgb = n * 0.5 + 0.5, tangent space"},
  };
  // One shaded image per method the registry offers to the study, then the frame lines of
  // those with a geometry-stage frame of their own.
  for (const Method& m : kMethods)
    if (m.available & kInStudy) list.push_back({studyShadedFile(m.id), std::string(m.name) + ": " + std::string(m.summary)});
  list.push_back({"view-normal-map.png", "perturbed normal in object space, n_obj * 0.5 + 0.5 (gs frame)"});
  for (const Method& m : kMethods)
    if ((m.available & kInStudy) && m.frameShownAs == m.id)
      list.push_back({studyFramesFile(m.id),
                      "per-triangle frame at the centroid: T red, B green, N blue (" + std::string(m.name) + ", geometry shader lines)"});
  const std::vector<StudyImage> rest = {
      {"view-handedness.png", "handedness per triangle: green w = +1, red w = -1 (mirrored UVs)"},
      {"view-fallback.png", "fallback overlay: flagged triangles coloured, NaN/Inf pixels magenta"},
      {"heat-gs-vs-cpu.png", "|gs - cpu| as a heat map, scaled to max(largest difference, tolerance)"},
      {"heat-gs-kilgard-vs-gs.png", "|gs-kilgard - gs| as a heat map, scaled the same way"},
      {"shaded-gs-cube.png", "gs with l, v, h normalised by a 32x32-per-face normalization cube map"},
      {"heat-cube-vs-normalize.png", "|cube map - normalize()| as a heat map: the cube map's error"},
  };
  list.insert(list.end(), rest.begin(), rest.end());
  return list;
}

std::string studyShadedFile(Path p) { return "shaded-" + std::string(pathName(p)) + ".png"; }
std::string studyFramesFile(Path p) { return p == Path::kGs ? "view-frames.png" : "view-frames-" + std::string(pathName(p)) + ".png"; }

namespace {

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

ImageF toImageF(const ImageRGBA8& img) {
  ImageF out(img.width, img.height, 4);
  for (std::size_t i = 0; i < img.data.size(); ++i) out.data[i] = float(img.data[i]) / 255.0f;
  return out;
}

ImageF greyImage(const ImageF& h) {
  ImageF out(h.width, h.height, 4);
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x) {
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = h.at(x, y, 0);
      out.at(x, y, 3) = 1.0f;
    }
  return out;
}

double maxRgb(const DiffStats& d) { return std::max({d.maxAbs[0], d.maxAbs[1], d.maxAbs[2]}); }

ImageF heat(const ImageF& a, const ImageF& b, double tolerance, double* maxDiff) {
  const DiffStats d = compareImages(a, b, tolerance);
  *maxDiff = maxRgb(d);
  std::vector<glm::dvec4> ref(b.data.size() / 4);
  for (std::size_t p = 0; p < ref.size(); ++p) ref[p] = glm::dvec4(b.data[4 * p], b.data[4 * p + 1], b.data[4 * p + 2], b.data[4 * p + 3]);
  return heatMap(a, ref, std::vector<double>(ref.size(), std::max(*maxDiff, tolerance)));
}

double angleDeg(glm::vec3 a, glm::vec3 b) {
  const double la = glm::length(glm::dvec3(a)), lb = glm::length(glm::dvec3(b));
  if (!(la > 0) || !(lb > 0)) return 0;
  const double c = std::clamp(glm::dot(glm::dvec3(a), glm::dvec3(b)) / (la * lb), -1.0, 1.0);
  return glm::degrees(std::acos(c));
}

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

// The images of the study and the differences measured while making them.
struct StudyImages {
  std::map<std::string, ImageF> images;          // file name -> image
  double tolerance = 0;                          // the scene's channel tolerance (the heat maps' scale)
  PairJudgement gsCpuVerdict;                    // gs vs cpu judged as compare judges it (check/pair_verdict.h)
  double gsCpu = 0, kilgardGs = 0, cubeErr = 0;  // largest rgb difference of each heat map's pair
};

// The inputs (the height map of the first material and the normal map made from it), the
// shaded paths and the debug views (the same code as the demo's views), the heat maps and
// the normalization cube map's error.
Status renderStudyImages(Renderer& r, const Scene& scene, int w, int h, StudyImages& out) {
  std::map<std::string, ImageF>& images = out.images;
  const bool stucco = !scene.materials.empty() && scene.materials[0].name == "stucco";
  images["height.png"] = greyImage(stucco ? makeStuccoHeight(256) : makeBrickHeight(256));
  if (!scene.materials.empty() && scene.materials[0].normalMap) images["normal-map.png"] = toImageF(*scene.materials[0].normalMap);
  struct Job {
    std::string file;
    DemoView view;
    Path path;
  };
  std::vector<Job> jobs;  // the registry's study methods (shaded, and frame lines where their own), then gs's views
  for (const Method& m : kMethods)
    if (m.available & kInStudy) jobs.push_back({studyShadedFile(m.id), DemoView::kShaded, m.id});
  for (const Method& m : kMethods)
    if ((m.available & kInStudy) && m.frameShownAs == m.id) jobs.push_back({studyFramesFile(m.id), DemoView::kFrames, m.id});
  jobs.push_back({"view-normal-map.png", DemoView::kNormalMap, Path::kGs});
  jobs.push_back({"view-handedness.png", DemoView::kHandedness, Path::kGs});
  jobs.push_back({"view-fallback.png", DemoView::kFallback, Path::kGs});
  DebugViews views;
  for (const Job& j : jobs) {
    auto img = renderDemoView(r, views, scene, j.view, j.path, Path::kCpu, w, h);
    if (!img.isOk()) return img.status();
    images[j.file] = std::move(img->image);
  }
  const double tol = out.tolerance = sceneBudget(scene).channelTolerance;
  images["heat-gs-vs-cpu.png"] = heat(images["shaded-gs.png"], images["shaded-cpu.png"], tol, &out.gsCpu);
  auto budget = pairBudgetFor(r, scene, Path::kGs, w, h);
  if (!budget.isOk()) return budget.status();
  out.gsCpuVerdict = judgePair(images["shaded-gs.png"], images["shaded-cpu.png"], budget.value());
  images["heat-gs-kilgard-vs-gs.png"] = heat(images["shaded-gs-kilgard.png"], images["shaded-gs.png"], tol, &out.kilgardGs);
  // The normalization cube map (kFeatureCubeNormalize), 32x32 per face as in bench.
  Scene cube = scene;
  cube.features |= kFeatureCubeNormalize;
  cube.normalizeCube = makeNormalizationCubeMap(32);
  auto cubeImg = r.render(cube, Path::kGs, w, h);
  if (!cubeImg.isOk()) return cubeImg.status();
  images["shaded-gs-cube.png"] = std::move(cubeImg.value());
  images["heat-cube-vs-normalize.png"] = heat(images["shaded-gs-cube.png"], images["shaded-gs.png"], tol, &out.cubeErr);
  return Status::ok();
}

// frames.csv and what the summary says about it.
struct FrameTable {
  std::string csv;
  std::size_t triangles = 0, mirrored = 0, flagged = 0;
  double kilgardMaxDeg = 0, kilgardSumDeg = 0;
};

// Per-triangle frames from the frame capture (transform feedback), corner 0 of each
// triangle, with Kilgard's frame at the same corner for comparison.
Result<FrameTable> frameTable(Renderer& r, const Scene& scene) {
  auto gsFrames = r.captureFrames(scene, Path::kGs);
  if (!gsFrames.isOk()) return gsFrames.status();
  auto kgFrames = r.captureFrames(scene, Path::kGsKilgard);
  if (!kgFrames.isOk()) return kgFrames.status();
  FrameTable f;
  f.csv = "draw,triangle,t_x,t_y,t_z,b_x,b_y,b_z,n_x,n_y,n_z,handedness,flags,kilgard_t_deg,kilgard_b_deg\n";
  for (std::size_t d = 0; d < gsFrames->size(); ++d) {
    const std::vector<CapturedCorner>& g = gsFrames.value()[d];
    const std::vector<CapturedCorner>& k = kgFrames.value()[d];
    for (std::size_t t = 0; t + 2 < g.size(); t += 3) {
      const CapturedCorner& c = g[t];
      const int flags = g[t].flags | g[t + 1].flags | g[t + 2].flags;
      const int hand = glm::dot(glm::cross(c.t, c.b), c.n) < 0 ? -1 : 1;
      const double kt = angleDeg(c.t, k[t].t), kb = angleDeg(c.b, k[t].b);
      char row[400];
      std::snprintf(row, sizeof row, "%zu,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%.6g,%.6g\n", d, t / 3, c.t.x, c.t.y,
                    c.t.z, c.b.x, c.b.y, c.b.z, c.n.x, c.n.y, c.n.z, hand, flags, kt, kb);
      f.csv += row;
      ++f.triangles;
      f.mirrored += hand < 0;
      f.flagged += flags != 0;
      f.kilgardMaxDeg = std::max(f.kilgardMaxDeg, kt);
      f.kilgardSumDeg += kt;
    }
  }
  return f;
}

std::string studySummary(const Scene& scene, int w, int h, const StudyImages& im, const FrameTable& f) {
  return "scene " + scene.name + ", " + std::to_string(w) + "x" + std::to_string(h) + ", " + std::to_string(f.triangles) + " triangles (" +
         std::to_string(f.mirrored) + " mirrored, " + std::to_string(f.flagged) + " with a fallback); gs vs cpu max " + sci(im.gsCpu) +
         ": " + verdictName(im.gsCpuVerdict.verdict()) + ", " + std::to_string(im.gsCpuVerdict.over) + " px over the pair budget (max " +
         sci(im.gsCpuVerdict.maxOverBudget) + " of it); gs-kilgard vs gs max " + sci(im.kilgardGs) +
         ", Kilgard's T off Lengyel's by up to " + sci(f.kilgardMaxDeg) + " deg (mean " +
         sci(f.triangles ? f.kilgardSumDeg / double(f.triangles) : 0.0) + "); cube map vs normalize() max " + sci(im.cubeErr);
}

std::string studyHtml(const Scene& scene, int w, int h, const std::string& summary, const std::map<std::string, ImageF>& images) {
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>gsbump study: " + htmlEscape(scene.name) +
                     "</title>\n<style>body{font-family:sans-serif;background:#222;color:#ddd}figure{display:inline-block;margin:8px;"
                     "width:" +
                     std::to_string(std::max(w, 256)) +
                     "px;vertical-align:top}img{image-rendering:pixelated;width:100%}"
                     "figcaption{font-size:13px}a{color:#8cf}</style></head><body>\n<h1>gsbump study: " +
                     htmlEscape(scene.name) + "</h1>\n<p>" + htmlEscape(scene.description) + "</p>\n<p>" + htmlEscape(summary) +
                     "</p>\n<p>Per-triangle frames from the geometry shader's frame capture: <a href=\"frames.csv\">frames.csv</a> "
                     "(corner 0 of each triangle; handedness = sign(dot(cross(T, B), N)); flags = FrameFlag bits of the three "
                     "corners; kilgard_*_deg = angle to Kilgard's frame at the same corner).</p>\n";
  for (const StudyImage& i : studyImageList()) {
    if (!images.count(i.file)) continue;
    html += "<figure><img src=\"" + i.file + "\" alt=\"" + htmlEscape(i.caption) + "\"><figcaption><b>" + i.file +
            "</b>: " + htmlEscape(i.caption) + "</figcaption></figure>\n";
  }
  html += "<p>Made by <code>gsbump study --scene " + htmlEscape(scene.name) + " --out DIR --size " + std::to_string(w) + "x" +
          std::to_string(h) + "</code>.</p>\n</body></html>\n";
  return html;
}

// Renders, captures and writes everything into `dir` (which exists); prints the summary.
Status writeStudy(Renderer& r, const Scene& scene, int w, int h, const fs::path& dir) {
  StudyImages im;
  if (Status st = renderStudyImages(r, scene, w, h, im); !st) return st;
  auto frames = frameTable(r, scene);
  if (!frames.isOk()) return frames.status();
  for (const auto& [file, img] : im.images)
    if (Status st = writePng((dir / file).string(), img); !st) return st;
  if (Status st = writeTextFile((dir / "frames.csv").string(), frames->csv); !st) return st;
  const std::string summary = studySummary(scene, w, h, im, frames.value());
  if (Status st = writeTextFile((dir / "index.html").string(), studyHtml(scene, w, h, summary, im.images)); !st) return st;
  if (Status st = r.debugLog().take("study"); !st) return st;
  std::printf("study: %s\nstudy: wrote %zu images, frames.csv and index.html to %s\n", summary.c_str(), im.images.size(),
              dir.string().c_str());
  return Status::ok();
}

}  // namespace

int runStudy(const Args& a) {
  const auto out = a.get("out");
  const auto sceneName = a.has("mesh") ? std::optional<std::string>("mesh") : a.get("scene");
  if (!sceneName || !out) return fail(makeError(ErrorCode::kUsage, "study needs --scene S (or --mesh FILE) and --out DIR"));
  auto sizeOrError = sizeOf(a, {256, 256}, 4096);
  if (!sizeOrError.isOk()) return fail(sizeOrError.status());
  const glm::ivec2 size = sizeOrError.value();
  auto backend = backendOf(a);
  if (!backend.isOk()) return fail(backend.status());
  if (Status st = checkOutputDir(*out); !st) return fail(makeError(st.code, "--out: " + st.message));  // before any work
  auto options = sceneOptionsOf(a);  // --tess, --mesh (the command table keeps the rest out)
  if (!options.isOk()) return fail(options.status());
  auto built = io::buildSceneOrMesh(*sceneName, options.value());
  if (!built.isOk()) return fail(built.status());
  printLoadMessages(built.value());
  const Scene& scene = built.value().scene;
  const fs::path dir(*out);

  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return fail(session.status());
  Renderer& r = *session->renderer;
  // The directory is made once the context exists, so a failed start leaves nothing behind.
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail(makeError(ErrorCode::kIo, "--out: cannot create '" + *out + "': " + ec.message()));
  if (Status st = checkWritable((dir / "index.html").string()); !st) return fail(makeError(st.code, "--out: " + st.message));
  if (Status st = writeStudy(r, scene, size.x, size.y, dir); !st) return fail(st);
  return 0;
}

}  // namespace gsb
