// gsbump core: fast float32 CPU tangent generation (Lengyel), with the robust decisions.
//
// Two generators, each the float32, vectorised counterpart of one reference in
// core/tangent_frame.h (double precision, scalar):
//
//   fastCornerTangents   <->  cornerTangents(mesh, Formulation::kRobust)   (the `cpu` path)
//   fastVertexTangents   <->  smoothVertexTangents(mesh)                    (`cpu-smooth`)
//
// Method: Lengyel, "Computing Tangent Space Basis Vectors for an Arbitrary Mesh" (2001;
// Mathematics for 3D Game Programming and Computer Graphics, sec. 7.8). Per triangle,
// in edge differences e1 = P1-P0, e2 = P2-P0, (s1,t1) = uv1-uv0, (s2,t2) = uv2-uv0,
// det = s1*t2 - s2*t1:
//   dP/ds = (t2*e1 - t1*e2) / det,   dP/dt = (s1*e2 - s2*e1) / det
// then per vertex Gram-Schmidt T = normalize(dP/ds - N*dot(N, dP/ds)) and the
// handedness w = sign(dot(N, cross(dP/ds, dP/dt))) (= Lengyel's
// sign(dot(cross(N, dP/ds), dP/dt)), scalar triple product).
//
// Conventions (the same as the references): tangent xyz is unit, w = +1 or -1, and the
// shader rebuilds B = w * cross(N, T); a triple product of exactly 0 gives w = +1.
// Per-corner output is 3 vec4 per triangle in index order (corner c of triangle i at
// 3*i + c); per-vertex output is one vec4 per vertex. Both also take FrameFlag bits
// (per-corner only) exactly as cornerTangents reports them.
//
// Preconditions: mesh.indices.size() is a multiple of 3, every index < vertexCount(),
// normals/texcoords have vertexCount() entries, out.size() is 3*triangleCount()
// (per-corner) or vertexCount() (per-vertex), flags is empty or out.size(). The mesh
// need not be valid otherwise: degenerate, NaN, Inf, huge or tiny input all take the
// reference's own code (below) and get exactly its result.
//
// What the fast path assumes, and when it falls back. The vectorised float32 loop
// handles the well-conditioned common case and, per triangle (per-corner) or per
// vertex (per-vertex), evaluates conservative certificates, with margins derived from
// float32 rounding (docs/cpu-tangents.md), that the reference takes no other decision:
//   per-corner, for a triangle to stay on the fast path (else: the whole triangle is
//   redone by robustTriangle<double> / robustTangent<double>, bit-identical to
//   cornerTangents, flags included):
//     - scale: |e1|^2, |e2|^2, |uv1-uv0|^2, |uv2-uv0|^2 in [2^-40, 2^40]; |sdir|^2,
//       |tdir|^2 and |s1 t2| + |s2 t1| at least 2^-100 (no overflow, no denormals);
//     - area: |e1 x e2| > 2*kDegenerateEps*|e1||e2| (the robust test is 1x);
//     - UV:   |det| > 2*kDegenerateEps*(|s1 t2| + |s2 t1|);
//     - cancellation in dP/ds, dP/dt: alpha = (|t2||e1|_1 + |t1||e2|_1)/|sdir| <= 2^8
//       (likewise for tdir), which bounds the float32 direction error of both;
//     - each corner: |N|^2 in [2^-16, 2^16]; sin(N, dP/ds) > 2^-9 (robust collapse
//       test: 2^-10); |dot(N, cross(dP/ds, dP/dt))| > 2^-10 |N||dP/ds||dP/dt| (so w's
//       sign is certain);
//     - everything finite (a NaN or Inf anywhere fails a test).
//   Where all hold, the robust formulation provably takes no fallback (flags 0) and
//   its tangent is normalize(dP/ds - N (N.dP/ds)), which the fast loop computes in
//   float32. It agrees with cornerTangents' float output within
//     |T_fast - T_cpu| <= u * ((3*alpha + 10) / sin(N, dP/ds) + 7),  u = 2^-24,
//   (fastCornerTangentBound), and w is identical.
//   per-vertex: the triangle sums are accumulated in float32 with a running error
//   bound (sum of each term's float32 error, from its alpha and det condition, plus
//   the summation error from the vertex's valence); a triangle whose squared edge or
//   texcoord-delta lengths leave [2^-40, 2^40], whose |s1 t2| + |s2 t1| or squared
//   numerators fall below 2^-100, or whose |det| <= 2 kDegenerateEps (|s1 t2| + |s2 t1|)
//   (the reference leaves UV-degenerate triangles out), poisons its vertices (NaN
//   bound); a vertex stays on
//   the fast path when that bound is below 2^-14 of |sum dP/ds| and of |sum dP/dt|,
//   sin(N, sum dP/ds) >
//   2^-6, the handedness triple product is above 2^-10 of its scale, |N|^2 is in
//   [2^-16, 2^16] and everything is finite. Such a vertex takes no fallback in the
//   reference (the 1-norm of its sum is at least 7 * 2^-10 of its terms' 1-norms, far above
//   the 2^-18 cancellation test, and 2^-6 > 2^-10). Otherwise the vertex is recomputed by
//   the reference's own double code (smoothVertexTangentsOf: same summation order and
//   fallback chain, bit-identical to smoothVertexTangents). Agreement bound:
//   fastVertexTangentBounds.
//
// Arithmetic: float32 only, no libm calls (sqrt is the IEEE instruction, the file is
// built with -fno-math-errno, never -ffast-math), reciprocal square roots as 1/sqrt(x)
// in plain float, no FMA contraction (the file is built with -ffp-contract=off). The
// same kernel is compiled three times, for AVX-512 and AVX2 (selected at run time by
// what the CPU has) and for the
// x86-64 baseline (or any other target): all produce bit-identical results (tested).
// Single-threaded (fastCornerTangentsParallel: several threads, identical results); the
// only global state is the CPU-feature check, made once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/mesh.h>
#include <gsbump/core/mesh_view.h>
#include <gsbump/core/status.h>

