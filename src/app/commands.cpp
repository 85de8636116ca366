#include "app/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <optional>
#include <vector>

#include <unistd.h>

#include "app/args.h"
#include "check/bench.h"
#include "check/bench_displacement.h"
#include "check/authored_check.h"
#include "check/comparison.h"
#include "app/tangents_cmd.h"
#include "app/demo.h"
#include "app/png_io.h"
#include "app/scene_options.h"
#include "check/stability.h"
#include "app/study.h"
#include "platform/context.h"
#include "render/renderer.h"
#include "io/errors.h"
#include "io/mesh_scene.h"

namespace gsb {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxRenderSide = 8192;
constexpr const char* kDefaultSize = "512x512";

const char* kHelp = R"(gsbump: tangent-space bump mapping with the frame built in a geometry shader,
checked against a CPU Lengyel path.

usage:
  gsbump                      the main job: compare every scene through every path on egl
                              and osmesa and print the table (exit 1 if an equivalence fails)
  gsbump scenes               list the scenes
  gsbump render  --scene S --path P --out FILE.png [--size WxH]
  gsbump compare --scene S|all [--out-dir DIR] [--size WxH] [--json]
  gsbump stability [--json] [--mesh FILE]
                              the numerical-stability battery, robust vs naive, on egl and osmesa
                              (with --mesh: the file's mesh as one more case)
  gsbump bench [--quick] [--runs N] [--out-dir DIR] [--quiet] [--mesh FILE]
                              error against run time: CSV, table and log-log plots
  gsbump demo [--scene S] [--path P] [--view V] [--size WxH] [--frames N --screenshot FILE.png]
              [--window-shot FILE.png] [--script "KEYS"]
                              a window (GLFW, GL 4.5 core): orbit, light, scene/path/bump/view
                              switching, live gs-vs-cpu difference; H shows the keys; exit 3
                              without a display
  gsbump study --scene S|--mesh FILE --out DIR [--size WxH]
                              what docs/study shows, for any scene: per-triangle frames (CSV),
                              height, normal, frame, handedness and difference images, index.html
  gsbump tangents MESH --method cpu|cpu-smooth|gs|gs-kilgard --out FILE [--strict]
                              export tangents with handedness: FILE.csv and FILE.gltf
                              (docs/formats.md)
  gsbump help

common options:
  --backend egl|osmesa        headless GL 4.5 core backend (default egl; never switched)
  --tess S,T                  tessellation of parametric scenes (torus, grids)
  --normal-map FILE.png       replace every material's normal map
  --height-map FILE.png       replace every material's height map (red channel)
  --bump-strength X           height-map relief in texels (>= 0)
  --mesh FILE                 (render, compare) a Wavefront OBJ or glTF 2.0 (.gltf, .glb) file
                              as the scene, instead of --scene
  --strict                    with --mesh (and tangents): what the loader would skip or
                              replace with a warning (a missing MTL or texture, lines and
                              points, repaired normals) is an error instead (exit 2)
  --displace AMOUNT           displacement mapping (brick-wall, two-planes, torus): vertices move
                              along the normal by AMOUNT * height; normals from the displaced
                              triangles; default tessellation 128x128 (torus 384x128), at most
                              4194304 triangles
  --detail-bump               with --displace: keep the normal map on the displaced surface
  --shadows                   a shadow map for light 0, used by every path
  --orbit YAW,PITCH,DIST      (render, demo) camera around the scene's target, degrees and units
  --light X,Y,Z               (render, demo) world position of the first light
  --formulation robust|naive  frame setup of gs, gs-kilgard and cpu (default robust; naive = as published)
  --gl-debug                  KHR_debug output; high-severity messages fail the run
  --verbose                   log the context and GL_VENDOR / RENDERER / VERSION

paths: gs, gs-kilgard, cpu, cpu-smooth, analytic (torus only), derivative
exit codes: 0 ok, 1 failed check or GL failure, 2 usage or input error, 3 no GL context
)";

int fail(const Status& st) {
  std::fprintf(stderr, "gsbump: error: %s\n", st.message.c_str());
  return st.exitCode();
}

struct GlSession {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
};

Result<GlSession> openSession(Backend backend, const Args& args) {
#ifndef NDEBUG
  const bool debug = true;  // debug builds always run with KHR_debug output
#else
  const bool debug = args.has("gl-debug");
#endif
  GlSession s;
  auto ctx = createContext({backend, debug});
  if (!ctx.isOk()) return ctx.status();
  s.context = std::move(ctx.value());
  auto r = Renderer::create(s.context->getProcAddress(), debug);
  if (!r.isOk()) return makeError(r.status().code, "backend " + std::string(backendName(backend)) + ": " + r.status().message);
  s.renderer = std::move(r.value());
  if (args.has("verbose")) {
    const GlInfo& i = s.renderer->info();
    std::fprintf(stderr, "gsbump: %s\n  GL_VENDOR   %s\n  GL_RENDERER %s\n  GL_VERSION  %s\n", s.context->describe().c_str(),
                 i.vendor.c_str(), i.renderer.c_str(), i.version.c_str());
  }
  return s;
}

Result<Backend> backendOf(const Args& args) {
  const std::string name = args.get("backend").value_or("egl");
  const auto b = parseBackend(name);
  if (!b) return makeError(ErrorCode::kUsage, "--backend: unknown backend '" + name + "' (known: egl, osmesa)");
  return *b;
}

Result<glm::ivec2> sizeOf(const Args& args) { return parseSize("size", args.get("size").value_or(kDefaultSize), kMaxRenderSide); }

Result<Formulation> formulationOf(const Args& args) {
  const std::string f = args.get("formulation").value_or("robust");
  if (f == "robust") return Formulation::kRobust;
  if (f == "naive") return Formulation::kNaive;
  return makeError(ErrorCode::kUsage, "--formulation: unknown formulation '" + f + "' (known: robust, naive)");
}

std::vector<std::string> sceneNames(const std::string& which) {
  std::vector<std::string> names;
  if (which == "all")
    for (const SceneInfo& i : sceneCatalog()) names.push_back(i.name);
  else
    names.push_back(which);
  return names;
}

std::string pairName(const PairResult& p) { return std::string(pathName(p.a)) + ":" + std::string(pathName(p.b)); }

const char* verdict(const PairResult& p) { return !p.expectEqual ? "differs" : p.pass() ? "equal" : "FAIL"; }

void printHeader() {
  std::printf("%-11s %-7s %-15s %-8s %-32s %-32s %9s %10s\n", "scene", "backend", "pair", "verdict", "max_abs(r,g,b)",
              "mean_abs(r,g,b)", "over_tol", "tolerance");
}

void printPairLine(const ComparisonReport& r, Backend b, const PairResult& p) {
  char maxs[64], means[64];
  std::snprintf(maxs, sizeof maxs, "%.2e,%.2e,%.2e", p.diff.maxAbs[0], p.diff.maxAbs[1], p.diff.maxAbs[2]);
  std::snprintf(means, sizeof means, "%.2e,%.2e,%.2e", p.diff.meanAbs[0], p.diff.meanAbs[1], p.diff.meanAbs[2]);
  std::printf("%-11s %-7s %-15s %-8s %-32s %-32s %9lld %10.2e\n", r.scene.c_str(), std::string(backendName(b)).c_str(),
              pairName(p).c_str(), verdict(p), maxs, means, static_cast<long long>(p.diff.pixelsOverTolerance), p.diff.tolerance);
}

void printCheckHeader() {
  std::printf("%-11s %-7s %-28s %-7s %-12s %-12s %-10s %-14s %s\n", "scene", "backend", "check", "verdict", "max", "mean",
              "max/budget", "over_budget", "detail");
}

void printCheckLine(const ComparisonReport& r, Backend b, const BudgetCheck& c) {
  char maxs[32], means[32], detail[256] = "";
  long long over = 0, total = 0;
  if (c.isFrames) {
    const FrameCheckReport& f = c.frames;
    std::snprintf(maxs, sizeof maxs, "%.2edeg", std::max({f.tangent.maxDeg, f.bitangent.maxDeg, f.normal.maxDeg}));
    std::snprintf(means, sizeof means, "%.2edeg", f.tangent.meanDeg);
    over = (long long)f.cornersOverBudget, total = (long long)f.corners;
    const WorstTriangle* w = f.worst.empty() ? nullptr : &f.worst[0];
    std::string fallbacks;
    for (const auto& [flags, n] : f.fallbackCorners) fallbacks += (fallbacks.empty() ? "" : ", ") + frameFlagNames(flags) + " x" + std::to_string(n);
    std::snprintf(detail, sizeof detail, "T p99 %.2e, L max %.2e deg; handedness mismatches %zu; worst tri %zu (draw %d, cond %.3g, alpha %.3g); fallbacks: %s",
                  f.tangent.p99Deg, f.light.maxDeg, f.handednessMismatches, w ? w->triangle : 0, w ? w->draw : 0,
                  w ? w->condition : 0.0, w ? w->alpha : 0.0, fallbacks.empty() ? "none" : fallbacks.c_str());
  } else {
    const PixelCheck& p = c.pixels;
    std::snprintf(maxs, sizeof maxs, "%.2e", p.maxAbs);
    std::snprintf(means, sizeof means, "%.2e", p.meanAbs);
    over = (long long)p.pixelsOverBudget, total = (long long)p.covered;
    if (c.isPositions)
      std::snprintf(detail, sizeof detail, "corners not bit-equal to the CPU displacement: %zu; worst corner %d (draw %d)",
                    p.pixelsOverBudget, p.worstX, p.worstY);
    else
      std::snprintf(detail, sizeof detail, "worst pixel (%d,%d)", p.worstX, p.worstY);
  }
  char overs[40];
  std::snprintf(overs, sizeof overs, "%lld/%lld", over, total);
  std::printf("%-11s %-7s %-28s %-7s %-12s %-12s %-10.3g %-14s %s\n", r.scene.c_str(), std::string(backendName(b)).c_str(),
              c.name.c_str(), c.pass() ? "pass" : "FAIL", maxs, means, c.maxErrorOverBudget(), overs, detail);
  if (!c.pass() && c.isFrames && !c.frames.firstFailure.empty())
    std::printf("%-11s %-7s   first failure: %s\n", r.scene.c_str(), std::string(backendName(b)).c_str(), c.frames.firstFailure.c_str());
}

void printConvention(const ComparisonReport& r) {
  std::printf("%-11s frames: budget %.2e rad; kilgard vs lengyel (cpu, double): tangent max %.3f mean %.3f deg, "
              "bitangent max %.3f mean %.3f deg\n",
              r.scene.c_str(), r.budget.maxFrameAngle, r.convention.maxTangentDeg, r.convention.meanTangentDeg,
              r.convention.maxBitangentDeg, r.convention.meanBitangentDeg);
}

std::string jsonOf(const ComparisonReport& r, Backend b) {
  const auto arr = [](const std::array<double, 4>& a) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g, %.9g]", a[0], a[1], a[2], a[3]);
    return std::string(buf);
  };
  char head[512];
  std::snprintf(head, sizeof head,
                "{\"scene\": \"%s\", \"backend\": \"%s\", \"width\": %d, \"height\": %d, \"frame_budget_rad\": %.9g, "
                "\"convention\": {\"tangent_max_deg\": %.9g, \"tangent_mean_deg\": %.9g, \"bitangent_max_deg\": %.9g, "
                "\"bitangent_mean_deg\": %.9g}, \"pass\": %s, \"pairs\": [",
                r.scene.c_str(), std::string(backendName(b)).c_str(), r.width, r.height, r.budget.maxFrameAngle,
                r.convention.maxTangentDeg, r.convention.meanTangentDeg, r.convention.maxBitangentDeg,
                r.convention.meanBitangentDeg, r.pass() ? "true" : "false");
  std::string s = head;
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    const PairResult& p = r.pairs[i];
    char tail[200];
    std::snprintf(tail, sizeof tail, ", \"pixels_over_tolerance\": %lld, \"non_finite\": %lld, \"tolerance\": %.9g}",
                  static_cast<long long>(p.diff.pixelsOverTolerance), static_cast<long long>(p.diff.nonFinite), p.diff.tolerance);
    s += std::string(i ? ", " : "") + "{\"a\": \"" + std::string(pathName(p.a)) + "\", \"b\": \"" + std::string(pathName(p.b)) +
         "\", \"expect_equal\": " + (p.expectEqual ? "true" : "false") + ", \"max_abs\": " + arr(p.diff.maxAbs) +
         ", \"mean_abs\": " + arr(p.diff.meanAbs) + tail;
  }
  s += "], \"checks\": [";
  for (std::size_t i = 0; i < r.checks.size(); ++i) {
    const BudgetCheck& c = r.checks[i];
    char buf[900];
    if (c.isFrames) {
      const FrameCheckReport& f = c.frames;
      const auto st = [](const AngleStats& a) {
        char x[120];
        std::snprintf(x, sizeof x, "{\"max_deg\": %.9g, \"mean_deg\": %.9g, \"p99_deg\": %.9g}", a.maxDeg, a.meanDeg, a.p99Deg);
        return std::string(x);
      };
      std::string worst = "[";
      for (std::size_t k = 0; k < f.worst.size(); ++k) {
        char x[200];
        std::snprintf(x, sizeof x, "%s{\"draw\": %d, \"triangle\": %zu, \"error_over_budget\": %.9g, \"tangent_deg\": %.9g, \"condition\": %.9g, \"alpha\": %.9g}",
                      k ? ", " : "", f.worst[k].draw, f.worst[k].triangle, f.worst[k].errorOverBudget, f.worst[k].tangentDeg,
                      f.worst[k].condition, f.worst[k].alpha);
        worst += x;
      }
      worst += "]";
      std::string fb = "[";
      for (std::size_t k = 0; k < f.fallbackTriangles.size(); ++k) {
        char x[160];
        std::snprintf(x, sizeof x, "%s{\"draw\": %d, \"triangle\": %zu, \"fallback\": \"%s\"}", k ? ", " : "",
                      f.fallbackTriangles[k].draw, f.fallbackTriangles[k].triangle, frameFlagNames(f.fallbackTriangles[k].flags).c_str());
        fb += x;
      }
      fb += "]";
      worst += ", \"fallback_triangles\": " + fb + ", \"flag_mismatches\": " + std::to_string(f.flagMismatches);
      std::snprintf(buf, sizeof buf, "{\"name\": \"%s\", \"pass\": %s, \"corners\": %zu, \"corners_over_budget\": %zu, "
                    "\"max_error_over_budget\": %.9g, \"handedness_mismatches\": %zu, \"non_finite\": %zu, ",
                    c.name.c_str(), c.pass() ? "true" : "false", f.corners, f.cornersOverBudget, f.maxErrorOverBudget,
                    f.handednessMismatches, f.nonFinite);
      s += std::string(i ? ", " : "") + buf + "\"tangent\": " + st(f.tangent) + ", \"bitangent\": " + st(f.bitangent) +
           ", \"normal\": " + st(f.normal) + ", \"light\": " + st(f.light) + ", \"view\": " + st(f.view) +
           ", \"worst_triangles\": " + worst + "}";
    } else {
      const PixelCheck& p = c.pixels;
      std::snprintf(buf, sizeof buf, "%s{\"name\": \"%s\", \"pass\": %s, \"covered_pixels\": %zu, \"pixels_over_budget\": %zu, "
                    "\"non_finite\": %zu, \"max_abs\": %.9g, \"mean_abs\": %.9g, \"max_error_over_budget\": %.9g, \"worst_pixel\": [%d, %d]}",
                    i ? ", " : "", c.name.c_str(), c.pass() ? "true" : "false", p.covered, p.pixelsOverBudget, p.nonFinite,
                    p.maxAbs, p.meanAbs, p.maxErrorOverBudget, p.worstX, p.worstY);
      s += buf;
    }
  }
  return s + "]}";
}

