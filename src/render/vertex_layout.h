// gsbump render: the one vertex record every path uploads (P, N, uv, tangent; 48 bytes),
// and its offsets in floats, which tangent_setup.comp receives as defines
// (computeDefines, render/program_cache.h) to read the indexed mesh and to write the
// per-corner buffer the compute method draws as a vertex buffer.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

namespace gsb {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 texcoord;
  glm::vec4 tangent;  // unused (zero) on the gs paths, which never bind kAttribTangent
};

inline constexpr std::size_t kVertexFloats = sizeof(Vertex) / sizeof(float);
inline constexpr std::size_t kVertexNormalAt = offsetof(Vertex, normal) / sizeof(float);
inline constexpr std::size_t kVertexTexcoordAt = offsetof(Vertex, texcoord) / sizeof(float);
inline constexpr std::size_t kVertexTangentAt = offsetof(Vertex, tangent) / sizeof(float);
static_assert(sizeof(Vertex) == 12 * sizeof(float) && offsetof(Vertex, position) == 0, "Vertex: packed floats, position first");

}  // namespace gsb
