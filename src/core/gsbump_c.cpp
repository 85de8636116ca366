// The C API (include/gsbump/gsbump_c.h, the manual): the C arguments checked and named as
// the C header spells them, then the MeshView generators. No exception leaves a function
// here: std::bad_alloc becomes GSB_ERROR_OUT_OF_MEMORY, anything else GSB_ERROR_INTERNAL.
// The messages live in fixed thread-local buffers, so reporting a failure (out of memory
// included) never allocates.
#include <gsbump/gsbump_c.h>

#include <gsbump/core/mikktspace.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <new>
#include <span>
#include <string>
#include <type_traits>

#include <glm/glm.hpp>

#include <gsbump/core/fast_tangents.h>
#include <gsbump/core/mesh_view.h>
#include <gsbump/core/status.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/up_frame.h>

namespace {

// ---------------------------------------------------------------- where C and C++ must agree

// gsb_status mirrors gsb::ErrorCode value for value (GSB_ERROR_OUT_OF_MEMORY is the C API's own).
static_assert(GSB_OK == int(gsb::ErrorCode::kOk));
static_assert(GSB_ERROR_USAGE == int(gsb::ErrorCode::kUsage));
static_assert(GSB_ERROR_INVALID_INPUT == int(gsb::ErrorCode::kInvalidInput));
static_assert(GSB_ERROR_NON_FINITE == int(gsb::ErrorCode::kNonFinite));
static_assert(GSB_ERROR_IO == int(gsb::ErrorCode::kIo));
static_assert(GSB_ERROR_CONTEXT_FAILED == int(gsb::ErrorCode::kContextFailed));
static_assert(GSB_ERROR_SHADER_FAILED == int(gsb::ErrorCode::kShaderFailed));
static_assert(GSB_ERROR_GL == int(gsb::ErrorCode::kGlError));
static_assert(GSB_ERROR_INTERNAL == int(gsb::ErrorCode::kInternal));
static_assert(GSB_ERROR_OUT_OF_MEMORY == int(gsb::ErrorCode::kInternal) + 1, "GSB_ERROR_OUT_OF_MEMORY follows the mirrored codes");

static_assert(GSB_INDEX_NONE == int(gsb::IndexType::kNone));
static_assert(GSB_INDEX_UINT16 == int(gsb::IndexType::kUint16));
static_assert(GSB_INDEX_UINT32 == int(gsb::IndexType::kUint32));
static_assert(GSB_FORMULATION_ROBUST == int(gsb::Formulation::kRobust));
static_assert(GSB_FORMULATION_NAIVE == int(gsb::Formulation::kNaive));

// Every field of gsb_mesh_view has its MeshView twin's type (index_type aside: int32_t in
// C, checked and converted), so the conversion below neither narrows nor widens.
template <class A, class B>
constexpr bool kSame = std::is_same_v<A, B>;
static_assert(kSame<decltype(gsb_mesh_view::positions), decltype(gsb::MeshView::positions)>);
static_assert(kSame<decltype(gsb_mesh_view::position_stride), decltype(gsb::MeshView::positionStride)>);
static_assert(kSame<decltype(gsb_mesh_view::normals), decltype(gsb::MeshView::normals)>);
static_assert(kSame<decltype(gsb_mesh_view::normal_stride), decltype(gsb::MeshView::normalStride)>);
static_assert(kSame<decltype(gsb_mesh_view::texcoords), decltype(gsb::MeshView::texcoords)>);
static_assert(kSame<decltype(gsb_mesh_view::texcoord_stride), decltype(gsb::MeshView::texcoordStride)>);
static_assert(kSame<decltype(gsb_mesh_view::vertex_count), decltype(gsb::MeshView::vertexCount)>);
static_assert(kSame<decltype(gsb_mesh_view::indices), decltype(gsb::MeshView::indices)>);
static_assert(kSame<decltype(gsb_mesh_view::index_count), decltype(gsb::MeshView::indexCount)>);

// The outputs: 4 floats per tangent are a glm::vec4 (no padding, no alignment beyond a
// float's), an int32_t flag is the C++ API's int.
static_assert(sizeof(glm::vec4) == 4 * sizeof(float) && alignof(glm::vec4) == alignof(float));
static_assert(sizeof(int) == sizeof(std::int32_t) && alignof(int) == alignof(std::int32_t));

// ---------------------------------------------------------------- messages

constexpr std::size_t kMessageBytes = 512;
thread_local char tMessage[kMessageBytes];
thread_local char tFlagNames[kMessageBytes];

// dst (kMessageBytes) = the concatenation of the parts, cut to kMessageBytes - 1 bytes.
void copyOut(char* dst, std::initializer_list<const char*> parts) {
  std::size_t at = 0;
  for (const char* p : parts) {
    const std::size_t n = std::min(std::strlen(p), kMessageBytes - 1 - at);
    std::memcpy(dst + at, p, n);
    at += n;
  }
  dst[at] = '\0';
}

gsb_status fail(gsb_status code, const char* fn, const char* what) {
  copyOut(tMessage, {fn, ": ", what});
  return code;
}

// A C++ message in the C header's spelling: the MeshView fields as gsb_mesh_view names them.
std::string inCSpelling(std::string m) {
  static const char* const kNames[][2] = {
      {"indexType none", "index_type GSB_INDEX_NONE"}, {"positionStride", "position_stride"}, {"normalStride", "normal_stride"},
      {"texcoordStride", "texcoord_stride"},           {"vertexCount", "vertex_count"},       {"indexCount", "index_count"},
  };
  for (const auto& n : kNames)
    for (std::size_t at = m.find(n[0]); at != std::string::npos; at = m.find(n[0], at + std::strlen(n[1])))
      m.replace(at, std::strlen(n[0]), n[1]);
  return m;
}

gsb_status statusOf(gsb::ErrorCode code) {
  switch (code) {
    case gsb::ErrorCode::kOk: return GSB_OK;
    case gsb::ErrorCode::kUsage: return GSB_ERROR_USAGE;
    case gsb::ErrorCode::kInvalidInput: return GSB_ERROR_INVALID_INPUT;
    case gsb::ErrorCode::kNonFinite: return GSB_ERROR_NON_FINITE;
    case gsb::ErrorCode::kIo: return GSB_ERROR_IO;
    case gsb::ErrorCode::kContextFailed: return GSB_ERROR_CONTEXT_FAILED;
    case gsb::ErrorCode::kShaderFailed: return GSB_ERROR_SHADER_FAILED;
    case gsb::ErrorCode::kGlError: return GSB_ERROR_GL;
    case gsb::ErrorCode::kInternal: return GSB_ERROR_INTERNAL;
  }
  return GSB_ERROR_INTERNAL;
}

// A C++ Status as the C API reports it: its code, and its message prefixed with the C
// function's name instead of the C++ one's (the text before the first ": ", where
// `named`), in the C header's spelling.
gsb_status report(const gsb::Status& s, const char* fn, bool named) {
  if (s.isOk()) {
    tMessage[0] = '\0';
    return GSB_OK;
  }
  const std::size_t colon = named ? s.message.find(": ") : std::string::npos;
  const std::string rest = inCSpelling(colon == std::string::npos ? s.message : s.message.substr(colon + 2));
  return fail(statusOf(s.code), fn, rest.c_str());
}

// Runs f (returning a gsb::Status) with no exception escaping.
template <class F>
gsb_status guarded(const char* fn, bool named, F&& f) noexcept {
  try {
    return report(f(), fn, named);
  } catch (const std::bad_alloc&) {
    return fail(GSB_ERROR_OUT_OF_MEMORY, fn, "out of memory");
  } catch (const std::exception& e) {
    char what[kMessageBytes];
    std::snprintf(what, sizeof what, "internal error: %s", e.what());
    return fail(GSB_ERROR_INTERNAL, fn, what);
  } catch (...) {
    return fail(GSB_ERROR_INTERNAL, fn, "internal error: unknown exception");
  }
}

// ---------------------------------------------------------------- the C arguments

// The view of a gsb_mesh_view, or GSB_ERROR_INVALID_INPUT for a null pointer or an
// index_type outside gsb_index_type.
gsb_status viewOf(const char* fn, const gsb_mesh_view* m, gsb::MeshView& v) {
  if (m == nullptr) return fail(GSB_ERROR_INVALID_INPUT, fn, "mesh is null");
  if (m->index_type != GSB_INDEX_NONE && m->index_type != GSB_INDEX_UINT16 && m->index_type != GSB_INDEX_UINT32) {
    char what[128];
    std::snprintf(what, sizeof what, "index_type %ld is not GSB_INDEX_NONE, GSB_INDEX_UINT16 or GSB_INDEX_UINT32", long(m->index_type));
    return fail(GSB_ERROR_INVALID_INPUT, fn, what);
  }
  v.positions = m->positions;
  v.positionStride = m->position_stride;
  v.normals = m->normals;
  v.normalStride = m->normal_stride;
  v.texcoords = m->texcoords;
  v.texcoordStride = m->texcoord_stride;
  v.vertexCount = m->vertex_count;
  v.indices = m->indices;
  v.indexType = gsb::IndexType(m->index_type);
  v.indexCount = m->index_count;
  return GSB_OK;
}

enum class Per { kCorner, kVertex };

// out_tangents and tangent_count, out_flags and flag_count (withFlags false: the function
// has no flags output). tangent_count is the corner count (per corner) or vertex_count.
gsb_status checkOutputs(const char* fn, const gsb::MeshView& v, Per per, const float* out, std::size_t count, const void* flags,
                        std::size_t flagCount) {
  const std::size_t want = per == Per::kCorner ? v.cornerCount() : v.vertexCount;
  char what[256];
  if (out == nullptr && count > 0) return fail(GSB_ERROR_INVALID_INPUT, fn, "out_tangents is null");
  if (count != want) {
    std::snprintf(what, sizeof what, "tangent_count is %zu, not %s %zu", count,
                  per == Per::kVertex                    ? "vertex_count"
                  : v.indexType == gsb::IndexType::kNone ? "the corner count vertex_count"
                                                         : "the corner count index_count",
                  want);
    return fail(GSB_ERROR_INVALID_INPUT, fn, what);
  }
  if (flags == nullptr && flagCount != 0) {
    std::snprintf(what, sizeof what, "flag_count is %zu with out_flags null (0 without flags)", flagCount);
    return fail(GSB_ERROR_INVALID_INPUT, fn, what);
  }
  if (flags != nullptr && flagCount != count) {
    std::snprintf(what, sizeof what, "flag_count is %zu, not tangent_count %zu", flagCount, count);
    return fail(GSB_ERROR_INVALID_INPUT, fn, what);
  }
  return GSB_OK;
}

std::span<glm::vec4> tangentsOf(float* out, std::size_t count) { return {reinterpret_cast<glm::vec4*>(out), out ? count : 0}; }
std::span<int> flagsOf(std::int32_t* flags, std::size_t count) { return {reinterpret_cast<int*>(flags), flags ? count : 0}; }

// The checks every generator shares, then `run(view)` (a gsb::Status) guarded.
template <class F>
gsb_status generate(const char* fn, const gsb_mesh_view* mesh, Per per, const float* out, std::size_t count, const void* flags,
                    std::size_t flagCount, F&& run) noexcept {
  gsb::MeshView v;
  if (gsb_status s = viewOf(fn, mesh, v); s != GSB_OK) return s;
  if (gsb_status s = checkOutputs(fn, v, per, out, count, flags, flagCount); s != GSB_OK) return s;
  return guarded(fn, true, [&] { return run(v); });
}

template <class T>
gsb::Status statusOfResult(const gsb::Result<T>& r) {
  return r.isOk() ? gsb::Status::ok() : r.status();
}

}  // namespace