Status writeComparisonImages(const ComparisonReport& r, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(ErrorCode::kIo, "--out-dir: cannot create '" + dir.string() + "': " + ec.message());
  for (const auto& [path, img] : r.images)
    if (Status st = writePng((dir / (std::string(pathName(path)) + ".png")).string(), img); !st) return st;
  for (const PairResult& p : r.pairs) {
    // Pairs expected equal: gain 1/tolerance, so white marks a pixel over the budget.
    // Pairs expected to differ: gain 1/max, so the pattern of the difference shows.
    const double gain = 1.0 / (p.expectEqual ? p.diff.tolerance : std::max(p.diff.maxOverall(), p.diff.tolerance));
    const ImageF d = differenceImage(r.images.at(p.a), r.images.at(p.b), gain);
    const std::string name = "diff-" + std::string(pathName(p.a)) + "-vs-" + std::string(pathName(p.b)) + ".png";
    if (Status st = writePng((dir / name).string(), d); !st) return st;
  }
  // Heat maps of error / per-pixel budget (black 0 .. red 1, white over budget).
  for (const BudgetCheck& c : r.checks) {
    if (c.isFrames || c.isPositions) continue;
    std::string name = "heat-" + c.name.substr(std::string("pixels:").size()) + ".png";
    std::replace(name.begin(), name.end(), ':', '-');
    const ImageF h = heatMap(r.images.at(r.checkImage.at(c.name)), r.checkReference.at(c.name), r.checkBudget.at(c.name));
    if (Status st = writePng((dir / name).string(), h); !st) return st;
  }
  return Status::ok();
}

