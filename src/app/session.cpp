#include "app/session.h"

#include <cstdio>

namespace gsb {

int fail(const Status& st) {
  std::fprintf(stderr, "gsbump: error: %s\n", st.message.c_str());
  return st.exitCode();
}

Result<Backend> backendOf(const Args& args) {
  const std::string name = args.get("backend").value_or("egl");
  const auto b = parseBackend(name);
  if (!b) return makeError(ErrorCode::kUsage, "--backend: unknown backend '" + name + "' (known: egl, osmesa)");
  return *b;
}

Result<Formulation> formulationOf(const Args& args) {
  const std::string f = args.get("formulation").value_or("robust");
  if (f == "robust") return Formulation::kRobust;
  if (f == "naive") return Formulation::kNaive;
  return makeError(ErrorCode::kUsage, "--formulation: unknown formulation '" + f + "' (known: robust, naive)");
}

Result<glm::ivec2> sizeOf(const Args& args, glm::ivec2 fallback, int limit) {
  const auto text = args.get("size");
  return text ? parseSize("size", *text, limit) : Result<glm::ivec2>(fallback);
}

bool glDebugOf([[maybe_unused]] const Args& args) {
#ifndef NDEBUG
  return true;  // debug builds always run with KHR_debug output
#else
  return args.has("gl-debug");
#endif
}

Result<std::unique_ptr<Renderer>> createRenderer(GetProcAddressFn getProc, bool debug, const std::string& where) {
  auto r = Renderer::create(getProc, debug);
  if (!r.isOk()) return makeError(r.status().code, where + ": " + r.status().message);
  return std::move(r.value());
}

Result<GlSession> openSession(Backend backend, const Args& args) {
  const bool debug = glDebugOf(args);
  GlSession s;
  auto ctx = createContext({backend, debug});
  if (!ctx.isOk()) return ctx.status();
  s.context = std::move(ctx.value());
  auto r = createRenderer(s.context->getProcAddress(), debug, "backend " + std::string(backendName(backend)));
  if (!r.isOk()) return r.status();
  s.renderer = std::move(r.value());
  if (args.has("verbose")) {
    const GlInfo& i = s.renderer->info();
    std::fprintf(stderr, "gsbump: %s\n  GL_VENDOR   %s\n  GL_RENDERER %s\n  GL_VERSION  %s\n", s.context->describe().c_str(),
                 i.vendor.c_str(), i.renderer.c_str(), i.version.c_str());
  }
  return s;
}

}  // namespace gsb
