#include "app/tangents_cmd.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/png_io.h"
#include "app/session.h"
#include "core/tangent_frame.h"
#include "io/errors.h"
#include "io/flatten.h"
#include "io/gltf_writer.h"
#include "io/mesh_scene.h"
#include "io/tangent_export.h"

namespace gsb {
namespace fs = std::filesystem;
namespace {

// Progress on stderr, for an export that runs long enough to need it: each finished step
// is printed once the command has run for over a second (a small file prints nothing).
class Progress {
 public:
  void step(const std::string& what) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (s > 1.0) std::fprintf(stderr, "gsbump: tangents: %s (%.1f s)\n", what.c_str(), s);
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Triangles captured per call of captureFrames: its record (all the capture's outputs,
// CapturedCorner and the raw floats, about 200 bytes a corner) is held for one chunk at a
// time, and only the tangent, sign and flags are kept.
constexpr std::size_t kCaptureChunk = 131072;

constexpr std::uint32_t kNoSlot = 0xffffffffu;

// Triangles [first, first + count) of `src` as a mesh of their own vertices only (in
// order of first use), so that each chunk uploads what it draws. `slot` (vertexCount()
// entries of kNoSlot) is scratch, left as it was found.
void chunkMesh(const Mesh& src, std::size_t first, std::size_t count, std::vector<std::uint32_t>& slot, Mesh& out) {
  out.positions.clear(), out.normals.clear(), out.texcoords.clear(), out.indices.clear();
  for (std::size_t k = 3 * first; k < 3 * (first + count); ++k) {
    const std::uint32_t v = src.indices[k];
    if (slot[v] == kNoSlot) {
      slot[v] = std::uint32_t(out.positions.size());
      out.positions.push_back(src.positions[v]), out.normals.push_back(src.normals[v]), out.texcoords.push_back(src.texcoords[v]);
    }
    out.indices.push_back(slot[v]);
  }
  for (std::size_t k = 3 * first; k < 3 * (first + count); ++k) slot[src.indices[k]] = kNoSlot;
}

// A geometry-stage method (gs, gs-kilgard, up): what the geometry stage emits for the file's scene (one draw per
// instance, in instancesOf order, placed on the GPU as every path places it), one corner
// list per draw; a draw without texcoords (no bump mapping) has an empty list and gets
// the fallback frame in finalizeTangents. Each draw is captured alone, in chunks of
// kCaptureChunk triangles (a one-draw scene whose mesh holds the chunk's triangles,
// chunkMesh): the geometry stage builds each triangle's frame from its own three corners'
// attributes, so the chunks give the corners the whole draw would, bit for bit.
Result<io::TangentSet> gpuTangents(const io::LoadedAsset& asset, const io::FlatAsset& flat, Path path, const Args& a, Progress& progress) {
  auto backend = backendOf(a);
  if (!backend.isOk()) return backend.status();
  auto ms = io::sceneFromAsset(std::make_shared<const io::LoadedAsset>(asset), SceneOptions{});
  if (!ms.isOk()) return ms.status();
  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return session.status();
  const std::size_t parts = flat.asset.parts.size();
  if (ms->scene.draws.size() != parts || ms->drawPart.size() != parts)
    return makeError(ErrorCode::kInternal,
                     "the scene has " + std::to_string(ms->scene.draws.size()) + " draws for " + std::to_string(parts) + " instances");
  Scene& scene = ms->scene;
  const std::vector<Mesh> meshes = std::move(scene.meshes);
  const std::vector<Draw> draws = std::move(scene.draws);
  scene.meshes.assign(1, Mesh{});
  io::TangentSet set;
  for (std::size_t d = 0; d < parts; ++d) {
    const io::LoadedPart& part = flat.asset.parts[d];
    const std::size_t want = part.hasTexcoords ? part.mesh.indices.size() : 0;
    std::vector<glm::vec4> t;
    std::vector<int> f;
    t.reserve(want), f.reserve(want);
    const Mesh& src = meshes[std::size_t(draws[d].mesh)];
    if (ms->drawPart[d] != flat.sourcePart[d] || (draws[d].bump ? src.indices.size() : 0) != want)
      return makeError(ErrorCode::kInternal, "frame capture: draw " + std::to_string(d) + " does not match instance " + std::to_string(d));
    Mesh& m = scene.meshes[0];
    scene.draws.assign(1, draws[d]);
    scene.draws[0].mesh = 0;
    std::vector<std::uint32_t> slot(draws[d].bump ? src.vertexCount() : 0, kNoSlot);
    for (std::size_t first = 0; draws[d].bump && first < src.triangleCount(); first += kCaptureChunk) {
      const std::size_t count = std::min(kCaptureChunk, src.triangleCount() - first);
      chunkMesh(src, first, count, slot, m);
      auto captured = session->renderer->captureFrames(scene, path);
      if (!captured.isOk()) return captured.status();
      if (captured->size() != 1 || captured.value()[0].size() != 3 * count)
        return makeError(ErrorCode::kInternal, "frame capture: draw " + std::to_string(d) + " returned a wrong number of corners");
      for (const CapturedCorner& c : captured.value()[0]) {
        // Handedness as glTF defines it: bitangent = cross(normal, tangent) * w.
        t.emplace_back(c.t, glm::dot(glm::cross(c.n, c.t), c.b) < 0 ? -1.0f : 1.0f);
        f.push_back(c.flags);
      }
      if (src.triangleCount() > kCaptureChunk)
        progress.step("captured " + std::to_string(first + count) + " of " + std::to_string(src.triangleCount()) + " triangles of mesh " +
                      std::to_string(d));
    }
    set.tangents.push_back(std::move(t));
    set.flags.push_back(std::move(f));
  }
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
  if (std::none_of(asset->parts.begin(), asset->parts.end(), [](const io::LoadedPart& p) { return p.hasTexcoords; }))
    return fail(io::badInput(asset->file, io::BadInput::kNoTexcoords,
                             "no part has texture coordinates; every tangent method builds its frames from them"));
  progress.step("loaded " + mesh);
  // The scene flattened to world space: one exported mesh per instance (io/flatten.h).
  auto flat = io::flattenAsset(asset.value());
  if (!flat.isOk()) return fail(flat.status());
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
  std::size_t written = 0;
  {
    std::vector<std::optional<std::vector<glm::vec4>>> tangents;
    const io::LoadedAsset copy = io::assetWithTangents(flat->asset, set, &tangents);
    written = vertexCount(copy);
    Result<std::string> model = glb ? io::glbBytes(copy, tangents) : Result<std::string>(io::gltfText(copy, tangents));
    if (!model.isOk()) return fail(model.status());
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