// Compares `scenes` on `backends`; prints the table (or JSON) and writes images.
int compareScenes(const Args& args, const std::vector<std::string>& scenes, const std::vector<Backend>& backends, bool json) {
  // The output directory is checked before any work: a file there fails at once.
  const fs::path outDir = args.get("out-dir").value_or("gsbump-out");
  if (Status st = checkOutputDir(outDir.string()); !st) return fail(makeError(st.code, "--out-dir: " + st.message));
  auto size = sizeOf(args);
  if (!size.isOk()) return fail(size.status());
  auto options = sceneOptionsOf(args);
  if (!options.isOk()) return fail(options.status());
  auto formulation = formulationOf(args);
  if (!formulation.isOk()) return fail(formulation.status());
  std::vector<Scene> built;
  std::vector<std::shared_ptr<const io::LoadedAsset>> assets;  // per scene: its mesh file, or null
  for (const std::string& name : scenes) {
    auto s = io::buildSceneOrMesh(name, options.value());
    if (!s.isOk()) return fail(s.status());
    printLoadMessages(s.value());
    if (args.has("verbose"))
      for (const std::string& note : s->notes) std::fprintf(stderr, "gsbump: note: %s\n", note.c_str());
    built.push_back(std::move(s->scene));
    assets.push_back(s->asset);
  }
  for (Backend b : backends)
    for (const Scene& scene : built)
      if (Status st = checkOutputDir((outDir / (scene.name + "-" + std::string(backendName(b)))).string()); !st)
        return fail(makeError(st.code, "--out-dir: " + st.message));
  bool allPass = true;
  std::vector<std::string> jsons;
  struct CheckLines {
    const Scene* scene;
    Backend backend;
    std::vector<BudgetCheck> checks;
    std::vector<std::string> skipped;
  };
  std::vector<CheckLines> checkLines;
  if (!json) printHeader();
  for (Backend b : backends) {
    auto session = openSession(b, args);
    if (!session.isOk()) return fail(session.status());
    for (const Scene& scene : built) {
      ComparisonOptions co;
      co.formulation = formulation.value();
      auto report = runComparison(*session->renderer, scene, size->x, size->y, co);
      if (!report.isOk()) return fail(report.status());
      allPass = allPass && report->pass();
      std::vector<AuthoredComparison> authored;  // a mesh file's TANGENTs against gs and cpu (report only)
      if (const auto& asset = assets[std::size_t(&scene - built.data())]; asset && asset->hasAuthoredTangents()) {
        auto a = compareWithAuthored(*session->renderer, scene, *asset, formulation.value());
        if (!a.isOk()) return fail(a.status());
        authored = std::move(a.value());
      }
      if (json) {
        jsons.push_back(jsonOf(report.value(), b));
        if (!authored.empty() && !jsons.back().empty() && jsons.back().back() == '}')
          jsons.back().insert(jsons.back().size() - 1, ", " + authoredJson(authored));
        // The draws drawn without bump mapping (parts without texcoords): every path
        // shades them with the same variant, and the pixel checks above cover them.
        std::string left;
        for (std::size_t d = 0; d < scene.draws.size(); ++d)
          if (!scene.draws[d].bump) left += (left.empty() ? "" : ", ") + std::to_string(d);
        if (!jsons.back().empty() && jsons.back().back() == '}')
          jsons.back().insert(jsons.back().size() - 1, ", \"bump_left_out_draws\": [" + left + "]");
      } else {
        for (const PairResult& p : report->pairs) printPairLine(report.value(), b, p);
        if (b == backends.front()) printConvention(report.value());
        for (const AuthoredComparison& c : authored)
          std::printf("%-11s %-7s %s\n", scene.name.c_str(), std::string(backendName(b)).c_str(), authoredLine(c).c_str());
        checkLines.push_back({&scene, b, report.value().checks, report.value().skippedChecks});
      }
      const fs::path dir = outDir / (scene.name + "-" + std::string(backendName(b)));
      if (Status st = writeComparisonImages(report.value(), dir); !st) return fail(st);
    }
  }
  if (json) {
    if (jsons.size() == 1) std::printf("%s\n", jsons[0].c_str());
    else {
      std::printf("{\"runs\": [");
      for (std::size_t i = 0; i < jsons.size(); ++i) std::printf("%s%s", i ? ", " : "", jsons[i].c_str());
      std::printf("]}\n");
    }
  } else {
    std::printf("\n");
    printCheckHeader();
    for (const auto& [scene, b, checks, skipped] : checkLines) {
      ComparisonReport header;
      header.scene = scene->name;
      for (const BudgetCheck& c : checks) printCheckLine(header, b, c);
      for (const std::string& why : skipped)
        std::printf("%-11s %-7s skipped: %s\n", scene->name.c_str(), std::string(backendName(b)).c_str(), why.c_str());
    }
    std::printf("images, difference maps and heat maps in %s/ (equal pairs: white = over tolerance; differing pairs: scaled to their max)\n",
                outDir.string().c_str());
    std::printf("%s\n", allPass ? "all equivalence checks passed" : "EQUIVALENCE FAILED (see FAIL rows)");
  }
  return allPass ? 0 : 1;
}

