// gsbump app: what every command shares around its work: the one error path (fail), the
// options that choose the GL backend and frame formulation, and the one setup of a
// context and its renderer.
#pragma once

#include <memory>
#include <string>

#include <gsbump/core/status.h>
#include "app/args.h"
#include "platform/context.h"
#include "render/renderer.h"

namespace gsb {

// Prints "gsbump: error: <message>" on stderr (shader and GL failures carry the driver's
// log below the first line) and returns the status's exit code (core/status.h).
int fail(const Status& st);

// --backend, default egl: kUsage naming the unknown backend.
Result<Backend> backendOf(const Args& args);
// --formulation robust|naive, default robust.
Result<Formulation> formulationOf(const Args& args);
// --size WxH, `fallback` where not given, each side at most `limit`.
Result<glm::ivec2> sizeOf(const Args& args, glm::ivec2 fallback, int limit);
// KHR_debug output: always in debug builds, else with --gl-debug.
bool glDebugOf(const Args& args);

// The renderer on the current context of `getProc`; a failure is prefixed with `where`
// ("backend egl: ...", "demo: ...").
Result<std::unique_ptr<Renderer>> createRenderer(GetProcAddressFn getProc, bool debug, const std::string& where);

struct GlSession {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
};

// A headless context on `backend` and its renderer. With --verbose, logs the context and
// GL_VENDOR / RENDERER / VERSION on stderr.
Result<GlSession> openSession(Backend backend, const Args& args);

}  // namespace gsb