extern "C" {

const char* gsb_last_error_message(void) { return tMessage; }

const char* gsb_status_name(gsb_status status) {
  if (status == GSB_ERROR_OUT_OF_MEMORY) return "out-of-memory";
  if (int(status) < GSB_OK || int(status) > GSB_ERROR_INTERNAL) return "unknown";
  return gsb::errorCodeName(gsb::ErrorCode(status));
}

const char* gsb_frame_flag_names(std::int32_t flags) {
  try {
    copyOut(tFlagNames, {gsb::frameFlagNames(flags).c_str()});
  } catch (...) {
    copyOut(tFlagNames, {"?"});
  }
  return tFlagNames;
}

gsb_status gsb_check_mesh_view(const gsb_mesh_view* mesh) {
  const char* fn = "gsb_check_mesh_view";
  gsb::MeshView v;
  if (gsb_status s = viewOf(fn, mesh, v); s != GSB_OK) return s;
  return guarded(fn, false, [&] { return gsb::checkMeshView(v); });
}

gsb_status gsb_fast_corner_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, int32_t* out_flags,
                                    size_t flag_count, unsigned threads) {
  return generate("gsb_fast_corner_tangents", mesh, Per::kCorner, out_tangents, tangent_count, out_flags, flag_count,
                  [&](const gsb::MeshView& v) {
                    const std::span<glm::vec4> out = tangentsOf(out_tangents, tangent_count);
                    const std::span<int> flags = flagsOf(out_flags, flag_count);
                    if (threads == 1) return statusOfResult(gsb::fastCornerTangents(v, out, flags));
                    return statusOfResult(gsb::fastCornerTangentsParallel(v, out, flags, threads));
                  });
}

