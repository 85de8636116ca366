// gsbump core: a view of the caller's own vertex and index arrays (pointer, count, byte
// stride), so that a generator reads an engine's buffers where they are instead of a copy
// into gsbump's Mesh.
//
// Layout
// - positions and normals: 3 floats per vertex; texcoords: 2 floats per vertex; each array
//   starts at its pointer and vertex v is at pointer + v * stride bytes. A stride of 0 means
//   tightly packed (12 bytes for a vec3, 8 for a vec2). Interleaved buffers are the usual
//   case: the three pointers into one buffer, the same stride (e.g. 32 bytes for P, N, uv).
// - indices: 16- or 32-bit unsigned, 3 per triangle, tightly packed; or none, when the
//   vertices are a triangle list (corner c is vertex c).
// - Nothing needs to be aligned: every element is read with memcpy.
//
// Preconditions (checkMeshView checks them and names the first that fails; every generator
// taking a MeshView calls it at entry):
// - positions non-null, and normals and texcoords non-null where the generator reads them
//   (every tangent generator reads all three);
// - each stride 0 or at least its element's size;
// - the corner count (indexCount, or vertexCount when there are no indices) a multiple of 3;
// - every index below vertexCount;
// - vertexCount and every offset v * stride representable (no overflow of std::size_t).
// The view does not own anything: the arrays must outlive every call that uses it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include <glm/glm.hpp>

#include <gsbump/core/status.h>

namespace gsb {

struct Mesh;

enum class IndexType : std::uint8_t { kNone, kUint16, kUint32 };

struct MeshView {
  const void* positions = nullptr;
  std::size_t positionStride = 0;  // bytes; 0: 12
  const void* normals = nullptr;
  std::size_t normalStride = 0;  // bytes; 0: 12
  const void* texcoords = nullptr;
  std::size_t texcoordStride = 0;  // bytes; 0: 8
  std::size_t vertexCount = 0;
  const void* indices = nullptr;  // indexCount indices of indexType, or nullptr with kNone
  IndexType indexType = IndexType::kNone;
  std::size_t indexCount = 0;

  std::size_t cornerCount() const { return indexType == IndexType::kNone ? vertexCount : indexCount; }
  std::size_t triangleCount() const { return cornerCount() / 3; }

  // Vertex v's attributes (v < vertexCount; not checked here).
  glm::vec3 position(std::size_t v) const { return read<glm::vec3>(positions, positionStride, v); }
  glm::vec3 normal(std::size_t v) const { return read<glm::vec3>(normals, normalStride, v); }
  glm::vec2 texcoord(std::size_t v) const { return read<glm::vec2>(texcoords, texcoordStride, v); }
  // The vertex of corner c (c < cornerCount(); not checked here).
  std::uint32_t index(std::size_t c) const {
    switch (indexType) {
      case IndexType::kUint16: {
        std::uint16_t i;
        std::memcpy(&i, static_cast<const unsigned char*>(indices) + 2 * c, 2);
        return i;
      }
      case IndexType::kUint32: {
        std::uint32_t i;
        std::memcpy(&i, static_cast<const unsigned char*>(indices) + 4 * c, 4);
        return i;
      }
      case IndexType::kNone: break;
    }
    return std::uint32_t(c);
  }

 private:
  template <class V>
  static V read(const void* base, std::size_t stride, std::size_t v) {
    V x;
    std::memcpy(&x, static_cast<const unsigned char*>(base) + v * (stride ? stride : sizeof(V)), sizeof(V));
    return x;
  }
};

// A view of a Mesh's arrays (no copy; the Mesh must outlive it).
MeshView viewOf(const Mesh& mesh);

// The preconditions above, for a generator that reads positions, normals and texcoords.
// kInvalidInput naming the first that fails, e.g. "mesh view: index 7 is 40, not
// below vertexCount 12", "mesh view: normals is null", "mesh view: texcoordStride 4 is
// smaller than a vec2 (8 bytes)".
[[nodiscard]] Status checkMeshView(const MeshView& view);

}  // namespace gsb
