// gsbump bake: the normal map of a high-poly mesh in a low-poly mesh's texture layout, for
// one runtime method's frame (`gsbump bake`; docs/bake.md).
//
// For every texel a low triangle owns (core/normal_bake.h: centres, top-left rule, first
// triangle wins, later ones counted as overlaps): the low point p and unit normal n at the
// centre (barycentric mix of the corners, n renormalised), one ray each way along n within
// maxDistance (bake/ray_caster.h: nearer hit wins, outside on a tie), the high mesh's
// interpolated normal there, and the texel's value m = normalize(A^-1 n_high), A the
// method's interpolated frame (core/normal_bake.h). A ray that hits nothing stores the low
// surface's own normal in that frame (m = normalize(A^-1 n): the map adds nothing there) and
// is counted, never passed off as a hit. Then `dilate` passes fill the texels beside covered
// ones (dilateNormals), so bilinear and mipmapped sampling across UV seams reads values
// of the surface, not of the background; what is left is flat (0, 0, 1), counted too.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <gsbump/core/normal_bake.h>
#include "bake/ray_caster.h"

namespace gsb {

// Known bugs, for the check to catch (gsbump bake --fault).
enum class BakeFault : std::uint8_t {
  kNone,
  kFlipHandedness,  // every B row negated: the map of the other handedness (green flipped)
  kRenormalized,    // A's columns made unit per texel (a per-pixel normalisation the vertex-stage runtime does not do)
};

struct BakeOptions {
  int width = 1024, height = 1024;
  double maxDistance = 0;  // > 0
  int dilate = 16;         // passes
  int maxCode = 255;       // 255: 8 bits per channel, 65535: 16
  int threads = 0;         // 0: std::thread::hardware_concurrency()
  BakeFault fault = BakeFault::kNone;
  std::function<void(double done)> progress;  // called from one thread, done in (0, 1]
};

enum TexelState : std::uint8_t { kTexelEmpty, kTexelHit, kTexelMiss, kTexelSingular, kTexelDilated };

struct BakeStats {
  std::size_t triangles = 0;
  std::size_t trianglesWithoutUvArea = 0;  // cover no texel centre (zero UV area)
  std::size_t trianglesTooWide = 0;        // UV bounds over kMaxTiles repeats: left out
  std::size_t texelsOwned = 0;             // covered by a low triangle
  std::size_t texelsOverlapped = 0;        // of those, covered again by a later triangle
  std::size_t hits = 0, hitsOutside = 0, hitsInside = 0;
  std::size_t misses = 0;    // no high surface within maxDistance either way
  std::size_t singular = 0;  // the method's frame is singular there: stored flat
  std::size_t dilated = 0;   // filled by dilation
  std::size_t empty = 0;     // left flat after dilation
  std::size_t rays = 0;
  double seconds = 0;  // the texel pass (rays and encoding), wall clock
  double maxHitDistance = 0;
  int threads = 0;
};

struct BakedMap {
  int width = 0, height = 0, maxCode = 255;
  std::vector<glm::u16vec3> codes;    // bottom row first
  std::vector<std::uint8_t> state;    // TexelState
  std::vector<std::int32_t> owner;    // the owning triangle, -1 for none
  std::vector<glm::vec3> bary;        // the owner's barycentrics at the centre
  std::vector<glm::vec3> highNormal;  // kTexelHit: the high normal the texel encodes
  BakeStats stats;
};

inline constexpr int kMaxTiles = 4;

BakedMap bakeNormalMap(const std::vector<BakeTriangle>& low, const RayCaster& caster, const BakeOptions& options);

// The texture-space round trip: for every hit texel, the stored code decoded as the shader
// decodes it (`codes`, read back from the written file, maxCode of the file), mapped by the
// runtime's frame A (`low`, the method's unfaulted triangles) and compared with the high
// normal the texel was baked from, against roundTripAngleBound(frameCondition(A)).
struct RoundTrip {
  std::size_t texels = 0;                                    // hit texels
  std::size_t overBudget = 0;                                // angle over the texel's bound
  std::size_t unbounded = 0;                                 // bound pi (frame too ill-conditioned): not checked
  double maxDeg = 0, maxBudgetDeg = 0, worstOverBudget = 0;  // worst angle / its bound
  int worstX = -1, worstY = -1;
  bool pass() const { return overBudget == 0 && texels > 0; }
};
RoundTrip checkRoundTrip(const std::vector<BakeTriangle>& low, const BakedMap& map, const std::vector<glm::u16vec3>& codes, int maxCode);

}  // namespace gsb
