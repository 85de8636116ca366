// render, scenes, stability and bench (the main job and compare: src/app/compare_cmd.cpp;
// the command table: src/app/command_table.cpp).
#include "app/commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <gsbump/io/errors.h>
#include "app/png_io.h"
#include "app/report_json.h"
#include "app/scene_options.h"
#include "app/session.h"
#include "app/text.h"
#include "app/view_options.h"
#include "check/bench.h"
#include "check/bench_displacement.h"
#include "check/bench_motion.h"
#include "check/stability.h"
#include "scene/mesh_scene.h"

namespace gsb {
namespace fs = std::filesystem;

int cmdRender(const Args& a) {
  const auto scene = a.get("scene"), path = a.get("path"), out = a.get("out");
  if ((!scene && !a.has("mesh")) || !path || !out)
    return fail(makeError(ErrorCode::kUsage, "render needs --scene, --path and --out (or --mesh FILE instead of --scene)"));
  const MethodLookup found = findMethod(*path, kInRender, "--path");
  if (!found.path) return fail(makeError(ErrorCode::kUsage, found.error));
  const std::optional<Path> p = found.path;
  auto size = sizeOf(a, {512, 512}, 8192);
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

namespace {

std::string fmtDeg(double d) { return std::isnan(d) ? "nan" : format("%.2e", d); }

std::string flagsText(int f) { return f < 0 ? "-" : frameFlagNames(f); }

// --backend B: only B; none: egl, then osmesa.
Result<std::vector<Backend>> backendsOf(const Args& a) {
  if (!a.has("backend")) return std::vector<Backend>{Backend::kEgl, Backend::kOsmesa};
  auto b = backendOf(a);
  if (!b.isOk()) return b.status();
  return std::vector<Backend>{b.value()};
}

// stability and bench --mesh FILE (with --strict): the file's scene, its load messages printed.
Result<io::MeshScene> meshCaseOf(const Args& a) {
  SceneOptions so;
  so.meshFile = *a.get("mesh");
  so.strict = a.has("strict");
  auto built = io::buildSceneOrMesh("mesh", so);
  if (!built.isOk()) return built.status();
  printLoadMessages(built.value());
  return built;
}

// The file's triangles as every path sees them: placed, the parts with texcoords.
Result<Mesh> stabilityMeshOf(const Args& a) {
  auto built = meshCaseOf(a);
  if (!built.isOk()) return built.status();
  Mesh extra;
  for (const Draw& d : built->scene.draws)
    if (Mesh scratch; d.bump) appendMesh(extra, surfaceMesh(built->scene, d, scratch));
  if (extra.triangleCount() == 0)
    return io::badInput(*a.get("mesh"), io::BadInput::kNoTexcoords,
                        "no part has texture coordinates; the stability cases build frames from them");
  return extra;
}

// The stability table. The gs and cpu fallback columns print "=" where they took the
// case's expected fallback (most rows), the flag names where they did not; the flag
// columns are as wide as their widest entry.
struct StabilityLine {
  StabilityRow row;
  Backend backend;
};

void printStabilityTable(std::vector<StabilityLine>& lines) {
  const auto rejected = [](const StabilityRow& r) { return r.verdict == "rejected" || (r.gsFlags < 0 && r.cpuFlags < 0); };
  const auto expected = [&](const StabilityRow& r) { return rejected(r) ? std::string("-") : flagsText(r.expectedFlags); };
  const auto took = [&](const StabilityRow& r, int flags) {
    return !rejected(r) && flags == r.expectedFlags ? std::string("=") : flagsText(flags);
  };
  int we = int(std::string("expected fallback").size()), wg = int(std::string("gs fallback").size()),
      wc = int(std::string("cpu fallback").size());
  for (const StabilityLine& l : lines) {
    we = std::max(we, int(expected(l.row).size()));
    wg = std::max(wg, int(took(l.row, l.row.gsFlags).size()));
    wc = std::max(wc, int(took(l.row, l.row.cpuFlags).size()));
  }
  std::printf("%-22s %-7s %-10s %-6s %9s %-*s %-*s %-*s %9s %9s %9s %8s %-15s %s\n", "case", "backend", "path", "form", "cond", we,
              "expected fallback", wg, "gs fallback", wc, "cpu fallback", "gs_err", "cpu_err", "input_err", "err/bud", "nan gs,cpu f/p",
              "verdict");
  for (StabilityLine& l : lines) {
    StabilityRow& r = l.row;
    const std::string nans = format("%zu/%zu,%zu/%zu", r.nanFramesGs, r.nanPixelsGs, r.nanFramesCpu, r.nanPixelsCpu);
    if (r.formulation == Formulation::kNaive && (r.changedPixelsGs || r.changedPixelsCpu) && r.note.empty())
      r.note = std::to_string(r.changedPixelsGs) + "/" + std::to_string(r.changedPixelsCpu) + " pixels (gs/cpu) visibly wrong";
    std::printf("%-22s %-7s %-10s %-6s %9.3g %-*s %-*s %-*s %9s %9s %9s %8.3g %-15s %s%s%s\n", r.caseName.c_str(),
                std::string(backendName(l.backend)).c_str(), rejected(r) ? "-" : std::string(pathName(r.path)).c_str(),
                rejected(r)                             ? "-"
                : r.formulation == Formulation::kRobust ? "robust"
                                                        : "naive",
                r.condition, we, expected(r).c_str(), wg, took(r, r.gsFlags).c_str(), wc, took(r, r.cpuFlags).c_str(),
                fmtDeg(r.gsErrorDeg).c_str(), fmtDeg(r.cpuErrorDeg).c_str(), fmtDeg(r.inputErrorDeg).c_str(), r.maxErrorOverBudget,
                nans.c_str(), r.verdict.c_str(), r.note.empty() ? "" : ": ", r.note.c_str());
  }
}

}  // namespace

int cmdStability(const Args& a) {
  auto backends = backendsOf(a);
  if (!backends.isOk()) return fail(backends.status());
  const bool json = a.has("json");
  std::optional<Mesh> extra;
  std::string extraName;
  if (auto m = a.get("mesh")) {
    auto mesh = stabilityMeshOf(a);
    if (!mesh.isOk()) return fail(mesh.status());
    extra = std::move(mesh.value());
    extraName = "mesh:" + fs::path(*m).filename().string();
  }
  bool allPass = true;
  nlohmann::json rowsJson = nlohmann::json::array();
  std::vector<StabilityLine> lines;
  for (Backend b : backends.value()) {
    auto session = openSession(b, a);
    if (!session.isOk()) return fail(session.status());
    auto rows = runStability(*session->renderer, extra ? &*extra : nullptr, extraName);
    if (!rows.isOk()) return fail(rows.status());
    for (StabilityRow& r : rows.value()) {
      allPass = allPass && r.pass;
      if (json) rowsJson.push_back(stabilityJson(r, b));
      else lines.push_back({r, b});
    }
  }
  if (!json) printStabilityTable(lines);
  if (json) {
    const nlohmann::json all = {{"rows", rowsJson}, {"pass", allPass}};
    std::printf("%s\n", all.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::printf("angles in degrees against the robust frame in double; %s\n",
                allPass ? "every case took its expected outcome with no NaN/Inf (robust)" : "STABILITY FAILED (see FAIL rows)");
  }
  return allPass ? 0 : 1;
}

namespace {

// --out-dir DIR (default gsbump-out/bench): checked and made before any work.
Result<fs::path> benchDirOf(const Args& a) {
  const fs::path dir = a.get("out-dir").value_or("gsbump-out/bench");
  if (Status st = checkOutputDir(dir.string()); !st) return makeError(st.code, "--out-dir: " + st.message);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(ErrorCode::kIo, "--out-dir: cannot create '" + dir.string() + "': " + ec.message());
  if (Status st = checkWritable((dir / "bench.csv").string()); !st) return makeError(st.code, "--out-dir: " + st.message);
  return dir;
}

// bench.csv, ratios.csv and, for the built-in sweep (not --headline, whose two cases make
// one point per curve), one error-against-time plot per torus image size; `files`
// collects what was written.
Status writeBenchFiles(const fs::path& dir, const BenchResult& result, const BenchOptions& o, std::string& files) {
  if (Status st = writeTextFile((dir / "bench.csv").string(), benchCsv(result.rows)); !st) return st;
  if (Status st = writeTextFile((dir / "ratios.csv").string(), ratiosCsv(result.ratios)); !st) return st;
  files = (dir / "bench.csv").string() + ", " + (dir / "ratios.csv").string();
  std::vector<std::pair<int, int>> sizes;
  for (const BenchConfig& c : benchSweep(o.quick))
    if (!o.scene && !o.headlineOnly && c.scene == "torus" &&
        std::find(sizes.begin(), sizes.end(), std::make_pair(c.width, c.height)) == sizes.end())
      sizes.push_back({c.width, c.height});
  for (auto [w, h] : sizes) {
    const fs::path svg = dir / ("error-vs-time-" + std::to_string(w) + "x" + std::to_string(h) + ".svg");
    if (Status st = writeTextFile(svg.string(), benchPlotSvg(result.rows, w, h)); !st) return st;
    files += ", " + svg.string();
  }
  return Status::ok();
}

// The options of `bench` (command_table.cpp) into BenchOptions.
Result<BenchOptions> benchOptionsOf(const Args& a) {
  BenchOptions o;
  o.quick = a.has("quick");
  o.headlineOnly = a.has("headline");
  if (o.headlineOnly && a.has("mesh"))
    return makeError(ErrorCode::kUsage, "--headline: the headline cases are the torus's; it cannot be combined with --mesh");
  if (auto r = a.get("runs")) {
    auto v = parseCount("runs", *r, 1000);
    if (!v.isOk()) return v.status();
    o.runs = v.value();
  }
  if (auto b = a.get("ci-budget")) {
    auto v = parseFloat("ci-budget", *b);
    if (!v.isOk()) return v.status();
    if (v.value() < 0 || v.value() > 3600)
      return makeError(ErrorCode::kUsage, "--ci-budget: '" + *b + "' must be a number of seconds in 0..3600");
    o.budgetS = v.value();
  }
  return o;
}

// A moving mesh (src/check/bench_motion.h): table, CSVs and plot.
Status benchMotion(Renderer& renderer, const BenchOptions& o, const fs::path& dir, std::string& files) {
  auto motion = runMotionBench(renderer, o);
  if (!motion.isOk()) return motion.status();
  std::printf("\n%s", motionTable(motion.value()).c_str());
  const fs::path csv = dir / "motion.csv", err = dir / "motion-error.csv", svg = dir / "motion-error.svg";
  if (Status st = writeTextFile(csv.string(), motionCsv(motion.value())); !st) return st;
  if (Status st = writeTextFile(err.string(), motionErrorCsv(motion.value())); !st) return st;
  if (Status st = writeTextFile(svg.string(), motionErrorPlotSvg(motion.value())); !st) return st;
  files += (files.empty() ? "" : ", ") + csv.string() + ", " + err.string() + ", " + svg.string();
  return Status::ok();
}

// Displacement against bump mapping (src/check/bench_displacement.h): table, CSV and plot.
Status benchDisplacement(Renderer& renderer, const BenchOptions& o, const fs::path& dir, std::string& files) {
  auto disp = runDisplacementBench(renderer, o);
  if (!disp.isOk()) return disp.status();
  std::printf("\ndisplacement mapping against bump mapping (brick wall, amount 1/64, bump strength %.0f texels):\n",
              double(matchingBumpStrength(kBenchDisplaceAmount)));
  std::fputs(displacementTable(disp.value()).c_str(), stdout);
  if (Status st = writeTextFile((dir / "displacement.csv").string(), displacementCsv(disp.value())); !st) return st;
  if (Status st = writeTextFile((dir / "displacement-vs-bump.svg").string(), displacementPlotSvg(disp.value())); !st) return st;
  files += ", " + (dir / "displacement.csv").string() + ", " + (dir / "displacement-vs-bump.svg").string();
  return Status::ok();
}

}  // namespace

int cmdBench(const Args& a) {
  auto backend = backendOf(a);
  if (!backend.isOk()) return fail(backend.status());
  auto options = benchOptionsOf(a);
  if (!options.isOk()) return fail(options.status());
  BenchOptions& o = options.value();
  auto dir = benchDirOf(a);
  if (!dir.isOk()) return fail(dir.status());
  const auto start = std::chrono::steady_clock::now();
  if (!a.has("quiet") && isatty(2))
    o.progress = [&](std::size_t done, std::size_t total) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\rbench: %zu/%zu cases, %.1f s elapsed, about %.0f s left   ", done, total, el,
                   done ? el * double(total - done) / double(done) : 0.0);
      if (done == total) std::fprintf(stderr, "\n");
    };
  std::optional<io::MeshScene> meshScene;
  if (a.has("mesh")) {
    auto built = meshCaseOf(a);
    if (!built.isOk()) return fail(built.status());
    meshScene = std::move(built.value());
    o.scene = &meshScene->scene;
  }
  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return fail(session.status());
  if (a.has("motion")) {  // the moving mesh alone
    std::string files;
    if (Status st = benchMotion(*session->renderer, o, dir.value(), files); !st) return fail(st);
    std::printf("backend %s (%s); wrote %s\n", std::string(backendName(backend.value())).c_str(),
                session->renderer->info().renderer.c_str(), files.c_str());
    return 0;
  }
  auto result = runBench(*session->renderer, o);
  if (!result.isOk()) return fail(result.status());
  std::fputs(benchTable(result->rows).c_str(), stdout);
  std::printf("\n%s", ratiosTable(result->ratios).c_str());
  for (const std::string& note : result->notes) std::printf("rounds added: %s\n", note.c_str());
  std::string files;
  if (Status st = writeBenchFiles(dir.value(), result.value(), o, files); !st) return fail(st);
  // A file's mesh and the headline cases: their tables and CSVs only (the plots and
  // displacement are the sweep's torus and the wall's).
  if (!o.scene && !o.headlineOnly) {
    if (Status st = benchDisplacement(*session->renderer, o, dir.value(), files); !st) return fail(st);
    if (Status st = benchMotion(*session->renderer, o, dir.value(), files); !st) return fail(st);
  }
  std::printf("load average (1, 5, 15 min): %s at the start, %s at the end\n", loadText(result->loadStart).c_str(),
              loadText(result->loadEnd).c_str());
  std::printf("backend %s (%s); medians over interleaved rounds (per case: the rounds column); wrote %s\n",
              std::string(backendName(backend.value())).c_str(), session->renderer->info().renderer.c_str(), files.c_str());
  return 0;
}

int cmdScenes(const Args&) {
  for (const SceneInfo& i : sceneCatalog()) std::printf("%-11s %s\n", i.name, i.summary);
  return 0;
}

}  // namespace gsb
