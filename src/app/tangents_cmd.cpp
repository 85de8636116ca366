#include "app/tangents_cmd.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <gsbump/core/method_tangents.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/io/errors.h>
#include <gsbump/io/flatten.h>
#include <gsbump/io/gltf_writer.h>
#include <gsbump/io/pose.h>
#include <gsbump/io/tangent_export.h>
#include "app/args.h"
#include "app/png_io.h"
#include "app/session.h"
#include "scene/mesh_scene.h"

namespace gsb {
namespace fs = std::filesystem;
namespace {

// Progress on stderr, for an export that runs long enough to need it: each finished step
// is printed once the command has run for over a second (a small file prints nothing).
// With GSBUMP_TANGENTS_TIMES set in the environment every step is printed, with the wall,
// user and system seconds it took (the profile in docs/results.md, "Export at scale").
class Progress {
 public:
  void step(const std::string& what) {
    const Clock::time_point now = Clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    if (times_) {
      const Cpu cpu = cpuNow();
      std::fprintf(stderr, "gsbump: tangents: %s (%.1f s; this step: wall %.3f s, user %.3f s, sys %.3f s)\n", what.c_str(), s,
                   std::chrono::duration<double>(now - last_).count(), cpu.user - cpu_.user, cpu.sys - cpu_.sys);
      cpu_ = cpu;
    } else if (s > 1.0) {
      std::fprintf(stderr, "gsbump: tangents: %s (%.1f s)\n", what.c_str(), s);
    }
    last_ = now;
  }
  bool timed() const { return times_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Cpu {
    double user = 0, sys = 0;
  };
  static Cpu cpuNow() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto sec = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return {sec(u.ru_utime), sec(u.ru_stime)};
  }
  bool times_ = std::getenv("GSBUMP_TANGENTS_TIMES") != nullptr;
  Clock::time_point start_ = Clock::now(), last_ = start_;
  Cpu cpu_ = times_ ? cpuNow() : Cpu{};
};

// Corners between two progress lines of a long capture.
constexpr std::size_t kProgressCorners = 3 * 131072;

// A geometry-stage method (gs, gs-kilgard, up) or compute: what the geometry stage (the
// compute setup) emits for the file's scene (one draw per instance, in instancesOf order,
// placed on the GPU as every path places it), one corner list per draw; a draw without
// texcoords (no bump mapping) has an empty list and gets the fallback frame in
// finalizeTangents. The capture is streamed (Renderer::streamCapture) and each record
// reduced as it arrives to what the export writes: the tangent, its glTF sign and the
// flags, 20 bytes a corner; the records themselves are never held.
Result<io::TangentSet> gpuTangents(const io::LoadedAsset& asset, const io::FlatAsset& flat, Path path, const Args& a, Progress& progress) {
  auto backend = backendOf(a);
  if (!backend.isOk()) return backend.status();
  auto ms = io::sceneFromAsset(std::make_shared<const io::LoadedAsset>(asset), SceneOptions{});
  if (!ms.isOk()) return ms.status();
  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return session.status();
  const std::size_t parts = flat.asset.parts.size();
  const Scene& scene = ms->scene;
  if (scene.draws.size() != parts || ms->drawPart.size() != parts)
    return makeError(ErrorCode::kInternal,
                     "the scene has " + std::to_string(scene.draws.size()) + " draws for " + std::to_string(parts) + " instances");
  io::TangentSet set;
  set.tangents.resize(parts), set.flags.resize(parts);
  std::vector<std::size_t> want(parts);
  for (std::size_t d = 0; d < parts; ++d) {
    const io::LoadedPart& part = flat.asset.parts[d];
    want[d] = part.hasTexcoords ? part.mesh.indices.size() : 0;
    const Draw& draw = scene.draws[d];
    if (ms->drawPart[d] != flat.sourcePart[d] || (draw.bump ? scene.meshes[std::size_t(draw.mesh)].indices.size() : 0) != want[d])
      return makeError(ErrorCode::kInternal, "frame capture: draw " + std::to_string(d) + " does not match instance " + std::to_string(d));
    set.tangents[d].reserve(want[d]), set.flags[d].reserve(want[d]);
    adviseHugePages(set.tangents[d].data(), want[d] * sizeof(glm::vec4));
    adviseHugePages(set.flags[d].data(), want[d] * sizeof(int));
  }
  progress.step("opened the " + std::string(pathName(path)) + " capture");
  const CaptureLayout layout = captureLayout(scene.lights.size());  // lib/capture_record.glsl, from shaders/shared.defs
  double reducing = 0;                                              // seconds in the sink, for GSBUMP_TANGENTS_TIMES
  const auto keep = [&](std::size_t d, std::size_t first, const float* records, std::size_t count) -> Status {
    const auto t0 = std::chrono::steady_clock::now();
    if (d >= parts || first != set.tangents[d].size() || count > want[d] - first)
      return makeError(ErrorCode::kInternal, "frame capture: draw " + std::to_string(d) + " returned corners out of order or too many");
    std::vector<glm::vec4>& t = set.tangents[d];
    std::vector<int>& f = set.flags[d];
    for (const float* r = records; r != records + count * layout.floats; r += layout.floats) {
      const io::ExportedCorner c = io::exportedCorner(r, layout);
      t.push_back(c.tangent);
      f.push_back(c.flags);
    }
    reducing += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::size_t done = first + count;
    if (want[d] > kProgressCorners && (done / kProgressCorners != first / kProgressCorners || done == want[d]))
      progress.step("captured " + std::to_string(done / 3) + " of " + std::to_string(want[d] / 3) + " triangles of mesh " +
                    std::to_string(d));
    return Status::ok();
  };
  if (Status st = session->renderer->streamCapture(scene, path, keep); !st) return st;
  for (std::size_t d = 0; d < parts; ++d)
    if (set.tangents[d].size() != want[d])
      return makeError(ErrorCode::kInternal, "frame capture: draw " + std::to_string(d) + " returned a wrong number of corners");
  if (progress.timed()) std::fprintf(stderr, "gsbump: tangents: of the capture, reducing the records took %.3f s (wall)\n", reducing);
  return set;
}

std::size_t vertexCount(const io::LoadedAsset& a) {
  std::size_t n = 0;
  for (const io::LoadedPart& p : a.parts) n += p.mesh.vertexCount();
  return n;
}

}  // namespace

int runTangents(const Args& a) {
  Progress progress;
  const std::string mesh = a.positional.value_or("");
  const auto method = a.get("method"), out = a.get("out"), csv = a.get("csv");
  if (mesh.empty() || !method || !out)
    return fail(makeError(ErrorCode::kUsage,
                          "tangents needs a mesh file, --method and --out: gsbump tangents MESH --method M --out FILE.glb "
                          "[--csv FILE.csv] (M: " +
                              methodList(kInTangents) + ")"));
  const MethodLookup found = findMethod(*method, kInTangents, "--method", "method");
  if (!found.path) return fail(makeError(ErrorCode::kUsage, found.error));
  const std::optional<Path> path = found.path;
  // --out FILE.glb: a GLB; --out FILE.gltf: a .gltf; --out FILE (no extension): FILE.gltf.
  // The CSV only with --csv PATH.
  std::string gltfPath = *out;
  std::string ext = fs::path(gltfPath).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const bool glb = ext == ".glb";
  if (ext.empty()) gltfPath += ".gltf";
  else if (!glb && ext != ".gltf")
    return fail(makeError(ErrorCode::kUsage, "--out '" + *out + "': name the model FILE.glb or FILE.gltf" +
                                                 (ext == ".csv" ? "; the CSV is written with --csv FILE.csv" : "")));
  if (csv && fs::path(*csv).lexically_normal() == fs::path(gltfPath).lexically_normal())
    return fail(makeError(ErrorCode::kUsage, "--csv and --out name the same file '" + *csv + "'"));
  if (Status st = checkWritable(gltfPath); !st) return fail(makeError(st.code, "--out: " + st.message));
  if (csv)
    if (Status st = checkWritable(*csv); !st) return fail(makeError(st.code, "--csv: " + st.message));

  auto asset = io::loadMesh(mesh);
  if (!asset.isOk()) return fail(asset.status());
  // What the loader skipped or replaced: printed, or with --strict the error.
  if (a.has("strict") && !asset->warnings.empty()) return fail(io::warningAsError(asset->file, asset->warnings.front()));
  for (const std::string& w : asset->warnings) std::fprintf(stderr, "gsbump: warning: %s\n", w.c_str());
  {
    // --time/--animation: the posed mesh is what is exported (io/pose.h).
    std::optional<double> time;
    if (auto t = a.get("time")) {
      auto v = parseDouble("time", *t);
      if (!v.isOk()) return fail(v.status());
      time = v.value();
    }
    std::vector<std::string> poseNotes;
    auto posed = io::posedForOptions(std::move(asset.value()), a.get("animation").value_or(""), time, poseNotes);
    if (!posed.isOk()) return fail(posed.status());
    for (const std::string& n : poseNotes) std::fprintf(stderr, "gsbump: note: %s\n", n.c_str());
    asset = std::move(posed);
  }
  if (std::none_of(asset->parts.begin(), asset->parts.end(), [](const io::LoadedPart& p) { return p.hasTexcoords; }))
    return fail(io::badInput(asset->file, io::BadInput::kNoTexcoords,
                             "no part has texture coordinates; every tangent method builds its frames from them"));
  progress.step("loaded " + mesh);
  // The scene flattened to world space: one exported mesh per instance (io/flatten.h).
  auto flat = io::flattenAsset(asset.value());
  if (!flat.isOk()) return fail(flat.status());
  progress.step("flattened the scene");
  io::TangentSet set;
  if (usesTangentAttribute(*path)) {  // the attribute method's own CPU generator (core/method_tangents.h)
    auto cpu = io::cpuTangents(flat.value(), gsb::method(*path));
    if (!cpu.isOk()) return fail(cpu.status());
    set = std::move(cpu.value());
  } else {
    auto gpu = gpuTangents(asset.value(), flat.value(), *path, a, progress);
    if (!gpu.isOk()) return fail(gpu.status());
    set = std::move(gpu.value());
    set.method = *method;
    set.perCorner = true;
  }
  progress.step("computed the " + set.method + " tangents");
  // Every tangent unit and finite, the fallback frame flagged where there was none.
  if (Status st = io::finalizeTangents(flat.value(), set); !st) return fail(st);
  progress.step("checked the tangents");
  std::size_t written = 0;
  {
    std::vector<std::optional<std::vector<glm::vec4>>> tangents;
    const io::LoadedAsset copy = io::assetWithTangents(flat->asset, set, &tangents);
    written = vertexCount(copy);
    progress.step("assembled the copy");
    Result<std::string> model = glb ? io::glbBytes(copy, tangents) : Result<std::string>(io::gltfText(copy, tangents));
    if (!model.isOk()) return fail(model.status());
    progress.step(std::string("laid out the ") + (glb ? "GLB" : "glTF"));
    if (Status st = writeTextFile(gltfPath, model.value()); !st) return fail(st);
  }
  progress.step("wrote " + gltfPath);
  if (csv) {
    if (Status st = writeTextFile(*csv, io::tangentCsv(flat->asset, set)); !st) {
      removeWrittenOutput(gltfPath);  // both files or neither (a FIFO or device is left alone)
      return fail(st);
    }
    progress.step("wrote " + *csv);
  }
  std::size_t rows = 0;
  for (const auto& t : set.tangents) rows += t.size();
  std::printf("tangents (%s, per %s): %zu %s; %s copy with TANGENT%s in %s%s\n", set.method.c_str(), set.perCorner ? "corner" : "vertex",
              rows, set.perCorner ? "corners" : "vertices", glb ? "GLB" : "glTF",
              set.weldEqual   ? " (corners of a vertex merged where their tangents are equal)"
              : set.perCorner ? " (unwelded: one vertex per corner)"
                              : "",
              gltfPath.c_str(), csv ? ("; CSV in " + *csv).c_str() : "");
  const auto plural = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
  const std::size_t input = vertexCount(asset.value());
  std::printf("wrote %s in %s, one per instance, in world space (input %s in %s)\n", plural(written, "vertex", "vertices").c_str(),
              plural(set.tangents.size(), "mesh", "meshes").c_str(), plural(input, "vertex", "vertices").c_str(),
              plural(asset->parts.size(), "part", "parts").c_str());
  return 0;
}

}  // namespace gsb
