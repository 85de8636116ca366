#include "app/tangents_cmd.h"

#include <algorithm>
#include <cctype>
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

// A geometry-stage method (gs, gs-kilgard, up): what the geometry stage emits for the file's scene (one draw per
// instance, in instancesOf order, placed on the GPU as every path places it), one corner
// list per draw; a draw without texcoords (no bump mapping) has an empty list and gets
// the fallback frame in finalizeTangents.
Result<io::TangentSet> gpuTangents(const io::LoadedAsset& asset, const io::FlatAsset& flat, Path path, const Args& a) {
  auto backend = backendOf(a);
  if (!backend.isOk()) return backend.status();
  auto ms = io::sceneFromAsset(std::make_shared<const io::LoadedAsset>(asset), SceneOptions{});
  if (!ms.isOk()) return ms.status();
  auto session = openSession(backend.value(), a);
  if (!session.isOk()) return session.status();
  auto captured = session->renderer->captureFrames(ms->scene, path);
  if (!captured.isOk()) return captured.status();
  const std::size_t parts = flat.asset.parts.size();
  if (captured->size() != parts || ms->drawPart.size() != parts)
    return makeError(ErrorCode::kInternal, "frame capture returned " + std::to_string(captured->size()) + " corner lists for " +
                                               std::to_string(parts) + " instances");
  io::TangentSet set;
  for (std::size_t d = 0; d < parts; ++d) {
    const std::vector<CapturedCorner>& corners = captured.value()[d];
    const io::LoadedPart& part = flat.asset.parts[d];
    const std::size_t want = part.hasTexcoords ? part.mesh.indices.size() : 0;
    if (ms->drawPart[d] != flat.sourcePart[d] || corners.size() != want)
      return makeError(ErrorCode::kInternal, "frame capture: draw " + std::to_string(d) + " returned " + std::to_string(corners.size()) +
                                                 " corners, expected " + std::to_string(want));
    std::vector<glm::vec4> t;
    std::vector<int> f;
    for (const CapturedCorner& c : corners) {
      // Handedness as glTF defines it: bitangent = cross(normal, tangent) * w.
      t.emplace_back(c.t, glm::dot(glm::cross(c.n, c.t), c.b) < 0 ? -1.0f : 1.0f);
      f.push_back(c.flags);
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
  const std::string mesh = a.positional.value_or("");
  const auto method = a.get("method"), out = a.get("out");
  if (mesh.empty() || !method || !out)
    return fail(
        makeError(ErrorCode::kUsage, "tangents needs a mesh file, --method and --out: gsbump tangents MESH --method M --out FILE (M: " +
                                         methodList(kInTangents) + ")"));
  const MethodLookup found = findMethod(*method, kInTangents, "--method", "method");
  if (!found.path) return fail(makeError(ErrorCode::kUsage, found.error));
  const std::optional<Path> path = found.path;
  // --out FILE.glb: FILE.glb and FILE.csv; --out FILE.gltf: FILE.gltf and FILE.csv;
  // --out FILE or FILE.csv: FILE.csv and FILE.gltf.
  std::string base = *out;
  std::string ext = fs::path(base).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const bool glb = ext == ".glb";
  if (ext == ".csv" || ext == ".gltf" || ext == ".glb") base = base.substr(0, base.size() - ext.size());
  const std::string csvPath = base + ".csv", gltfPath = base + (glb ? ".glb" : ".gltf");
  for (const std::string& p : {csvPath, gltfPath})
    if (Status st = checkWritable(p); !st) return fail(makeError(st.code, "--out: " + st.message));

  auto asset = io::loadMesh(mesh);
  if (!asset.isOk()) return fail(asset.status());
  // What the loader skipped or replaced: printed, or with --strict the error.
  if (a.has("strict") && !asset->warnings.empty()) return fail(io::warningAsError(asset->file, asset->warnings.front()));
  for (const std::string& w : asset->warnings) std::fprintf(stderr, "gsbump: warning: %s\n", w.c_str());
  if (std::none_of(asset->parts.begin(), asset->parts.end(), [](const io::LoadedPart& p) { return p.hasTexcoords; }))
    return fail(io::badInput(asset->file, io::BadInput::kNoTexcoords,
                             "no part has texture coordinates; every tangent method builds its frames from them"));
  // The scene flattened to world space: one exported mesh per instance (io/flatten.h).
  auto flat = io::flattenAsset(asset.value());
  if (!flat.isOk()) return fail(flat.status());
  io::TangentSet set;
  if (usesTangentAttribute(*path)) {  // the attribute method's own CPU generator (core/method_tangents.h)
    auto cpu = io::cpuTangents(flat.value(), gsb::method(*path));
    if (!cpu.isOk()) return fail(cpu.status());
    set = std::move(cpu.value());
  } else {
    auto gpu = gpuTangents(asset.value(), flat.value(), *path, a);
    if (!gpu.isOk()) return fail(gpu.status());
    set = std::move(gpu.value());
    set.method = *method;
    set.perCorner = true;
  }
  // Every tangent unit and finite, the fallback frame flagged where there was none.
  if (Status st = io::finalizeTangents(flat.value(), set); !st) return fail(st);
  std::vector<std::optional<std::vector<glm::vec4>>> tangents;
  const io::LoadedAsset copy = io::assetWithTangents(flat->asset, set, &tangents);
  std::string model;
  if (glb) {
    auto bytes = io::glbBytes(copy, tangents);
    if (!bytes.isOk()) return fail(bytes.status());
    model = std::move(bytes.value());
  } else {
    model = io::gltfText(copy, tangents);
  }
  if (Status st = writeTextFile(gltfPath, model); !st) return fail(st);
  if (Status st = writeTextFile(csvPath, io::tangentCsv(flat->asset, set)); !st) {
    removeWrittenOutput(gltfPath);  // both files or neither (a FIFO or device is left alone)
    return fail(st);
  }
  std::size_t rows = 0;
  for (const auto& t : set.tangents) rows += t.size();
  std::printf("tangents (%s, per %s): %zu rows in %s; %s copy with TANGENT%s in %s\n", set.method.c_str(),
              set.perCorner ? "corner" : "vertex", rows, csvPath.c_str(), glb ? "GLB" : "glTF",
              set.weldEqual   ? " (corners of a vertex merged where their tangents are equal)"
              : set.perCorner ? " (unwelded: one vertex per corner)"
                              : "",
              gltfPath.c_str());
  const auto plural = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
  std::printf("wrote %s in %s, one per instance, in world space (input %s in %s)\n",
              plural(vertexCount(copy), "vertex", "vertices").c_str(), plural(copy.parts.size(), "mesh", "meshes").c_str(),
              plural(vertexCount(asset.value()), "vertex", "vertices").c_str(), plural(asset->parts.size(), "part", "parts").c_str());
  return 0;
}

}  // namespace gsb
