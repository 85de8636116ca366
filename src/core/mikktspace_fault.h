// gsbump core (internal): known bugs to inject into the MikkTSpace generator, so that a test
// can show its checks catch them. Not part of the library's API (never installed).
#pragma once

#include <gsbump/core/mikktspace.h>

namespace gsb {

// No handedness split (triangles of either orientation join one group), and area instead of
// corner-angle weights.
enum class MikkFault : std::uint8_t { kNone, kNoHandednessSplit, kAreaWeights };

// mikkTangents (the Mesh overload, unchecked) with `fault` injected.
MikkStats mikkTangentsWithFault(const Mesh& mesh, std::span<glm::vec4> out, MikkWorkspace& work, std::span<std::uint8_t> flags,
                                std::span<MikkExtras> extras, std::span<std::uint32_t> weld, MikkFault fault, unsigned threads = 1);

}  // namespace gsb
