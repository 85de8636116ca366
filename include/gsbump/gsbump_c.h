/* gsbump's C API: the tangent generators of gsbump::core on the caller's own vertex and
 * index arrays, for C programs and for other languages' foreign-function interfaces.
 * C11 (and C++) compatible, no C++ in it; the implementation is src/core/gsbump_c.cpp,
 * compiled into gsbump_core.
 *
 *   find_package(gsbump CONFIG REQUIRED)
 *   target_link_libraries(app PRIVATE gsbump::core)
 *   #include <gsbump/gsbump_c.h>
 *
 * gsbump_core is a static C++ library: a C program links it with the C++ runtime
 * (libstdc++ and libm with GCC). CMake does that when the consumer project enables CXX
 * as well as C (project(app LANGUAGES C CXX)): the imported target says that it needs
 * the C++ linker. docs/library.md, "Using gsbump from C", has an example.
 *
 * Each generator is the C++ function named in its comment (the headers in
 * include/gsbump/core/ are the manual of each method), on a gsb_mesh_view: the same code,
 * so the same bits as the C++ function on a gsb::Mesh holding the same floats.
 *
 * Layout of a mesh (gsb_mesh_view, the C mirror of gsb::MeshView, core/mesh_view.h):
 *   - positions and normals: 3 floats per vertex, texcoords: 2 floats per vertex; vertex v
 *     of an array starts at its pointer + v * stride bytes; a stride of 0 means tightly
 *     packed (12 bytes for positions and normals, 8 for texcoords). Interleaved buffers:
 *     the three pointers into one buffer, one stride (e.g. 32 bytes for P, N, uv);
 *   - indices: index_count unsigned 16- or 32-bit values (index_type), 3 per triangle,
 *     tightly packed; or none (GSB_INDEX_NONE, indices NULL, index_count 0): the vertices
 *     are a triangle list, corner c is vertex c;
 *   - nothing needs to be aligned (every element is read with memcpy); the arrays are only
 *     read, during the call, and must not overlap the outputs.
 *
 * Output: out_tangents receives 4 floats per tangent (x, y, z, w): xyz unit, w = +1 or -1,
 * the bitangent is w * cross(N, T). Per-corner generators write one tangent per corner in
 * index order (corner c of triangle i at 4 * (3 * i + c)), per-vertex ones one per
 * vertex. out_flags, where a generator has it, is optional: NULL with flag_count 0, or
 * one int32_t per tangent: the FrameFlag bits of the fallbacks the frame took, 0 where
 * it took none (the bits are defined in shaders/shared.defs, generated into the C++
 * header gsbump/core/shared_defs.h; gsb_frame_flag_names spells them out). Sizes are
 * counts of tangents (not floats) and must be exact.
 *
 * Preconditions, checked at entry before anything is written, in this order; the first
 * that fails is returned with its message (gsb_last_error_message):
 *   mesh non-NULL                                 GSB_ERROR_INVALID_INPUT "mesh is null"
 *   formulation one of gsb_formulation            GSB_ERROR_INVALID_INPUT "formulation ..."
 *   index_type one of gsb_index_type              GSB_ERROR_INVALID_INPUT "index_type ..."
 *   out_tangents non-NULL unless tangent_count 0  GSB_ERROR_INVALID_INPUT "out_tangents is null"
 *   tangent_count = the corner count (index_count, or vertex_count without indices) per
 *     corner, vertex_count per vertex             GSB_ERROR_INVALID_INPUT "tangent_count is ..."
 *   out_flags NULL and flag_count 0, or non-NULL and flag_count = tangent_count
 *                                                 GSB_ERROR_INVALID_INPUT "flag_count is ..."
 *   the mesh view (gsb_check_mesh_view):          GSB_ERROR_INVALID_INPUT "mesh view: ..."
 *     positions, normals, texcoords non-NULL (unless vertex_count is 0); each stride 0 or
 *     at least its element's size (12, 12, 8 bytes); vertex_count below 2^32; indices
 *     non-NULL when index_count > 0, NULL with index_count 0 for GSB_INDEX_NONE; the
 *     corner count a multiple of 3; every index below vertex_count; no address overflow.
 * Every message starts with the function's name, e.g.
 *   "gsb_fast_corner_tangents: mesh view: index 7 is 40, not below vertex_count 12".
 * The index check reads every index once before the generator reads them again.
 *
 * Errors: functions return a gsb_status; GSB_OK is 0. No C++ exception leaves this API:
 * memory exhaustion is GSB_ERROR_OUT_OF_MEMORY, any other failure inside gsbump
 * GSB_ERROR_INTERNAL, each with its message. gsb_last_error_message() gives the message of
 * the calling thread's last gsb_ call: "" after GSB_OK. It is thread-local storage owned by
 * gsbump (at most 511 bytes, longer messages are cut), valid until the thread's next gsb_
 * call; copy it to keep it.
 *
 * Threads: every function may be called from any thread, at once on different outputs
 * (no shared state besides the CPU-feature check, made once). All run on the calling
 * thread except gsb_fast_corner_tangents with threads != 1.
 */