gsb_status gsb_fast_vertex_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count) {
  return generate("gsb_fast_vertex_tangents", mesh, Per::kVertex, out_tangents, tangent_count, nullptr, 0, [&](const gsb::MeshView& v) {
    return statusOfResult(gsb::fastVertexTangents(v, tangentsOf(out_tangents, tangent_count)));
  });
}

gsb_status gsb_corner_tangents(const gsb_mesh_view* mesh, gsb_formulation formulation, float* out_tangents, size_t tangent_count,
                               int32_t* out_flags, size_t flag_count) {
  const char* fn = "gsb_corner_tangents";
  if (mesh != nullptr && formulation != GSB_FORMULATION_ROBUST && formulation != GSB_FORMULATION_NAIVE) {
    char what[128];
    std::snprintf(what, sizeof what, "formulation %d is not GSB_FORMULATION_ROBUST or GSB_FORMULATION_NAIVE", int(formulation));
    return fail(GSB_ERROR_INVALID_INPUT, fn, what);
  }
  return generate(fn, mesh, Per::kCorner, out_tangents, tangent_count, out_flags, flag_count, [&](const gsb::MeshView& v) {
    return gsb::cornerTangents(v, tangentsOf(out_tangents, tangent_count), gsb::Formulation(formulation), flagsOf(out_flags, flag_count));
  });
}

