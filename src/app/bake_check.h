// gsbump app: `gsbump bake --check`, the round trip of a baked map, two ways.
//
// 1. Texture space: the map read back from the written file; at every texel whose ray hit,
//    the stored code decoded as the shader decodes it and mapped by the runtime's frame A
//    must point along the high normal it was baked from, within the texel's bound
//    roundTripAngleBound(frameCondition(A), file's code range) (core/normal_bake.h):
//    exact arithmetic but for the map's quantisation. A texel whose bound is no bound is
//    "not checked", counted.
// 2. Image space, from three views (the scene camera and two more at 120 and 240 degrees of
//    yaw, the light turned with the camera), each scene with one plain material (base
//    colour 1, LOW's specular), LOW drawn with the map through every runtime method `render`
//    offers on it. Each image is compared (RGB rmse, over the pixels of LOW's bump-mapped
//    parts) with two pictures:
//      - HIGH drawn with its own normals (no map), over the pixels both cover: what a user
//        sees. It also holds what no map can remove: LOW's coarser silhouette and the
//        detail drawn at other pixels (parallax), which on the project's pairs moves every
//        method's error by more than their frames do.
//      - the ideal picture: LOW's own pixels (its visibility buffer) shaded in double
//        (verify/shading.h) with HIGH's normal found by the bake's ray rule at the pixel's
//        surface point: the picture a perfect map and frame would give, on LOW's geometry.
//    LOW without the map ("no map") is the baseline of both. Against the ideal picture the
//    method baked for must draw it best: no method with other frames may come out lower.
//    A method whose corner rows are, root mean square over every corner, within 2 sqrt(3)
//    code steps of the map from the baked-for one's (gs, cpu and compute are one frame;
//    cpu-smooth and mikktspace are 1 to 5 steps apart on smooth meshes) is not told apart
//    by the map: two encodings of one map can differ by that much. It is reported, not
//    compared.
// The verdict passes when both do.
#pragma once

#include <string>
#include <vector>

#include "app/args.h"
#include "bake/baker.h"
#include "bake/ray_caster.h"
#include "platform/context.h"
#include "scene/scene.h"

namespace gsb {

struct BakeCheckSetup {
  const Scene* low = nullptr;                               // as loaded (its surface gives the frames)
  const Scene* high = nullptr;                              // as loaded
  Path baked = Path::kGs;                                   // the method the map was baked for
  const std::vector<BakeTriangle>* lowTriangles = nullptr;  // baked's frames, unfaulted
  const BakedMap* map = nullptr;
  const RayCaster* caster = nullptr;  // HIGH, for the ideal picture
  double maxDistance = 0;             // the bake's
  std::string mapPath;                // the written file
  glm::ivec2 size{256, 256};          // each view's image
  Backend backend = Backend::kEgl;
};

struct BakeCheckRow {
  std::string method;
  double rmse = 0;                                  // against the ideal picture
  double rmseHigh = 0;                              // against HIGH drawn
  double apartRms = INFINITY, apartMax = INFINITY;  // corner rows from the baked-for method's (relative); inf: none
  bool twin = false;                                // apartRms within 2 sqrt(3) code steps: no map of this depth tells the two apart
  bool baked = false;                               // the method baked for
};

struct BakeCheckReport {
  RoundTrip texture;
  int fileBits = 8;
  std::vector<BakeCheckRow> rows;  // every drawn method, then "no map"
  double noMapRmse = 0, noMapRmseHigh = 0;
  std::size_t pixels = 0, pixelsHigh = 0;  // compared, over the three views
  std::string bestOther;                   // the lowest method with other frames
  double bestOtherRmse = 0, bakedRmse = 0;
  bool imagePass() const { return bakedRmse <= bestOtherRmse; }
  bool pass() const { return texture.pass() && imagePass() && pixels > 0; }
};

Result<BakeCheckReport> runBakeCheck(const BakeCheckSetup& setup, const Args& args);

// The verdict line (first line of the report) and the table after it.
std::vector<std::string> bakeCheckLines(const BakeCheckReport& r, const std::string& bakedName);

}  // namespace gsb
