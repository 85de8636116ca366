#include <gsbump/core/mesh_view.h>

#include <cstring>
#include <limits>
#include <string>

#include <gsbump/core/mesh.h>

namespace gsb {

MeshView viewOf(const Mesh& mesh) {
  MeshView v;
  v.positions = mesh.positions.data();
  v.normals = mesh.normals.data();
  v.texcoords = mesh.texcoords.data();
  v.vertexCount = mesh.positions.size();
  v.indices = mesh.indices.data();
  v.indexType = IndexType::kUint32;
  v.indexCount = mesh.indices.size();
  return v;
}

namespace {

Status fail(const std::string& what) { return makeError(ErrorCode::kInvalidInput, "mesh view: " + what); }

Status checkArray(const void* p, std::size_t stride, std::size_t element, const char* name, const char* strideName, const char* type,
                  std::size_t vertices) {
  if (p == nullptr && vertices > 0) return fail(std::string(name) + " is null");
  if (stride != 0 && stride < element)
    return fail(std::string(strideName) + " " + std::to_string(stride) + " is smaller than a " + type + " (" + std::to_string(element) +
                " bytes)");
  const std::size_t step = stride ? stride : element;
  if (vertices > 0 && vertices - 1 > (std::numeric_limits<std::size_t>::max() - element) / step)
    return fail(std::string(name) + ": " + std::to_string(vertices) + " vertices of stride " + std::to_string(step) +
                " overflow the address range");
  return Status::ok();
}

// Whether any of `count` indices of type I at p is at least `limit`: branch-free, so that
// the compiler vectorises it (SSE2 has no unsigned max, but an unsigned compare it can
// build).
template <class I>
bool anyAtLeast(const unsigned char* p, std::size_t count, std::uint32_t limit) {
  std::uint32_t bad = 0;
  for (std::size_t c = 0; c < count; ++c) {
    I i;
    std::memcpy(&i, p + sizeof(I) * c, sizeof(I));
    bad |= std::uint32_t(std::uint32_t(i) >= limit);
  }
  return bad != 0;
}

bool anyIndexOutOfRange(const MeshView& view) {
  const auto* p = static_cast<const unsigned char*>(view.indices);
  const auto limit = std::uint32_t(view.vertexCount);  // below 2^32 (checked before)
  return view.indexType == IndexType::kUint16 ? anyAtLeast<std::uint16_t>(p, view.indexCount, limit)
                                              : anyAtLeast<std::uint32_t>(p, view.indexCount, limit);
}

}  // namespace

Status checkMeshView(const MeshView& view) {
  if (Status s = checkArray(view.positions, view.positionStride, 12, "positions", "positionStride", "vec3", view.vertexCount); !s) return s;
  if (Status s = checkArray(view.normals, view.normalStride, 12, "normals", "normalStride", "vec3", view.vertexCount); !s) return s;
  if (Status s = checkArray(view.texcoords, view.texcoordStride, 8, "texcoords", "texcoordStride", "vec2", view.vertexCount); !s) return s;
  if (view.vertexCount > std::numeric_limits<std::uint32_t>::max())
    return fail("vertexCount " + std::to_string(view.vertexCount) + " exceeds 2^32 - 1 (indices are 32-bit)");
  if (view.indexType == IndexType::kNone) {
    if (view.indices != nullptr || view.indexCount != 0) return fail("indices given with indexType none");
  } else {
    if (view.indices == nullptr && view.indexCount > 0) return fail("indices is null");
    if (view.indexCount > std::numeric_limits<std::size_t>::max() / 4) return fail("indexCount overflows the address range");
  }
  if (view.cornerCount() % 3 != 0)
    return fail(std::string(view.indexType == IndexType::kNone ? "vertexCount " : "indexCount ") + std::to_string(view.cornerCount()) +
                " is not a multiple of 3 (triangles)");
  // Whether any index is out of range first (a loop the compiler vectorises), the first
  // offender only where there is one.
  if (view.indexType != IndexType::kNone && view.indexCount > 0 && anyIndexOutOfRange(view))
    for (std::size_t c = 0; c < view.indexCount; ++c)
      if (const std::uint32_t i = view.index(c); i >= view.vertexCount)
        return fail("index " + std::to_string(c) + " is " + std::to_string(i) + ", not below vertexCount " +
                    std::to_string(view.vertexCount));
  return Status::ok();
}

}  // namespace gsb
