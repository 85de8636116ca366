#include "app/tangents_cmd.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/png_io.h"
#include "core/tangent_frame.h"
#include "io/errors.h"
#include "io/gltf_writer.h"
#include "io/mesh_scene.h"
#include "io/tangent_export.h"
#include "platform/context.h"
#include "render/renderer.h"

namespace gsb {
namespace fs = std::filesystem;
namespace {

int fail(const Status& st) {
  std::fprintf(stderr, "gsbump: error: %s\n", st.message.c_str());
  return st.exitCode();
}

Result<io::TangentSet> gpuTangents(const io::LoadedAsset& asset, Path path, const Args& a) {
  const std::string name = a.get("backend").value_or("egl");
  const auto backend = parseBackend(name);
  if (!backend) return makeError(ErrorCode::kUsage, "--backend: unknown backend '" + name + "' (known: egl, osmesa)");
  auto ms = io::sceneFromAsset(std::make_shared<const io::LoadedAsset>(asset), SceneOptions{});
  if (!ms.isOk()) return ms.status();
  const bool debug = a.has("gl-debug");
  auto ctx = createContext({*backend, debug});
  if (!ctx.isOk()) return ctx.status();
  auto renderer = Renderer::create(ctx.value()->getProcAddress(), debug);
  if (!renderer.isOk()) return renderer.status();
  auto captured = renderer.value()->captureFrames(ms->scene, path);
  if (!captured.isOk()) return captured.status();
  if (captured->size() != asset.parts.size()) return makeError(ErrorCode::kInternal, "frame capture returned one list per draw, not per part");
  io::TangentSet set;
  for (std::size_t p = 0; p < asset.parts.size(); ++p) {
    const std::vector<CapturedCorner>& corners = captured.value()[p];
    if (corners.size() != asset.parts[p].mesh.indices.size()) return makeError(ErrorCode::kInternal, "frame capture returned a short corner list");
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

}  // namespace

int runTangentsCommand(int argc, char** argv) {
  // gsbump tangents MESH --method M --out FILE: MESH is the one positional argument.
  std::vector<char*> rest = {argv[0], argv[1]};
  std::string mesh;
  for (int i = 2; i < argc; ++i) {
    if (i == 2 && std::string(argv[i]).rfind("--", 0) != 0) mesh = argv[i];
    else rest.push_back(argv[i]);
  }
  auto parsed = parseArgs(int(rest.size()), rest.data(), {"method", "out", "backend"}, {"gl-debug", "verbose", "strict"});
  if (!parsed.isOk()) return fail(parsed.status());
  const Args& a = parsed.value();
  const auto method = a.get("method"), out = a.get("out");
  if (mesh.empty() || !method || !out)
    return fail(makeError(ErrorCode::kUsage, "tangents needs a mesh file, --method and --out: gsbump tangents MESH --method cpu|cpu-smooth|gs|gs-kilgard --out FILE"));
  const auto path = parsePath(*method);
  if (!path || (*path != Path::kCpu && *path != Path::kCpuSmooth && *path != Path::kGs && *path != Path::kGsKilgard))
    return fail(makeError(ErrorCode::kUsage, "--method: unknown method '" + *method + "' (known: cpu, cpu-smooth, gs, gs-kilgard)"));
  std::string base = *out;
  const std::string ext = fs::path(base).extension().string();
  if (ext == ".csv" || ext == ".gltf") base = base.substr(0, base.size() - ext.size());
  const std::string csvPath = base + ".csv", gltfPath = base + ".gltf";
  for (const std::string& p : {csvPath, gltfPath})
    if (Status st = checkWritable(p); !st) return fail(makeError(st.code, "--out: " + st.message));

  auto asset = io::loadMesh(mesh);
  if (!asset.isOk()) return fail(asset.status());
  // What the loader skipped or replaced: printed, or with --strict the error.
  if (a.has("strict") && !asset->warnings.empty()) return fail(io::warningAsError(asset->file, asset->warnings.front()));
  for (const std::string& w : asset->warnings) std::fprintf(stderr, "gsbump: warning: %s\n", w.c_str());
  io::TangentSet set;
  set.method = *method;
  set.perCorner = *path != Path::kCpuSmooth;
  if (*path == Path::kCpu || *path == Path::kCpuSmooth) {
    for (const io::LoadedPart& part : asset->parts) {
      std::vector<int> flags;
      if (*path == Path::kCpu) {
        set.tangents.push_back(cornerTangents(part.mesh, Formulation::kRobust, nullptr, &flags));
        set.flags.push_back(std::move(flags));
      } else {
        set.tangents.push_back(smoothVertexTangents(part.mesh));
        set.flags.emplace_back(part.mesh.positions.size(), 0);
      }
    }
  } else {
    auto gpu = gpuTangents(asset.value(), *path, a);
    if (!gpu.isOk()) return fail(gpu.status());
    gpu->method = set.method;
    set = std::move(gpu.value());
  }
  std::vector<std::optional<std::vector<glm::vec4>>> tangents;
  const io::LoadedAsset copy = io::assetWithTangents(asset.value(), set, &tangents);
  if (Status st = writeTextFile(gltfPath, io::gltfText(copy, tangents)); !st) return fail(st);
  if (Status st = writeTextFile(csvPath, io::tangentCsv(asset.value(), set)); !st) {
    std::error_code ec;
    fs::remove(gltfPath, ec);  // both files or neither
    return fail(st);
  }
  std::size_t rows = 0;
  for (const auto& t : set.tangents) rows += t.size();
  std::printf("tangents (%s, per %s): %zu rows in %s; glTF copy with TANGENT%s in %s\n", set.method.c_str(),
              set.perCorner ? "corner" : "vertex", rows, csvPath.c_str(), set.perCorner ? " (unwelded: one vertex per corner)" : "",
              gltfPath.c_str());
  return 0;
}

}  // namespace gsb
