#include "app/scene_options.h"

#include <cstdio>

#include "app/png_io.h"

namespace gsb {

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
  if (auto d = args.get("displace")) {
    auto v = parseFloat("displace", *d);
    if (!v.isOk()) return v.status();
    o.displace = v.value();
  }
  o.detailBump = args.has("detail-bump");
  o.shadows = args.has("shadows");
  o.strict = args.has("strict");
  if (auto t = args.get("time")) {
    auto v = parseDouble("time", *t);
    if (!v.isOk()) return v.status();
    o.time = v.value();
  }
  if (auto n = args.get("animation")) {
    if (n->empty()) return makeError(ErrorCode::kUsage, "--animation: name an animation or give its index");
    o.animation = *n;
  }
  if (auto m = args.get("mesh")) {
    if (args.has("scene")) return makeError(ErrorCode::kUsage, "--mesh and --scene are exclusive (--mesh FILE is the scene)");
    o.meshFile = *m;
  }
  if (auto f = args.get("normal-map")) {
    auto img = readImage("--normal-map", *f);
    if (!img.isOk()) return img.status();
    o.normalMap = std::move(img.value());
  }
  if (auto f = args.get("height-map")) {
    auto img = readHeightImage("--height-map", *f);
    if (!img.isOk()) return img.status();
    o.heightMap = std::make_shared<const ImageF>(std::move(img.value()));
  }
  return o;
}

void printLoadMessages(const io::MeshScene& ms) {
  for (const std::string& w : ms.warnings) std::fprintf(stderr, "gsbump: warning: %s\n", w.c_str());
  // Not a warning (nothing was wrong with the file, --strict lets it pass): what the
  // scene does not need is left out, and each such part says so.
  for (const std::string& line : ms.bumpLeftOut) std::fprintf(stderr, "gsbump: note: %s\n", line.c_str());
  for (const std::string& line : ms.poseNotes) std::fprintf(stderr, "gsbump: note: %s\n", line.c_str());
}

}  // namespace gsb