const std::set<std::string> kValued = {"scene", "path", "backend", "size", "out", "out-dir", "tess", "normal-map", "height-map", "bump-strength", "formulation", "runs", "mesh", "displace"};
const std::set<std::string> kFlags = {"json", "verbose", "gl-debug", "help", "quick", "quiet", "detail-bump", "shadows", "strict"};

Status requireOnly(const Args& a, const std::set<std::string>& allowed) {
  for (const auto& [k, v] : a.values)
    if (!allowed.count(k)) return makeError(ErrorCode::kUsage, "--" + k + " does not apply to '" + (a.command.empty() ? "the main job" : a.command) + "'");
  for (const std::string& f : a.flags)
    if (!allowed.count(f)) return makeError(ErrorCode::kUsage, "--" + f + " does not apply to '" + (a.command.empty() ? "the main job" : a.command) + "'");
  return Status::ok();
}

int cmdRender(const Args& a) {
  const auto scene = a.get("scene"), path = a.get("path"), out = a.get("out");
  if ((!scene && !a.has("mesh")) || !path || !out)
    return fail(makeError(ErrorCode::kUsage, "render needs --scene, --path and --out (or --mesh FILE instead of --scene)"));
  const auto p = parsePath(*path);
  if (!p) return fail(makeError(ErrorCode::kUsage, "--path: unknown path '" + *path + "' (known: gs, gs-kilgard, cpu, cpu-smooth, analytic, derivative)"));
  auto size = sizeOf(a);
  if (!size.isOk()) return fail(size.status());
  auto backend = backendOf(a);
  if (!backend.isOk()) return fail(backend.status());
  if (Status st = checkWritable(*out); !st) return fail(makeError(st.code, "--out: " + st.message));
  auto options = sceneOptionsOf(a);
  if (!options.isOk()) return fail(options.status());
  auto loaded = io::buildSceneOrMesh(scene.value_or(""), options.value());
  if (!loaded.isOk()) return fail(loaded.status());
  printLoadMessages(loaded.value());
  if (a.has("verbose"))
    for (const std::string& note : loaded->notes) std::fprintf(stderr, "gsbump: note: %s\n", note.c_str());
  Result<Scene> s = std::move(loaded->scene);
  auto view = viewOptionsOf(a);  // --orbit, --light: the same camera and light as `gsbump demo`
  if (!view.isOk()) return fail(view.status());
  applyView(s.value(), view.value());
  if (Status st = pathAvailable(s.value(), *p); !st) return fail(st);
  auto formulation = formulationOf(a);
  if (!formulation.isOk()) return fail(formulation.status());
  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return fail(session.status());
  auto img = session->renderer->render(s.value(), *p, size->x, size->y, {Fault::kNone, formulation.value()});
  if (!img.isOk()) return fail(img.status());
  if (Status st = writePng(*out, img.value()); !st) return fail(st);
  return 0;
}

