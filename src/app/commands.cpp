#include "app/commands.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/comparison.h"
#include "app/png_io.h"
#include "platform/context.h"
#include "render/renderer.h"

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
  gsbump help

common options:
  --backend egl|osmesa        headless GL 4.5 core backend (default egl; never switched)
  --tess S,T                  tessellation of parametric scenes (torus, grids)
  --normal-map FILE.png       replace every material's normal map
  --height-map FILE.png       replace every material's height map (red channel)
  --bump-strength X           height-map relief in texels (>= 0)
  --gl-debug                  KHR_debug output; high-severity messages fail the run
  --verbose                   log GL_VENDOR / RENDERER / VERSION and debug notes

paths: gs, gs-kilgard, cpu, cpu-smooth, analytic (torus only)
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

Result<SceneOptions> sceneOptionsOf(const Args& args) {
  SceneOptions o;
  if (auto t = args.get("tess")) {
    auto v = parseIntPair("tess", *t, 4096);
    if (!v.isOk()) return v.status();
    o.tess = v.value();
  }
  if (auto b = args.get("bump-strength")) {
    auto v = parseFloat("bump-strength", *b);
    if (!v.isOk()) return v.status();
    if (v.value() < 0) return makeError(ErrorCode::kUsage, "--bump-strength: must be >= 0");
    o.bumpStrength = v.value();
  }
  if (auto f = args.get("normal-map")) {
    auto img = readPngRGBA8(*f);
    if (!img.isOk()) return makeError(img.status().code, "--normal-map: " + img.status().message);
    o.normalMap = std::make_shared<const ImageRGBA8>(std::move(img.value()));
  }
  if (auto f = args.get("height-map")) {
    auto img = readPngHeight(*f);
    if (!img.isOk()) return makeError(img.status().code, "--height-map: " + img.status().message);
    o.heightMap = std::make_shared<const ImageF>(std::move(img.value()));
  }
  return o;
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
  return Status::ok();
}

// Compares `scenes` on `backends`; prints the table (or JSON) and writes images.
int compareScenes(const Args& args, const std::vector<std::string>& scenes, const std::vector<Backend>& backends, bool json) {
  auto size = sizeOf(args);
  if (!size.isOk()) return fail(size.status());
  auto options = sceneOptionsOf(args);
  if (!options.isOk()) return fail(options.status());
  std::vector<Scene> built;
  for (const std::string& name : scenes) {
    auto s = buildScene(name, options.value());
    if (!s.isOk()) return fail(s.status());
    built.push_back(std::move(s.value()));
  }
  const fs::path outDir = args.get("out-dir").value_or("gsbump-out");
  bool allPass = true;
  std::vector<std::string> jsons;
  if (!json) printHeader();
  for (Backend b : backends) {
    auto session = openSession(b, args);
    if (!session.isOk()) return fail(session.status());
    for (const Scene& scene : built) {
      auto report = runComparison(*session->renderer, scene, size->x, size->y);
      if (!report.isOk()) return fail(report.status());
      allPass = allPass && report->pass();
      if (json) {
        jsons.push_back(jsonOf(report.value(), b));
      } else {
        for (const PairResult& p : report->pairs) printPairLine(report.value(), b, p);
        if (b == backends.front()) printConvention(report.value());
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
    std::printf("images and difference maps in %s/ (equal pairs: white = over tolerance; differing pairs: scaled to their max)\n",
                outDir.string().c_str());
    std::printf("%s\n", allPass ? "all equivalence checks passed" : "EQUIVALENCE FAILED (see FAIL rows)");
  }
  return allPass ? 0 : 1;
}

const std::set<std::string> kValued = {"scene", "path", "backend", "size", "out", "out-dir", "tess", "normal-map", "height-map", "bump-strength"};
const std::set<std::string> kFlags = {"json", "verbose", "gl-debug", "help"};

Status requireOnly(const Args& a, const std::set<std::string>& allowed) {
  for (const auto& [k, v] : a.values)
    if (!allowed.count(k)) return makeError(ErrorCode::kUsage, "--" + k + " does not apply to '" + (a.command.empty() ? "the main job" : a.command) + "'");
  for (const std::string& f : a.flags)
    if (!allowed.count(f)) return makeError(ErrorCode::kUsage, "--" + f + " does not apply to '" + (a.command.empty() ? "the main job" : a.command) + "'");
  return Status::ok();
}

int cmdRender(const Args& a) {
  const auto scene = a.get("scene"), path = a.get("path"), out = a.get("out");
  if (!scene || !path || !out) return fail(makeError(ErrorCode::kUsage, "render needs --scene, --path and --out"));
  const auto p = parsePath(*path);
  if (!p) return fail(makeError(ErrorCode::kUsage, "--path: unknown path '" + *path + "' (known: gs, gs-kilgard, cpu, cpu-smooth, analytic)"));
  auto size = sizeOf(a);
  if (!size.isOk()) return fail(size.status());
  auto backend = backendOf(a);
  if (!backend.isOk()) return fail(backend.status());
  if (Status st = checkWritable(*out); !st) return fail(makeError(st.code, "--out: " + st.message));
  auto options = sceneOptionsOf(a);
  if (!options.isOk()) return fail(options.status());
  auto s = buildScene(*scene, options.value());
  if (!s.isOk()) return fail(s.status());
  if (Status st = pathAvailable(s.value(), *p); !st) return fail(st);
  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return fail(session.status());
  auto img = session->renderer->render(s.value(), *p, size->x, size->y);
  if (!img.isOk()) return fail(img.status());
  if (Status st = writePng(*out, img.value()); !st) return fail(st);
  return 0;
}

int cmdScenes() {
  for (const SceneInfo& i : sceneCatalog()) std::printf("%-11s %s\n", i.name, i.summary);
  return 0;
}

}  // namespace

int runCli(int argc, char** argv) {
  auto parsed = parseArgs(argc, argv, kValued, kFlags);
  if (!parsed.isOk()) return fail(parsed.status());
  const Args& a = parsed.value();
  const std::string& cmd = a.command;
  const std::set<std::string> gl = {"backend", "tess", "normal-map", "height-map", "bump-strength", "gl-debug", "verbose", "size"};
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
    if (Status st = requireOnly(a, with({"scene", "path", "out"})); !st) return fail(st);
    return cmdRender(a);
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
    const std::string scene = a.get("scene").value_or(cmd.empty() ? "all" : "");
    if (scene.empty()) return fail(makeError(ErrorCode::kUsage, "compare needs --scene S or --scene all"));
    return compareScenes(a, sceneNames(scene), backends, a.has("json"));
  }
  return fail(makeError(ErrorCode::kUsage, "unknown command '" + cmd + "' (commands: scenes, render, compare, help)"));
}

}  // namespace gsb
