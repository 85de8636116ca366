// gsbump core: MikkTSpace tangents (M. Mikkelsen, "Simulation of wrinkled surfaces
// revisited", 2008), the frames tangent-space normal maps are baked against, computed the
// way the reference implementation (mikktspace.c, documented in mikktspace.h) does, from
// the thesis and that documented behaviour. Per triangle corner, float32, on one thread
// or several (`threads` below; the output is the same bit for bit).
//
// The algorithm, step by step (each step is the reference's):
//  1. Weld: corners with identical position, normal and texcoord (float ==, so -0 == +0
//     and a NaN never welds) are one vertex. Corners sharing a mesh index are identical,
//     so the welding hashes the mesh's vertices, not its corners.
//  2. Per triangle (P0..P2, uv0..uv2, e1 = P1-P0, e2 = P2-P0, (s1,t1) = uv1-uv0,
//     (s2,t2) = uv2-uv0): area = s1*t2 - t1*s2 (twice the signed UV area),
//     Os = t2*e1 - t1*e2, Ot = s1*e2 - s2*e1 (area * dP/ds, area * dP/dt). The triangle is
//     orientation-preserving when area > 0. When |area| > FLT_MIN, Os and Ot are made unit
//     and turned to point along dP/ds and dP/dt (multiplied by sign(area)/|O|), with
//     magnitudes |Os|/|area|, |Ot|/|area|; a triangle is "group with any" (UV-degenerate)
//     unless |area| > FLT_MIN and both magnitudes are > FLT_MIN. A triangle two of whose
//     corners have equal positions (float ==) is degenerate (step 6), whatever their
//     normals and texcoords; three distinct collinear positions are not.
//  3. Neighbours: two non-degenerate triangles are neighbours across an edge they traverse
//     in opposite directions (consistent winding); where more than two share an edge, the
//     edge of the lowest-numbered triangle pairs with the next unpaired opposite one in
//     triangle order.
//  4. Groups, in the order of the corners of non-degenerate, non-UV-degenerate triangles:
//     an unassigned corner starts a group at its vertex with its triangle's orientation
//     and the group grows depth first through the neighbours across the two edges at that
//     vertex (first the edge leaving it, then the one arriving), taking only triangles of
//     the same orientation. A UV-degenerate triangle joins any group that reaches it; the
//     first group to reach it anywhere sets its orientation. Mirror seams (orientation
//     changes) therefore split a vertex into two frames.
//  5. Per group, for the corners of its triangles: Os and Ot of every non-UV-degenerate
//     member, projected onto the plane of the vertex normal and made unit, are summed
//     weighted by the corner angle (acos of the dot product of the projected edges at the
//     vertex, each made unit first; 0 where float32 makes them parallel), with
//     their magnitudes; the sums are made unit. A corner's members are all of its group
//     except triangles (neither UV-degenerate) whose projected Os or Ot is exactly
//     antiparallel to its own in float32 (dot <= -1: the reference's 180-degree angular
//     threshold); all members of every corner when no two can be that close to
//     antiparallel (checked per group: every direction within 89 degrees of the first).
//  6. A degenerate triangle's corner takes the frame of the first corner (in triangle
//     order) of a non-degenerate triangle at the same welded vertex.
//  7. A corner left without a frame (its vertex has no non-degenerate triangle, or only
//     UV-degenerate ones no group reached) gets the default: tangent (1,0,0), sign -1 (the
//     reference's), flag kMikkDefault. A corner whose angle-weighted sum is zero (every
//     member's Os parallel to the normal) gets tangent (1,0,0) with its group's sign and
//     kMikkDefault (the reference leaves a zero vector there).
//
// Output: per corner (corner c of triangle f at 3*f + c) xyz = the unit tangent, w = +1
// for orientation-preserving groups, -1 otherwise; the bitangent is w * cross(N, T).
// Optional per corner: the unit bitangent direction and the two magnitudes.
//
// Sign convention. gsbump's texcoords are v-up (core/mesh.h, Blender's convention), so an
// unmirrored chart on a counter-clockwise triangle has area > 0 and w = +1, the same
// handedness Lengyel's w gives (core/tangent_frame.h). MikkTSpace run on raw glTF
// texcoords (v down) gives the opposite sign: w = -1 there; glTF files written by Blender
// (which runs it on v-up texcoords) have w = +1, as gsbump's export does.
//
// Normals are used as stored (the reference does not normalise them; gsbump's meshes
// carry unit normals). Differences from the reference are float32 rounding only, apart
// from the corner angle, which uses a polynomial arccos (Abramowitz-Stegun 4.4.46,
// |error| <= 2e-8 rad) instead of libm's.
//
// Preconditions: indices.size() a multiple of 3, every index < vertexCount(), normals and
// texcoords with vertexCount() entries; out.size() == indices.size(); flags empty or
// indices.size() (for a MeshView, those of core/mesh_view.h and the same sizes, checked
// at entry). Any values (degenerate, NaN, Inf) are accepted without a crash.
//
// Working memory (MikkWorkspace::bytes), for V vertices, W welded ids, G groups and T
// triangles (3T corners), besides the output: welding 4 V + 8 H (weld ids; the hash table
// of H = the power of two >= 2 V slots of 8 bytes); per corner 4 bytes each of welded id,
// neighbour and vertex-to-triangle entry, 16 of record (the unit projected dP/ds and the
// corner angle) and 1 of flags (87 T); per triangle 12 of dP/dt and 1 of flags (13 T);
// 8 W (list offsets and cursors); with extras 8 T more; on more than one thread 4 bytes
// of group member per corner and 4 of group start per group (12 T + 4 G) more. Measured
// (the benchmark's `staging`): the 1M-triangle torus (V = W = G = 501,501, H = 2^20) needs
// 114.4 MB on one thread, about 114 bytes per triangle (149.0 MB before the per-corner
// group ids and the per-group frames were dropped).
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