#ifndef GSBUMP_GSBUMP_C_H
#define GSBUMP_GSBUMP_C_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* gsb::ErrorCode's values, plus GSB_ERROR_OUT_OF_MEMORY (the C API's own). */
typedef enum gsb_status {
  GSB_OK = 0,
  GSB_ERROR_USAGE = 1,          /* not returned by the functions below */
  GSB_ERROR_INVALID_INPUT = 2,  /* an argument or the mesh view fails a precondition */
  GSB_ERROR_NON_FINITE = 3,     /* not returned by the functions below */
  GSB_ERROR_IO = 4,             /* not returned by the functions below */
  GSB_ERROR_CONTEXT_FAILED = 5, /* not returned by the functions below */
  GSB_ERROR_SHADER_FAILED = 6,  /* not returned by the functions below */
  GSB_ERROR_GL = 7,             /* not returned by the functions below */
  GSB_ERROR_INTERNAL = 8,       /* a broken invariant or an unexpected failure inside gsbump */
  GSB_ERROR_OUT_OF_MEMORY = 9,  /* an allocation failed (std::bad_alloc) */
  GSB_STATUS_MAX_ENUM = 0x7FFFFFFF
} gsb_status;

/* gsb::IndexType. */
typedef enum gsb_index_type {
  GSB_INDEX_NONE = 0,
  GSB_INDEX_UINT16 = 1,
  GSB_INDEX_UINT32 = 2,
  GSB_INDEX_MAX_ENUM = 0x7FFFFFFF
} gsb_index_type;

/* gsb::Formulation of the Lengyel frame (core/tangent_frame.h). */
typedef enum gsb_formulation {
  GSB_FORMULATION_ROBUST = 0, /* the default: scale-relative tests, flagged fallbacks */
  GSB_FORMULATION_NAIVE = 1,  /* Lengyel as published: NaN or Inf where det = 0; flags all 0 */
  /* Not a value: makes the enumeration a 32-bit int in C and C++ alike, so that any int a
   * caller passes is a value of the type, and an unknown one is refused by name. */
  GSB_FORMULATION_MAX_ENUM = 0x7FFFFFFF
} gsb_formulation;

/* gsb::MeshView, field by field (see the layout above). Zero-initialise it, then set the
 * arrays: gsb_mesh_view view = {0}; */
typedef struct gsb_mesh_view {
  const void* positions;
  size_t position_stride; /* bytes; 0: 12 */
  const void* normals;
  size_t normal_stride; /* bytes; 0: 12 */
  const void* texcoords;
  size_t texcoord_stride; /* bytes; 0: 8 */
  size_t vertex_count;
  const void* indices; /* index_count values of index_type, or NULL with GSB_INDEX_NONE */
  int32_t index_type;  /* a gsb_index_type */
  size_t index_count;
} gsb_mesh_view;