std::string fmtDeg(double d) {
  char b[32];
  if (std::isnan(d)) return "nan";
  std::snprintf(b, sizeof b, "%.2e", d);
  return b;
}

std::string flagsText(int f) { return f < 0 ? "-" : frameFlagNames(f); }

std::string stabilityJson(const StabilityRow& r, Backend b) {
  char buf[1024];
  const auto num = [](double d) { return std::isfinite(d) ? [&] { char x[40]; std::snprintf(x, sizeof x, "%.9g", d); return std::string(x); }() : std::string("null"); };
  std::snprintf(buf, sizeof buf,
                "{\"case\": \"%s\", \"backend\": \"%s\", \"path\": \"%s\", \"formulation\": \"%s\", \"condition\": %s, \"expected_fallback\": \"%s\", "
                "\"gs_fallback\": \"%s\", \"cpu_fallback\": \"%s\", \"gs_error_deg\": %s, \"cpu_error_deg\": %s, "
                "\"input_error_deg\": %s, \"error_over_budget\": %s, \"nan_frames_gs\": %zu, \"nan_frames_cpu\": %zu, "
                "\"nan_pixels_gs\": %zu, \"nan_pixels_cpu\": %zu, \"changed_pixels_gs\": %zu, \"changed_pixels_cpu\": %zu, \"verdict\": \"%s\"}",
                r.caseName.c_str(), std::string(backendName(b)).c_str(), std::string(pathName(r.path)).c_str(),
                r.formulation == Formulation::kRobust ? "robust" : "naive",
                num(r.condition).c_str(), flagsText(r.expectedFlags).c_str(), flagsText(r.gsFlags).c_str(), flagsText(r.cpuFlags).c_str(),
                num(r.gsErrorDeg).c_str(), num(r.cpuErrorDeg).c_str(), num(r.inputErrorDeg).c_str(), num(r.maxErrorOverBudget).c_str(),
                r.nanFramesGs, r.nanFramesCpu, r.nanPixelsGs, r.nanPixelsCpu, r.changedPixelsGs, r.changedPixelsCpu, r.verdict.c_str());
  return buf;
}

