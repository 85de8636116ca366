#include "core/path.h"

#include <array>

namespace gsb {
namespace {
constexpr std::array<Path, 6> kPaths = {Path::kGs, Path::kGsKilgard, Path::kCpu, Path::kCpuSmooth, Path::kAnalytic, Path::kDerivative};
}

std::string_view pathName(Path p) {
  switch (p) {
    case Path::kGs: return "gs";
    case Path::kGsKilgard: return "gs-kilgard";
    case Path::kCpu: return "cpu";
    case Path::kCpuSmooth: return "cpu-smooth";
    case Path::kAnalytic: return "analytic";
    case Path::kDerivative: return "derivative";
  }
  return "?";
}

std::optional<Path> parsePath(std::string_view name) {
  for (Path p : kPaths)
    if (pathName(p) == name) return p;
  return std::nullopt;
}

std::span<const Path> allPaths() { return kPaths; }

}  // namespace gsb
