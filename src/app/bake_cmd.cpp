#include "app/bake_cmd.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include <gsbump/io/errors.h>
#include "app/bake_check.h"
#include "app/png_io.h"
#include "app/scene_options.h"
#include "app/session.h"
#include "app/text.h"
#include "bake/bake_frames.h"
#include "bake/map_png.h"
#include "scene/mesh_scene.h"

namespace gsb {
namespace {

Result<io::MeshScene> loadSide(const Args& a, const char* option) {
  SceneOptions so;
  so.meshFile = *a.get(option);
  so.strict = a.has("strict");
  auto built = io::buildSceneOrMesh("mesh", so);
  if (!built.isOk()) return built.status();
  printLoadMessages(built.value());
  return built;
}

// HIGH as one world-space mesh: every draw's surface, placed and moved by its model matrix.
Mesh highMesh(const Scene& scene) {
  Mesh all;
  for (const Draw& d : scene.draws) {
    Mesh scratch;
    Mesh m = surfaceMesh(scene, d, scratch);
    const glm::mat3 turn(d.model);
    for (glm::vec3& p : m.positions) p = glm::vec3(d.model * glm::vec4(p, 1.0f));
    for (glm::vec3& n : m.normals) n = turn * n;
    appendMesh(all, m);
  }
  return all;
}

void grow(glm::dvec3& lo, glm::dvec3& hi, const glm::dvec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }

Result<BakeFault> faultOf(const Args& a) {
  const auto f = a.get("fault");
  if (!f) return BakeFault::kNone;
  if (*f == "flip-handedness") return BakeFault::kFlipHandedness;
  if (*f == "renormalized") return BakeFault::kRenormalized;
  return makeError(ErrorCode::kUsage, "--fault: unknown bake fault '" + *f + "' (known: flip-handedness, renormalized)");
}

}  // namespace

int runBake(const Args& a) {
  if (!a.has("high") || !a.has("low") || !a.has("method") || !a.has("out"))
    return fail(makeError(ErrorCode::kUsage, "bake needs --high FILE, --low FILE, --method M and --out MAP.png"));
  const std::string out = *a.get("out");
  const std::optional<Path> path = parsePath(*a.get("method"));
  if (!path)
    return fail(makeError(ErrorCode::kUsage, "--method: unknown method '" + *a.get("method") + "' (known: " + bakeableMethodList() + ")"));
  const Method& m = method(*path);
  auto size = sizeOf(a, {1024, 1024}, 8192);
  if (!size.isOk()) return fail(size.status());
  int dilate = 16;
  if (const auto d = a.get("dilate")) {
    if (*d == "0") dilate = 0;
    else if (auto n = parseCount("dilate", *d, 1024); n.isOk()) dilate = n.value();
    else return fail(makeError(ErrorCode::kUsage, "--dilate: '" + *d + "' is not a whole number of passes in 0..1024"));
  }
  std::optional<double> maxDistance;
  if (const auto d = a.get("max-distance")) {
    auto v = parseDouble("max-distance", *d);
    if (!v.isOk()) return fail(v.status());
    if (!(v.value() > 0) || !std::isfinite(v.value()) || v.value() > 1e30)
      return fail(makeError(ErrorCode::kUsage, "--max-distance: '" + *d + "' is not a positive finite distance"));
    maxDistance = v.value();
  }
  int threads = 0;
  if (const auto t = a.get("threads")) {
    auto n = parseCount("threads", *t, 256);
    if (!n.isOk()) return fail(n.status());
    threads = n.value();
  }
  auto fault = faultOf(a);
  if (!fault.isOk()) return fail(fault.status());
  auto backend = backendOf(a);
  if (!backend.isOk()) return fail(backend.status());
  glm::ivec2 checkSize{256, 256};
  if (const auto cs = a.get("check-size")) {
    auto v = parseSize("check-size", *cs, 4096);
    if (!v.isOk()) return fail(v.status());
    checkSize = v.value();
  }
  if (Status st = checkWritable(out); !st) return fail(makeError(st.code, "--out: " + st.message));
  if (out == "-") return fail(makeError(ErrorCode::kUsage, "--out: the map must be a file (the check reads it back)"));

  auto low = loadSide(a, "low");
  if (!low.isOk()) return fail(low.status());
  bool anyBump = false;
  for (const Draw& d : low->scene.draws) anyBump = anyBump || d.bump;
  if (!anyBump)
    return fail(
        io::badInput(*a.get("low"), io::BadInput::kNoTexcoords, "no part has texture coordinates: there is no layout to bake a map into"));
  if (Status st = bakeableMethod(low->scene, m); !st) return fail(st);
  auto high = loadSide(a, "high");
  if (!high.isOk()) return fail(high.status());
  const Mesh highWorld = highMesh(high->scene);
  if (highWorld.triangleCount() == 0) return fail(io::badInput(*a.get("high"), io::BadInput::kEmpty, "no triangles to cast rays at"));

  const Scene surface = surfaceScene(low->scene);
  const std::vector<BakeTriangle> tris = bakeTriangles(surface, m, Formulation::kRobust);
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const BakeTriangle& t : tris)
    for (const glm::dvec3& p : t.p) grow(lo, hi, p);
  for (const glm::vec3& p : highWorld.positions) grow(lo, hi, glm::dvec3(p));
  const double diagonal = glm::length(hi - lo);
  BakeOptions o;
  o.width = size->x, o.height = size->y;
  o.maxDistance = maxDistance.value_or(0.05 * diagonal);
  o.dilate = dilate;
  o.maxCode = a.has("16bit") ? 65535 : 255;
  o.threads = threads;
  o.fault = fault.value();
  const bool quiet = a.has("quiet");
  const auto t0 = std::chrono::steady_clock::now();
  if (!quiet)
    o.progress = [&](double done) {
      std::fprintf(stderr, "gsbump: bake: %3.0f%% of the rows (%.1f s)\n", 100 * done,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
  auto caster = RayCaster::build(highWorld);
  if (!caster.isOk()) return fail(caster.status());
  const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const BakedMap map = bakeNormalMap(tris, *caster.value(), o);
  auto png = encodeMapPng(map.width, map.height, map.codes, o.maxCode == 255 ? 8 : 16);
  if (!png.isOk()) return fail(png.status());
  if (Status st = writeOutput(out, png.value()); !st) return fail(st);

  const BakeStats& s = map.stats;
  std::vector<std::string> lines;
  lines.push_back(format("bake: %s frames, %dx%d, %d-bit, '%s' (%zu triangles) onto '%s' (%zu triangles)%s", std::string(m.name).c_str(),
                         map.width, map.height, o.maxCode == 255 ? 8 : 16, a.get("high")->c_str(), highWorld.triangleCount(),
                         a.get("low")->c_str(), tris.size(), o.fault == BakeFault::kNone ? "" : (", fault " + *a.get("fault")).c_str()));
  lines.push_back(format("texels: %zu of %zu covered by the low triangles (%zu covered again by a later triangle: overlapping UVs)",
                         s.texelsOwned, std::size_t(map.width) * std::size_t(map.height), s.texelsOverlapped));
  lines.push_back(
      format("rays: %zu hit (%zu outside, %zu inside; farthest %.4g), %zu hit nothing within %.4g (the low normal stored there), "
             "%zu singular frames (flat)",
             s.hits, s.hitsOutside, s.hitsInside, s.maxHitDistance, s.misses, o.maxDistance, s.singular));
  if (s.trianglesWithoutUvArea || s.trianglesTooWide)
    lines.push_back(format("triangles: %zu with no UV area (cover no texel), %zu spanning more than %d repeats of the map (left out)",
                           s.trianglesWithoutUvArea, s.trianglesTooWide, kMaxTiles));
  lines.push_back(format("dilation: %zu texels filled in up to %d passes, %zu left flat", s.dilated, dilate, s.empty));
  lines.push_back(format("time: BVH %.3f s, %zu rays in %.3f s on %d threads: %.3g rays/s", buildSeconds, s.rays, s.seconds, s.threads,
                         s.seconds > 0 ? double(s.rays) / s.seconds : 0.0));
  lines.push_back("wrote " + out);
  if (!a.has("check")) {
    for (const std::string& l : lines) std::printf("%s\n", l.c_str());
    return 0;
  }
  BakeCheckSetup setup;
  setup.low = &low->scene;
  setup.high = &high->scene;
  setup.baked = *path;
  setup.lowTriangles = &tris;  // the fault lives in bakeNormalMap alone: these are the runtime's
  setup.map = &map;
  setup.caster = caster.value().get();
  setup.maxDistance = o.maxDistance;
  setup.mapPath = out;
  setup.size = checkSize;
  setup.backend = backend.value();
  auto report = runBakeCheck(setup, a);
  if (!report.isOk()) return fail(report.status());
  const std::vector<std::string> check = bakeCheckLines(report.value(), std::string(m.name));
  std::printf("%s\n", check[0].c_str());
  for (const std::string& l : lines) std::printf("%s\n", l.c_str());
  for (std::size_t i = 1; i < check.size(); ++i) std::printf("%s\n", check[i].c_str());
  return report->pass() ? 0 : 1;
}

}  // namespace gsb
