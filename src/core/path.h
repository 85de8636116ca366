// gsbump core: the tangent-setup paths under test.
//
// Each path names where the tangent frame comes from. No path ever substitutes another:
// a path that cannot run on a scene is an error, so a comparison never compares a
// method with itself.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace gsb {

enum class Path {
  kGs,          // geometry shader, Lengyel's convention (dP/ds, dP/dt), Gram-Schmidt per vertex
  kGsKilgard,   // geometry shader, Kilgard 2007: normalised texcoord gradients x vertex normal
  kCpu,         // CPU Lengyel per triangle corner (double), uploaded as attributes, no geometry stage
  kCpuSmooth,   // CPU Lengyel per vertex, accumulated over shared vertices
  kAnalytic,    // analytic frame as attributes (only where the scene has one: torus)
  kDerivative,  // per-pixel cotangent frame from screen-space derivatives (Schüler 2013), no geometry stage
};

std::string_view pathName(Path p);
std::optional<Path> parsePath(std::string_view name);
std::span<const Path> allPaths();

// True for the paths whose frame is built in a geometry shader.
constexpr bool usesGeometryStage(Path p) { return p == Path::kGs || p == Path::kGsKilgard; }
// True for the paths that upload a tangent attribute computed on the CPU.
constexpr bool usesTangentAttribute(Path p) { return p == Path::kCpu || p == Path::kCpuSmooth || p == Path::kAnalytic; }

}  // namespace gsb