int cmdStability(const Args& a) {
  std::vector<Backend> backends;
  if (a.has("backend")) {
    auto b = backendOf(a);
    if (!b.isOk()) return fail(b.status());
    backends = {b.value()};
  } else {
    backends = {Backend::kEgl, Backend::kOsmesa};
  }
  const bool json = a.has("json");
  std::optional<Mesh> extra;
  std::string extraName;
  if (auto m = a.get("mesh")) {
    SceneOptions so;
    so.meshFile = *m;
    so.strict = a.has("strict");
    auto built = io::buildSceneOrMesh("mesh", so);
    if (!built.isOk()) return fail(built.status());
    printLoadMessages(built.value());
    extra = Mesh{};
    // The file's triangles as every path sees them: placed, the parts with texcoords.
    for (const Draw& d : built->scene.draws)
      if (Mesh scratch; d.bump) appendMesh(*extra, surfaceMesh(built->scene, d, scratch));
    if (extra->triangleCount() == 0)
      return fail(io::badInput(*m, io::BadInput::kNoTexcoords, "no part has texture coordinates; the stability cases build frames from them"));
    extraName = "mesh:" + fs::path(*m).filename().string();
  }
  bool allPass = true;
  std::vector<std::string> jsons;
  if (!json)
    std::printf("%-22s %-7s %-10s %-6s %9s %-31s %-31s %-31s %9s %9s %9s %8s %-15s %s\n", "case", "backend", "path", "form", "cond",
                "expected fallback", "gs fallback", "cpu fallback", "gs_err", "cpu_err", "input_err", "err/bud", "nan gs,cpu f/p",
                "verdict");
  for (Backend b : backends) {
    auto session = openSession(b, a);
    if (!session.isOk()) return fail(session.status());
    auto rows = runStability(*session->renderer, extra ? &*extra : nullptr, extraName);
    if (!rows.isOk()) return fail(rows.status());
    for (StabilityRow& r : rows.value()) {
      allPass = allPass && r.pass;
      if (json) {
        jsons.push_back(stabilityJson(r, b));
        continue;
      }
      char nans[48];
      std::snprintf(nans, sizeof nans, "%zu/%zu,%zu/%zu", r.nanFramesGs, r.nanPixelsGs, r.nanFramesCpu, r.nanPixelsCpu);
      if (r.formulation == Formulation::kNaive && (r.changedPixelsGs || r.changedPixelsCpu) && r.note.empty())
        r.note = std::to_string(r.changedPixelsGs) + "/" + std::to_string(r.changedPixelsCpu) + " pixels (gs/cpu) visibly wrong";
      const bool rejected = r.verdict == "rejected" || (r.gsFlags < 0 && r.cpuFlags < 0);
      std::printf("%-22s %-7s %-10s %-6s %9.3g %-31s %-31s %-31s %9s %9s %9s %8.3g %-15s %s%s%s\n", r.caseName.c_str(),
                  std::string(backendName(b)).c_str(), rejected ? "-" : std::string(pathName(r.path)).c_str(),
                  rejected ? "-" : r.formulation == Formulation::kRobust ? "robust" : "naive",
                  r.condition, rejected ? "-" : flagsText(r.expectedFlags).c_str(), flagsText(r.gsFlags).c_str(),
                  flagsText(r.cpuFlags).c_str(), fmtDeg(r.gsErrorDeg).c_str(), fmtDeg(r.cpuErrorDeg).c_str(),
                  fmtDeg(r.inputErrorDeg).c_str(), r.maxErrorOverBudget, nans, r.verdict.c_str(), r.note.empty() ? "" : ": ",
                  r.note.c_str());
    }
  }
  if (json) {
    std::printf("{\"rows\": [");
    for (std::size_t i = 0; i < jsons.size(); ++i) std::printf("%s%s", i ? ", " : "", jsons[i].c_str());
    std::printf("], \"pass\": %s}\n", allPass ? "true" : "false");
  } else {
    std::printf("angles in degrees against the robust frame in double; %s\n",
                allPass ? "every case took its expected outcome with no NaN/Inf (robust)" : "STABILITY FAILED (see FAIL rows)");
  }
  return allPass ? 0 : 1;
}