namespace gsb {

// Which compilation of the (one) kernel runs. All produce bit-identical results (tested).
enum class FastIsa {
  kAuto,      // the best the CPU supports
  kPortable,  // the baseline compilation (x86-64: SSE2)
  kAvx2,      // 8-lane kernels and transposes (or the best below it the CPU has)
  kAvx512,    // 16-lane kernels, AVX2 transposes (F, VL, DQ, BW; or the best below it)
};

// The compilation `isa` resolves to on this CPU: "avx512", "avx2" or "portable".
const char* fastTangentIsa(FastIsa isa = FastIsa::kAuto);

struct FastTangentStats {
  std::size_t fastCount = 0;      // triangles (per-corner) or vertices (per-vertex) on the fast path
  std::size_t fallbackCount = 0;  // redone by the reference's scalar double code
};

// Per-corner robust Lengyel tangents into `out` (3 * triangleCount()), FrameFlag bits
// into `flags` unless empty. Same results as cornerTangents(mesh, kRobust, nullptr,
// &flags): identical flags and w, xyz within fastCornerTangentBound.
FastTangentStats fastCornerTangents(const Mesh& mesh, std::span<glm::vec4> out, std::span<int> flags = {}, FastIsa isa = FastIsa::kAuto);
std::vector<glm::vec4> fastCornerTangents(const Mesh& mesh, std::vector<int>* flags = nullptr, FastIsa isa = FastIsa::kAuto);
// The same on `threads` std::threads (0: std::thread::hardware_concurrency()), each
// taking a contiguous range of whole 128-triangle blocks (at least 64 blocks each, so
// small meshes use fewer threads). Determinism: every triangle's corners are computed by
// the same code from that triangle's own input whichever thread takes it, so out, flags
// and the counts are bit-identical to fastCornerTangents for any thread count (tested).
FastTangentStats fastCornerTangentsParallel(const Mesh& mesh, std::span<glm::vec4> out, std::span<int> flags, unsigned threads,
                                            FastIsa isa = FastIsa::kAuto);

// Scratch memory of fastVertexTangents (per vertex: 8 floats of sums and error bounds,
// one valence count); keep one to reuse between calls and avoid reallocating. Each call
// leaves acc and count all zero and sets `zero`, so that the next call need not clear
// them; a workspace whose arrays were changed in between must have `zero` reset.
struct FastVertexWorkspace {
  std::vector<float> acc;
  std::vector<std::uint32_t> count;
  bool zero = false;  // acc and count hold only zeros
  std::size_t bytes() const { return acc.capacity() * sizeof(float) + count.capacity() * sizeof(std::uint32_t); }
};

// Per-vertex (smooth) Lengyel tangents into `out` (vertexCount()). Same results as
// smoothVertexTangents(mesh): identical w (and NaN where it gives NaN, which for finite
// input it never does), xyz within fastVertexTangentBounds.
FastTangentStats fastVertexTangents(const Mesh& mesh, std::span<glm::vec4> out, FastVertexWorkspace& work, FastIsa isa = FastIsa::kAuto);
std::vector<glm::vec4> fastVertexTangents(const Mesh& mesh, FastIsa isa = FastIsa::kAuto);

// ---------------------------------------------------------------- on the caller's arrays
//
// The same generators reading a MeshView (core/mesh_view.h: the caller's own vertex and
// index arrays, any byte stride, 16- or 32-bit indices or none) and writing into the
// caller's buffers. The Mesh overloads above are these on viewOf(mesh): one
// implementation, so a view of the same floats gives the same bits (tangents, flags and
// counts), whatever its strides and index type.
//
// Arguments (each checked at entry, before anything is written; every violation is
// kInvalidInput with a message that starts with the function's name):
//   view     checkMeshView's preconditions: positions, normals and texcoords non-null
//            (when vertexCount > 0), each stride 0 or at least its element's size, the
//            corner count a multiple of 3, every index below vertexCount. Message:
//            "fastCornerTangents: mesh view: ..." with checkMeshView's own text;
//   out      per corner exactly 3 * view.triangleCount() entries ("... out has N
//            tangents, not 3 * triangleCount = M"); per vertex exactly view.vertexCount
//            ("... not vertexCount = M"). Any alignment: the streaming stores for large
//            outputs are used only where out is 16-byte aligned;
//   flags    (per corner) empty, or as many entries as out ("... flags has N entries,
//            not 0 or M (one per tangent)"): FrameFlag bits per corner;
//   threads  (Parallel) 0: std::thread::hardware_concurrency(); 1: the calling thread
//            only; more: at most that many, each a contiguous range of at least 64
//            blocks of 128 triangles (so a mesh of 16,256 triangles or fewer runs on the
//            calling thread alone). Results are bit-identical for every count. Where the
//            system gives no more threads, the calling thread computes the ranges left;
//   work     (per vertex) scratch reused between calls (FastVertexWorkspace above);
//   isa      which compilation of the kernel runs (bit-identical results).
// The index check reads every index once (about 3 per triangle), before the generator
// reads them again. The view's arrays are only read; the outputs must not overlap them.
// Threads: apart from the Parallel entry point everything runs on the calling thread; no
// shared state (calls on different outputs and workspaces may run at once). Memory: the
// fixed staging (fastCornerStagingBytes, on the stack); per vertex the workspace and a
// list of the vertices that fall back (std::bad_alloc propagates).
[[nodiscard]] Result<FastTangentStats> fastCornerTangents(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags = {},
                                                          FastIsa isa = FastIsa::kAuto);
[[nodiscard]] Result<FastTangentStats> fastCornerTangentsParallel(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags,
                                                                  unsigned threads, FastIsa isa = FastIsa::kAuto);
[[nodiscard]] Result<FastTangentStats> fastVertexTangents(const MeshView& view, std::span<glm::vec4> out, FastVertexWorkspace& work,
                                                          FastIsa isa = FastIsa::kAuto);
// The same with a workspace of its own (allocated for the call: 36 bytes per vertex).
[[nodiscard]] Result<FastTangentStats> fastVertexTangents(const MeshView& view, std::span<glm::vec4> out, FastIsa isa = FastIsa::kAuto);

// Bytes of fixed-size structure-of-arrays staging (on the stack, independent of the
// mesh) each generator uses beyond its output; per-vertex adds its workspace. Not
// counted: the 1.5 KB (3 * 128 32-bit indices) on the stack into which a block's indices
// are converted where a view's are 16-bit, absent or not 4-byte aligned.
std::size_t fastCornerStagingBytes();
std::size_t fastVertexStagingBytes();

// The derived agreement budget, evaluated in double from the mesh (docs/cpu-tangents.md):
// an upper bound on |xyz_fast - xyz_reference| (vector difference) for a corner or a
// vertex that takes the fast path. Corner: u * ((3*alpha + 10) / sinGs + 7).
double fastCornerTangentBound(const Mesh& mesh, std::size_t tri, int corner);
// Vertex v: u * ((delta_1/u + 10) / sinGs + 7), delta_1 the relative error bound of the
// float32 sum of dP/ds at v (each term's alpha and det condition, plus valence).
std::vector<double> fastVertexTangentBounds(const Mesh& mesh);

}  // namespace gsb