/* The message of the calling thread's last gsb_ call ("" after GSB_OK); never NULL. */
const char* gsb_last_error_message(void);

/* "ok", "invalid-input", "internal", "out-of-memory", ... (gsb::errorCodeName); "unknown"
 * for a value outside gsb_status. Never NULL, static storage. */
const char* gsb_status_name(gsb_status status);

/* The FrameFlag bits of `flags` by name, joined by '+' ("uv-degenerate+basis-from-normal";
 * "none" for 0): gsb::frameFlagNames. Thread-local storage (not the error message's), valid
 * until the thread's next call of this function; at most 511 bytes. Never NULL. */
const char* gsb_frame_flag_names(int32_t flags);

/* The mesh view's preconditions alone (gsb::checkMeshView), as the generators check them. */
gsb_status gsb_check_mesh_view(const gsb_mesh_view* mesh);

/* Fast float32 robust Lengyel tangents per corner (gsb::fastCornerTangents,
 * fastCornerTangentsParallel; core/fast_tangents.h): the same flags and w as
 * gsb_corner_tangents(GSB_FORMULATION_ROBUST), xyz within fastCornerTangentBound of it.
 * tangent_count: the corner count. threads: 0 = std::thread::hardware_concurrency(),
 * 1 = the calling thread only, n = at most n threads (each at least 64 blocks of 128
 * triangles, so small meshes use fewer); the results are bit-identical for every value.
 * Memory: fixed staging on each thread's stack, no allocation for threads = 1. */
gsb_status gsb_fast_corner_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, int32_t* out_flags,
                                    size_t flag_count, unsigned threads);

/* Fast float32 smooth (per-vertex) Lengyel tangents (gsb::fastVertexTangents): the same w as
 * gsb_vertex_tangents, xyz within fastVertexTangentBounds of it. tangent_count: vertex_count.
 * No flags. Memory: 36 bytes per vertex of scratch, allocated for the call. */
gsb_status gsb_fast_vertex_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count);

/* Lengyel tangents per corner in double, rounded once to float (gsb::cornerTangents; the
 * reference of the `cpu` path). tangent_count: the corner count. Memory: none. */
gsb_status gsb_corner_tangents(const gsb_mesh_view* mesh, gsb_formulation formulation, float* out_tangents, size_t tangent_count,
                               int32_t* out_flags, size_t flag_count);

/* Smooth (per-vertex) Lengyel tangents in double (gsb::smoothVertexTangents; `cpu-smooth`).
 * tangent_count: vertex_count. Memory: about 64 bytes per vertex, allocated for the call. */
gsb_status gsb_vertex_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, int32_t* out_flags, size_t flag_count);

/* The 'tangent = up' frame per corner in double (gsb::cornerUpTangents, core/up_frame.h;
 * `cpu-up`): T is +Y made orthogonal to N (+X where N is within 2^-10 rad of +-Y, flagged
 * up-parallel), w from the texcoords. tangent_count: the corner count. Memory: none. */
gsb_status gsb_corner_up_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, int32_t* out_flags,
                                  size_t flag_count);

/* MikkTSpace tangents per corner, as the reference implementation computes them
 * (gsb::mikkTangents, core/mikktspace.h; the `mikktspace` method): vertices welded by their
 * position, normal and texcoord, angle-weighted per orientation group. out_flags: per corner
 * 0, 1 (a degenerate triangle's corner took a neighbour's frame) or 2 (no direction: the
 * default tangent), or null. tangent_count: the corner count. threads: 0 =
 * std::thread::hardware_concurrency(), 1 = the calling thread only; the results are
 * bit-identical for every value. Memory: about 115 bytes per triangle of scratch, allocated
 * for the call. */
gsb_status gsb_mikk_tangents(const gsb_mesh_view* mesh, float* out_tangents, size_t tangent_count, uint8_t* out_flags, size_t flag_count,
                             unsigned threads);

#ifdef __cplusplus
}
#endif

#endif /* GSBUMP_GSBUMP_C_H */
