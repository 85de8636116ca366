// The options the torus benchmarks on a GL context share, their one way of failing, and
// the context, renderer and torus they all open (openTorusBench):
//
//   --tess S,T  --size N  --rounds R  --frames F  --backend egl|osmesa
//
// (--frames only where the program draws frames). Bad arguments, and any failure the
// program reports through benchUsage: one line "PROGRAM: what" on stderr, exit 2.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "platform/context.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace gsb {

struct TorusBenchArgs {
  int tessS = 1024, tessT = 512, size = 256, rounds = 9, frames = 5;
  Backend backend = Backend::kEgl;
};

[[noreturn]] inline void benchUsage(const char* program, const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", program, what.c_str());
  std::exit(2);
}

// `defaults` with the options of argv applied.
inline TorusBenchArgs parseTorusBenchArgs(int argc, char** argv, const char* program, TorusBenchArgs defaults, bool drawsFrames) {
  TorusBenchArgs a = defaults;
  const auto intArg = [&](const char* s, int lo, int hi, const char* name) {
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (!*s || (*end && *end != ',') || v < lo || v > hi)
      benchUsage(program, std::string(name) + ": expected an integer " + std::to_string(lo) + ".." + std::to_string(hi));
    return int(v);
  };
  for (int k = 1; k < argc; ++k) {
    const std::string o = argv[k];
    if (k + 1 >= argc) benchUsage(program, "'" + o + "' needs a value");
    const char* v = argv[++k];
    if (o == "--tess") {
      a.tessS = intArg(v, 3, 4096, "--tess S");
      const char* comma = std::strchr(v, ',');
      if (!comma) benchUsage(program, "--tess: expected S,T");
      a.tessT = intArg(comma + 1, 3, 4096, "--tess T");
    } else if (o == "--size") a.size = intArg(v, 1, 4096, "--size");
    else if (o == "--rounds") a.rounds = intArg(v, 1, 1000, "--rounds");
    else if (o == "--frames" && drawsFrames) a.frames = intArg(v, 1, 1000, "--frames");
    else if (o == "--backend") {
      if (std::string(v) == "osmesa") a.backend = Backend::kOsmesa;
      else if (std::string(v) != "egl") benchUsage(program, "--backend: expected egl or osmesa");
    } else benchUsage(program, "unknown option '" + o + "'");
  }
  return a;
}

// What every torus bench opens first: a context of the chosen backend, a renderer on it
// and the torus of --tess, built in host memory before any prepare (sceneMs: how long
// that took). Any failure goes through benchUsage.
struct TorusBench {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
  Scene scene;
  double sceneMs = 0;
};

inline TorusBench openTorusBench(const TorusBenchArgs& a, const char* program) {
  TorusBench b;
  auto ctx = createContext({a.backend, false});
  if (!ctx.isOk()) benchUsage(program, ctx.status().message);
  b.context = std::move(ctx.value());
  auto renderer = Renderer::create(b.context->getProcAddress(), false);
  if (!renderer.isOk()) benchUsage(program, renderer.status().message);
  b.renderer = std::move(renderer.value());
  SceneOptions so;
  so.tess = glm::ivec2(a.tessS, a.tessT);
  const auto t0 = std::chrono::steady_clock::now();
  auto scene = buildScene("torus", so);
  if (!scene.isOk()) benchUsage(program, scene.status().message);
  b.sceneMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  b.scene = std::move(scene.value());
  return b;
}

}  // namespace gsb
