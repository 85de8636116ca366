// The main job and `gsbump compare`: every scene through every path, the report of
// src/app/compare_report.h (or the JSON of src/app/report_json.h) and the images.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/compare_report.h"
#include "app/png_io.h"
#include "app/report_json.h"
#include "app/scene_options.h"
#include "app/session.h"
#include "app/text.h"
#include "scene/mesh_scene.h"

namespace gsb {
namespace fs = std::filesystem;
namespace {

// --fault NAME: a known bug built into the gs path (render/program_cache.h).
Result<Fault> faultOf(const Args& a) {
  const auto name = a.get("fault");
  if (!name) return Fault::kNone;
  const Fault all[] = {Fault::kFlipBitangent,       Fault::kNoGramSchmidt,   Fault::kSwapTexcoords,     Fault::kNoNormalize,
                       Fault::kDisplaceNoHalfTexel, Fault::kNormalUnskinned, Fault::kMorphWeightIgnored};
  std::string known;
  for (Fault f : all) {
    if (*name == faultName(f)) return f;
    known += (known.empty() ? "" : ", ") + std::string(faultName(f));
  }
  return makeError(ErrorCode::kUsage, "--fault: unknown fault '" + *name + "' (known: " + known + ")");
}

struct CompareSetup {
  fs::path outDir;
  glm::ivec2 size;
  ComparisonOptions options;
  SceneOptions sceneOptions;
  std::vector<io::MeshScene> scenes;
};

// Every option read before any GL work, the output folder checked first, so a file in
// its place fails at once with nothing on stdout. The scenes are not built here.
Result<CompareSetup> optionsOf(const Args& args) {
  CompareSetup s;
  s.outDir = args.get("out-dir").value_or("gsbump-out");
  if (Status st = checkOutputDir(s.outDir.string()); !st) return makeError(st.code, "--out-dir: " + st.message);
  auto size = sizeOf(args, {512, 512}, 8192);
  if (!size.isOk()) return size.status();
  s.size = size.value();
  auto options = sceneOptionsOf(args);
  if (!options.isOk()) return options.status();
  s.sceneOptions = std::move(options.value());
  auto formulation = formulationOf(args);
  if (!formulation.isOk()) return formulation.status();
  auto fault = faultOf(args);
  if (!fault.isOk()) return fault.status();
  s.options.formulation = formulation.value();
  s.options.fault = fault.value();
  return s;
}

// optionsOf, then every scene built and its output folders checked.
Result<CompareSetup> setupOf(const Args& args, const std::vector<std::string>& names, const std::vector<Backend>& backends) {
  auto setup = optionsOf(args);
  if (!setup.isOk()) return setup.status();
  CompareSetup& s = setup.value();
  for (const std::string& name : names) {
    auto built = io::buildSceneOrMesh(name, s.sceneOptions);
    if (!built.isOk()) return built.status();
    printLoadMessages(built.value());
    if (args.has("verbose"))
      for (const std::string& note : built->notes) std::fprintf(stderr, "gsbump: note: %s\n", note.c_str());
    s.scenes.push_back(std::move(built.value()));
  }
  for (Backend b : backends)
    for (const io::MeshScene& ms : s.scenes)
      if (Status st = checkOutputDir((s.outDir / (ms.scene.name + "-" + std::string(backendName(b)))).string()); !st)
        return makeError(st.code, "--out-dir: " + st.message);
  return setup;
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

// One scene on one backend: compared, its images written (into `dir`), what the report needs kept.
Result<CompareRun> runOne(Renderer& renderer, const io::MeshScene& ms, Backend b, const CompareSetup& s, const fs::path& dir) {
  CompareRun run;
  run.scene = ms.scene.name;
  run.backend = b;
  auto report = runComparison(renderer, ms.scene, s.size.x, s.size.y, s.options);
  if (!report.isOk()) return report.status();
  run.report = std::move(report.value());
  if (ms.asset && ms.asset->hasAuthoredTangents()) {  // a mesh file's TANGENTs against gs and cpu (report only)
    auto authored = compareWithAuthored(renderer, ms.scene, *ms.asset, s.options.formulation);
    if (!authored.isOk()) return authored.status();
    run.authored = std::move(authored.value());
  }
  for (std::size_t d = 0; d < ms.scene.draws.size(); ++d)
    if (!ms.scene.draws[d].bump) run.bumpLeftOut.push_back(d);
  run.conventionCause = conventionCause(surfaceScene(ms.scene), run.report.convention);
  if (Status st = writeComparisonImages(run.report, dir); !st) return st;
  // The images and per-pixel references are written; the report keeps only its numbers.
  run.report.images.clear(), run.report.checkReference.clear(), run.report.checkBudget.clear();
  return run;
}

// Compares `names` on `backends`; prints the report (or JSON) once every run is done.
int compareScenes(const Args& args, const std::vector<std::string>& names, const std::vector<Backend>& backends) {
  auto setup = setupOf(args, names, backends);
  if (!setup.isOk()) return fail(setup.status());
  std::vector<CompareRun> runs;
  for (Backend b : backends) {
    auto session = openSession(b, args);
    if (!session.isOk()) return fail(session.status());
    for (const io::MeshScene& ms : setup->scenes) {
      auto run = runOne(*session->renderer, ms, b, setup.value(), setup->outDir / (ms.scene.name + "-" + std::string(backendName(b))));
      if (!run.isOk()) return fail(run.status());
      runs.push_back(std::move(run.value()));
    }
  }
  const bool pass = std::all_of(runs.begin(), runs.end(), [](const CompareRun& r) { return r.report.pass(); });
  if (args.has("json")) {
    // A mesh file's name is not always UTF-8: invalid bytes become U+FFFD, never an exception.
    std::printf("%s\n", comparisonJson(runs).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    printSummary(runs, setup->outDir.string());
    if (args.has("verbose")) printTables(runs);
  }
  return pass ? 0 : 1;
}

// ---------------------------------------------------------------- the batch over files and folders

bool isMeshFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".obj" || ext == ".gltf" || ext == ".glb";
}

// Every file of the batch: each file argument as given (the loader judges it), each folder's
// .obj, .gltf and .glb files at any depth, sorted by path. A folder that cannot be walked is
// an input error naming it.
Result<std::vector<std::string>> batchFiles(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (!fs::is_directory(in, ec)) {
      files.push_back(in);
      continue;
    }
    std::vector<std::string> found;
    for (fs::recursive_directory_iterator it(in, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
         it.increment(ec))
      if (it->is_regular_file(ec) && isMeshFile(it->path())) found.push_back(it->path().string());
    if (ec) return makeError(ErrorCode::kIo, "--mesh: cannot read the folder '" + printable(in) + "': " + ec.message());
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  if (files.empty()) return makeError(ErrorCode::kUsage, "--mesh: no .obj, .gltf or .glb file under the folders given");
  return files;
}

// The loader's error name in "FILE: NAME: detail" (io/errors.h), or "error".
std::string errorNameOf(const Status& st, const std::string& file) {
  const std::string& m = st.message;
  const std::string head = file + ": ";
  if (m.rfind(head, 0) != 0) return "error";
  const auto end = m.find(": ", head.size());
  return end == std::string::npos ? "error" : m.substr(head.size(), end - head.size());
}

// The folder of one file's images: its path with the separators replaced, then the backend.
std::string batchImageDir(const std::string& file, Backend b) {
  std::string name = fs::path(file).lexically_normal().string();
  for (char& c : name)
    if (c == '/' || c == '\\') c = '_';
  while (!name.empty() && (name.front() == '.' || name.front() == '_')) name.erase(0, 1);
  return (name.empty() ? std::string("mesh") : name) + "-" + std::string(backendName(b));
}

// `gsbump compare --mesh A B DIR ...`: one run per file on one backend, each file loaded,
// compared and its images written before the next is loaded; a file the loader refuses is
// a line of the report, not the end of the batch.
int compareBatch(const Args& args, const std::vector<std::string>& inputs, Backend backend) {
  auto setup = optionsOf(args);
  if (!setup.isOk()) return fail(setup.status());
  const CompareSetup& s = setup.value();
  const fs::path& outDir = s.outDir;
  auto files = batchFiles(inputs);
  if (!files.isOk()) return fail(files.status());
  auto session = openSession(backend, args);
  if (!session.isOk()) return fail(session.status());
  std::vector<BatchEntry> entries;
  const std::size_t n = files->size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& file = files.value()[i];
    std::fprintf(stderr, "gsbump: [%zu/%zu] %s\n", i + 1, n, printable(file).c_str());
    BatchEntry e;
    e.file = file;
    SceneOptions o = s.sceneOptions;
    o.meshFile = file;
    auto built = io::buildSceneOrMesh("mesh", o);
    if (!built.isOk()) {
      e.refusedName = errorNameOf(built.status(), file);
      e.refusedMessage = built.status().message;
      std::fprintf(stderr, "gsbump: refused: %s\n", printable(e.refusedMessage).c_str());
      entries.push_back(std::move(e));
      continue;
    }
    printLoadMessages(built.value());
    const fs::path dir = outDir / batchImageDir(file, backend);
    if (Status st = checkOutputDir(dir.string()); !st) return fail(makeError(st.code, "--out-dir: " + st.message));
    auto run = runOne(*session->renderer, built.value(), backend, s, dir);
    if (!run.isOk()) return fail(run.status());
    e.run = std::move(run.value());
    e.run->scene = file;
    entries.push_back(std::move(e));
  }
  if (args.has("json")) std::printf("%s\n", batchJson(entries).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  else printBatchSummary(entries, outDir.string(), args.has("verbose"));
  const BatchCounts c = batchCounts(entries);
  if (c.failed) return 1;
  return c.refused && args.has("strict") ? 2 : 0;
}

std::vector<std::string> sceneNames(const Args& a, const std::string& fallback) {
  if (a.has("mesh")) return {"mesh"};
  const std::string which = a.get("scene").value_or(fallback);
  std::vector<std::string> names;
  if (which == "all")
    for (const SceneInfo& i : sceneCatalog()) names.push_back(i.name);
  else if (!which.empty()) names.push_back(which);
  return names;
}

}  // namespace

int cmdMain(const Args& a) {
  std::vector<Backend> backends = {Backend::kEgl, Backend::kOsmesa};
  if (a.has("backend")) {
    auto b = backendOf(a);
    if (!b.isOk()) return fail(b.status());
    backends = {b.value()};
  }
  return compareScenes(a, sceneNames(a, "all"), backends);
}

int cmdCompare(const Args& a) {
  auto b = backendOf(a);
  if (!b.isOk()) return fail(b.status());
  // More than one mesh, or a folder: the batch.
  if (const auto mesh = a.get("mesh")) {
    std::vector<std::string> inputs = {*mesh};
    inputs.insert(inputs.end(), a.positionals.begin(), a.positionals.end());
    std::error_code ec;
    if (inputs.size() > 1 || fs::is_directory(*mesh, ec)) return compareBatch(a, inputs, b.value());
  } else if (!a.positionals.empty()) {
    return fail(makeError(ErrorCode::kUsage, "compare: '" + a.positionals.front() + "': mesh files and folders follow --mesh"));
  }
  const std::vector<std::string> names = sceneNames(a, "");
  if (names.empty()) return fail(makeError(ErrorCode::kUsage, "compare needs --scene S or --scene all (or --mesh FILE)"));
  return compareScenes(a, names, {b.value()});
}

}  // namespace gsb
