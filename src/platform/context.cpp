#include "platform/context.h"

namespace gsb {

std::string_view backendName(Backend b) { return b == Backend::kEgl ? "egl" : "osmesa"; }

std::optional<Backend> parseBackend(std::string_view name) {
  if (name == "egl") return Backend::kEgl;
  if (name == "osmesa") return Backend::kOsmesa;
  return std::nullopt;
}

Result<std::unique_ptr<GlContext>> createContext(const ContextOptions& options) {
  return options.backend == Backend::kEgl ? createEglContext(options) : createOsmesaContext(options);
}

}  // namespace gsb