int cmdBench(const Args& a) {
  auto backend = backendOf(a);
  if (!backend.isOk()) return fail(backend.status());
  BenchOptions o;
  o.quick = a.has("quick");
  if (auto r = a.get("runs")) {
    auto v = parseIntPair("runs", *r + ",1", 1000);
    if (!v.isOk()) return fail(makeError(ErrorCode::kUsage, "--runs: '" + *r + "' must be an integer in 1..1000"));
    o.runs = v->x;
  }
  const fs::path dir = a.get("out-dir").value_or("gsbump-out/bench");
  if (Status st = checkOutputDir(dir.string()); !st) return fail(makeError(st.code, "--out-dir: " + st.message));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail(makeError(ErrorCode::kIo, "--out-dir: cannot create '" + dir.string() + "': " + ec.message()));
  if (Status st = checkWritable((dir / "bench.csv").string()); !st) return fail(makeError(st.code, "--out-dir: " + st.message));
  const bool progress = !a.has("quiet") && isatty(2);
  const auto start = std::chrono::steady_clock::now();
  if (progress)
    o.progress = [&](std::size_t done, std::size_t total) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\rbench: %zu/%zu cases, %.1f s elapsed, about %.0f s left   ", done, total, el,
                   done ? el * double(total - done) / double(done) : 0.0);
      if (done == total) std::fprintf(stderr, "\n");
    };
  std::optional<io::MeshScene> meshScene;
  if (auto m = a.get("mesh")) {
    SceneOptions so;
    so.meshFile = *m;
    so.strict = a.has("strict");
    auto built = io::buildSceneOrMesh("mesh", so);
    if (!built.isOk()) return fail(built.status());
    printLoadMessages(built.value());
    meshScene = std::move(built.value());
    o.scene = &meshScene->scene;
  }
  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return fail(session.status());
  auto rows = runBench(*session->renderer, o);
  if (!rows.isOk()) return fail(rows.status());
  std::fputs(benchTable(rows.value()).c_str(), stdout);
  if (Status st = writeTextFile((dir / "bench.csv").string(), benchCsv(rows.value())); !st) return fail(st);
  std::vector<std::pair<int, int>> sizes;
  for (const BenchConfig& c : benchSweep(o.quick))
    if (!o.scene && c.scene == "torus" && std::find(sizes.begin(), sizes.end(), std::make_pair(c.width, c.height)) == sizes.end())
      sizes.push_back({c.width, c.height});
  std::string files = (dir / "bench.csv").string();
  for (auto [w, h] : sizes) {
    const fs::path svg = dir / ("error-vs-time-" + std::to_string(w) + "x" + std::to_string(h) + ".svg");
    if (Status st = writeTextFile(svg.string(), benchPlotSvg(rows.value(), w, h)); !st) return fail(st);
    files += ", " + svg.string();
  }
  if (o.scene) {  // a file's mesh: its table and CSV only (the plots and displacement are the torus's and the wall's)
    std::printf("backend %s (%s); medians of %d interleaved frames; wrote %s\n", std::string(backendName(backend.value())).c_str(),
                session->renderer->info().renderer.c_str(), rows->empty() ? 0 : rows->front().runs, files.c_str());
    return 0;
  }
  // Displacement against bump mapping (src/app/bench_displacement.h).
  auto disp = runDisplacementBench(*session->renderer, o);
  if (!disp.isOk()) return fail(disp.status());
  std::printf("\ndisplacement mapping against bump mapping (brick wall, amount 1/64, bump strength %.0f texels):\n",
              double(matchingBumpStrength(kBenchDisplaceAmount)));
  std::fputs(displacementTable(disp.value()).c_str(), stdout);
  if (Status st = writeTextFile((dir / "displacement.csv").string(), displacementCsv(disp.value())); !st) return fail(st);
  if (Status st = writeTextFile((dir / "displacement-vs-bump.svg").string(), displacementPlotSvg(disp.value())); !st) return fail(st);
  files += ", " + (dir / "displacement.csv").string() + ", " + (dir / "displacement-vs-bump.svg").string();
  std::printf("backend %s (%s); medians of %d interleaved frames; wrote %s\n", std::string(backendName(backend.value())).c_str(),
              session->renderer->info().renderer.c_str(), rows->empty() ? 0 : rows->front().runs, files.c_str());
  return 0;
}