enum MikkCornerFlag : std::uint8_t {
  kMikkNone = 0,
  kMikkInherited = 1,  // a degenerate triangle's corner: the frame of a neighbour at its vertex
  kMikkDefault = 2,    // no direction: tangent (1,0,0) (step 7)
};

// Optional per-corner extras: the unit bitangent direction (dP/dt projected, summed and
// made unit; zero where none) and the angle-weighted mean magnitudes |dP/ds|, |dP/dt|.
struct MikkExtras {
  glm::vec3 bitangent{0.0f, 1.0f, 0.0f};
  float magS = 1.0f;
  float magT = 1.0f;
};

struct MikkStats {
  std::size_t weldedVertices = 0;       // distinct vertices after welding
  std::size_t groups = 0;               // frames built (vertex, orientation group) pairs
  std::size_t degenerateTriangles = 0;  // two corners at one position
  std::size_t defaultCorners = 0;       // kMikkDefault
  std::size_t pairwiseGroups = 0;       // groups that needed the per-corner member sets
};

// Per-thread scratch of step 5: a group's member directions and weights, where its
// corners need member sets of their own.
struct MikkScratch {
  std::vector<glm::vec3> s, t;
  std::vector<float> a;
};

// Scratch memory; keep one to reuse between calls.
struct MikkWorkspace {
  std::vector<std::uint64_t> table;  // welding hash: (hash << 32 | vertex) per slot
  std::vector<std::uint32_t> weld, cornerId, nb, vstart, vtri, gstart, members, stack;
  std::vector<std::uint8_t> tflags, cflags;
  std::vector<glm::vec4> rec;        // per corner: unit dP/ds projected on the normal, corner angle
  std::vector<glm::vec3> ot;         // per triangle: unit dP/dt (as step 2 leaves it)
  std::vector<glm::vec2> mags;       // per triangle |dP/ds|, |dP/dt| (only when extras are asked for)
  std::vector<MikkScratch> scratch;  // one per thread of step 5
  std::size_t bytes() const;
};

// MikkTSpace tangents into out (3 per triangle). `weld`, when given, receives the welded
// vertex id of every corner (ids dense from 0 in order of first appearance; a corner
// with a NaN attribute gets its own).
//
// `threads`: how many threads the parallel steps use (0: std::thread::hardware_concurrency(),
// 1: the calling thread only). The per-triangle pass (step 2 and the per-corner records)
// runs in ranges of whole 64-triangle blocks, at least 64 blocks per thread, and the
// per-group sums and frames (step 5) in ranges of groups, at least 12,288 corners per
// thread; welding, the vertex lists, the neighbours and the depth-first grouping stay
// serial. Every group's sums are the same additions in the same order whichever thread
// takes it, so the output and the stats are bit-identical for every thread count.
//
// The view entry point checks its preconditions first (checkMeshView; out with 3 entries
// per triangle; flags, extras and weld empty or as many; at most 2^32 - 1 corners) and
// returns kInvalidInput naming the first that fails, before writing anything. The Mesh
// overloads read the same arrays through viewOf(mesh) and check nothing (the
// preconditions above are the caller's).
[[nodiscard]] Result<MikkStats> mikkTangents(const MeshView& view, std::span<glm::vec4> out, MikkWorkspace& work,
                                             std::span<std::uint8_t> flags = {}, std::span<MikkExtras> extras = {},
                                             std::span<std::uint32_t> weld = {}, unsigned threads = 1);
MikkStats mikkTangents(const Mesh& mesh, std::span<glm::vec4> out, MikkWorkspace& work, std::span<std::uint8_t> flags = {},
                       std::span<MikkExtras> extras = {}, std::span<std::uint32_t> weld = {}, unsigned threads = 1);
std::vector<glm::vec4> mikkTangents(const Mesh& mesh, std::vector<std::uint8_t>* flags = nullptr, unsigned threads = 1);

// The reference's corner angle: arccos of a clamped cosine (polynomial, see above).
float mikkAcos(float x);

}  // namespace gsb