gsb_status gsb_vertex_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, int32_t* out_flags,
                               size_t flag_count) {
  return generate("gsb_vertex_tangents", mesh, Per::kVertex, out_tangents, tangent_count, out_flags, flag_count,
                  [&](const gsb::MeshView& v) {
                    return gsb::smoothVertexTangents(v, tangentsOf(out_tangents, tangent_count), flagsOf(out_flags, flag_count));
                  });
}

gsb_status gsb_corner_up_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, int32_t* out_flags,
                                  size_t flag_count) {
  return generate("gsb_corner_up_tangents", mesh, Per::kCorner, out_tangents, tangent_count, out_flags, flag_count,
                  [&](const gsb::MeshView& v) {
                    return gsb::cornerUpTangents(v, tangentsOf(out_tangents, tangent_count), flagsOf(out_flags, flag_count));
                  });
}

gsb_status gsb_mikk_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, uint8_t* out_flags, size_t flag_count,
                             unsigned threads) {
  return generate("gsb_mikk_tangents", mesh, Per::kCorner, out_tangents, tangent_count, out_flags, flag_count, [&](const gsb::MeshView& v) {
    gsb::MikkWorkspace work;
    return statusOfResult(
        gsb::mikkTangents(v, tangentsOf(out_tangents, tangent_count), work, {out_flags, out_flags ? flag_count : 0}, {}, {}, threads));
  });
}

}  // extern "C"