int cmdScenes() {
  for (const SceneInfo& i : sceneCatalog()) std::printf("%-11s %s\n", i.name, i.summary);
  return 0;
}

}  // namespace

int runCli(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "tangents") return runTangentsCommand(argc, argv);  // app/tangents_cmd.h
  std::set<std::string> valued = kValued;
  for (const char* o : {"orbit", "light", "frames", "screenshot", "window-shot", "script", "view"}) valued.insert(o);
  auto parsed = parseArgs(argc, argv, valued, kFlags);
  if (!parsed.isOk()) return fail(parsed.status());
  const Args& a = parsed.value();
  const std::string& cmd = a.command;
  const std::set<std::string> gl = {"backend", "tess", "normal-map", "height-map", "bump-strength", "gl-debug", "verbose", "size", "formulation", "mesh",
                                    "displace", "detail-bump", "shadows", "strict"};
  const auto with = [&](std::set<std::string> extra) { extra.insert(gl.begin(), gl.end()); return extra; };

  if (cmd == "help" || a.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (cmd == "scenes") {
    // Listing needs no context; --backend is accepted (and unused) like on every command.
    if (Status st = requireOnly(a, {"backend"}); !st) return fail(st);
    return cmdScenes();
  }
  if (cmd == "render") {
    if (Status st = requireOnly(a, with({"scene", "path", "out", "orbit", "light"})); !st) return fail(st);
    return cmdRender(a);
  }
  if (cmd == "bench") {
    if (Status st = requireOnly(a, {"backend", "quick", "quiet", "runs", "out-dir", "verbose", "gl-debug", "mesh", "strict"}); !st) return fail(st);
    return cmdBench(a);
  }
  if (cmd == "stability") {
    if (Status st = requireOnly(a, {"backend", "json", "verbose", "gl-debug", "mesh", "strict"}); !st) return fail(st);
    return cmdStability(a);
  }
  if (cmd == "compare" || cmd.empty()) {
    if (Status st = requireOnly(a, with({"scene", "out-dir", "json"})); !st) return fail(st);
    std::vector<Backend> backends;
    if (cmd.empty() && !a.has("backend")) {
      backends = {Backend::kEgl, Backend::kOsmesa};
    } else {
      auto b = backendOf(a);
      if (!b.isOk()) return fail(b.status());
      backends = {b.value()};
    }
    const std::string scene = a.get("scene").value_or(cmd.empty() || a.has("mesh") ? "all" : "");
    if (scene.empty()) return fail(makeError(ErrorCode::kUsage, "compare needs --scene S or --scene all"));
    return compareScenes(a, a.has("mesh") ? std::vector<std::string>{"mesh"} : sceneNames(scene), backends, a.has("json"));
  }
  if (cmd == "demo") {
    if (Status st = requireOnly(a, {"scene", "mesh", "path", "size", "tess", "normal-map", "height-map", "bump-strength", "gl-debug", "verbose",
                                    "orbit", "light", "frames", "screenshot", "window-shot", "script", "view"}); !st)
      return fail(st);
    return runDemo(a);
  }
  if (cmd == "study") {
    if (Status st = requireOnly(a, {"scene", "mesh", "out", "size", "backend", "tess", "gl-debug", "verbose", "strict"}); !st) return fail(st);
    return runStudy(a);
  }
  return fail(makeError(ErrorCode::kUsage, "unknown command '" + cmd + "' (commands: scenes, render, compare, stability, bench, demo, study, help)"));
}

}  // namespace gsb
