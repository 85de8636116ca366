// The baker (bake/baker.h) with Embree's rays on meshes whose maps are known exactly: planes
// over planes, without GL.
#include <gtest/gtest.h>

#include <cmath>

#include "bake/bake_frames.h"
#include "bake/baker.h"
#include "bake/map_png.h"
#include "bake_pairs.h"

namespace gsb {
namespace {

// The unit square z = 0 (two triangles), texcoords (x, y), or (1 - x, y) mirrored.
Mesh square(bool mirroredU) {
  Mesh m = makeGrid(1, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [&](float a, float b) { return glm::vec2(mirroredU ? 1 - a : a, b); });
  return m;
}

// A plane through (0, 0, height) with unit normal n, over [-1, 2]^2, as one quad.
Mesh plane(double height, glm::dvec3 n) {
  Mesh m;
  for (glm::dvec2 xy : {glm::dvec2(-1, -1), glm::dvec2(2, -1), glm::dvec2(2, 2), glm::dvec2(-1, 2)}) {
    const double z = height - (n.x * xy.x + n.y * xy.y) / n.z;
    m.positions.push_back(glm::vec3(xy.x, xy.y, z));
    m.normals.push_back(glm::vec3(n));
    m.texcoords.push_back(glm::vec2(0));
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

Scene sceneOf(const Mesh& low) {
  Scene s;
  s.meshes = {low};
  s.materials = {Material{}};
  s.draws = {Draw{}};
  return s;
}

struct Baked {
  BakedMap map;
  std::vector<BakeTriangle> tris;
};

Baked bake(const Mesh& low, const Mesh& high, Path p, double maxDistance = 0.5, BakeFault fault = BakeFault::kNone, int size = 32,
           int maxCode = 255) {
  const Scene s = sceneOf(low);
  Baked b;
  b.tris = bakeTriangles(s, method(p), Formulation::kRobust);
  auto caster = RayCaster::build(high);
  EXPECT_TRUE(caster.isOk()) << caster.status().message;
  BakeOptions o;
  o.width = o.height = size;
  o.maxDistance = maxDistance;
  o.dilate = 0;
  o.fault = fault;
  o.maxCode = maxCode;
  b.map = bakeNormalMap(b.tris, *caster.value(), o);
  return b;
}

const glm::dvec3 kTilt = glm::normalize(glm::dvec3(0.3, -0.2, 1.0));

// Over a flat square the frame is (x, y, z) for every method: each texel stores the tilted
// high plane's normal itself, every texel is covered once and hit from outside.
TEST(Baker, AFlatSquareUnderATiltedPlaneStoresThePlanesNormalForEveryMethod) {
  for (Path p : {Path::kGs, Path::kGsKilgard, Path::kCpu, Path::kCpuSmooth, Path::kMikktspace, Path::kUp}) {
    const Baked b = bake(square(false), plane(0.5, kTilt), p, 1.0);  // z from 0.2 to 0.7 above the square
    if (p == Path::kUp) continue;                                    // 'up' has its own tangent direction; covered by the round trip below
    EXPECT_EQ(b.map.stats.texelsOwned, 32u * 32u) << method(p).name;
    EXPECT_EQ(b.map.stats.texelsOverlapped, 0u);
    EXPECT_EQ(b.map.stats.hits, b.map.stats.texelsOwned);
    EXPECT_EQ(b.map.stats.hitsOutside, b.map.stats.hits);
    for (const glm::u16vec3& c : b.map.codes) ASSERT_EQ(c, encodeMapNormal(kTilt, 255)) << method(p).name;
  }
}

// Mirrored texcoords turn T and the handedness: the stored x flips, y stays.
TEST(Baker, MirroredTexcoordsStoreTheMirroredTangentComponent) {
  const Baked b = bake(square(true), plane(0.5, kTilt), Path::kGs, 1.0);
  for (const glm::u16vec3& c : b.map.codes) ASSERT_EQ(c, encodeMapNormal({-kTilt.x, kTilt.y, kTilt.z}, 255));
  const Baked m = bake(square(true), plane(0.5, kTilt), Path::kMikktspace, 1.0);
  for (const glm::u16vec3& c : m.map.codes) ASSERT_EQ(c, encodeMapNormal({-kTilt.x, kTilt.y, kTilt.z}, 255));
}

// Rays that find nothing within the distance are counted and store the low normal (flat).
TEST(Baker, RaysThatHitNothingAreCountedNotPassedOffAsHits) {
  const Baked b = bake(square(false), plane(0.5, kTilt), Path::kGs, 0.1);
  EXPECT_EQ(b.map.stats.hits, 0u);
  EXPECT_EQ(b.map.stats.misses, 32u * 32u);
  EXPECT_EQ(b.map.stats.rays, 2u * 32u * 32u);
  for (const glm::u16vec3& c : b.map.codes) ASSERT_EQ(c, glm::u16vec3(128, 128, 255));
  for (std::uint8_t s : b.map.state) ASSERT_EQ(s, kTexelMiss);
}

// The nearer surface wins: one 0.25 to 0.35 above, one 0.05 to 0.15 below: the inside one;
// swapped, the outside one.
TEST(Baker, TheNearerHitWinsInsideOrOut) {
  const glm::dvec3 up = glm::normalize(glm::dvec3(0.05, -0.05, 1.0)), down = glm::normalize(glm::dvec3(-0.05, 0.02, 1.0));
  Mesh two = plane(0.3, up);
  appendMesh(two, plane(-0.1, down));
  const Baked b = bake(square(false), two, Path::kGs);
  EXPECT_EQ(b.map.stats.hitsInside, b.map.stats.texelsOwned);
  for (const glm::u16vec3& c : b.map.codes) ASSERT_EQ(c, encodeMapNormal(down, 255));
  Mesh swapped = plane(0.1, up);
  appendMesh(swapped, plane(-0.3, down));
  const Baked s = bake(square(false), swapped, Path::kGs);
  EXPECT_EQ(s.map.stats.hitsOutside, s.map.stats.texelsOwned);
  for (const glm::u16vec3& c : s.map.codes) ASSERT_EQ(c, encodeMapNormal(up, 255));
}

// A second copy of the layout is an overlap: counted, the first triangle keeps the texel.
TEST(Baker, OverlappingTexcoordsAreCounted) {
  Mesh low = square(false);
  Mesh copy = square(false);
  for (glm::vec3& p : copy.positions) p.z += 0.5f;
  appendMesh(low, copy);
  const Baked b = bake(low, plane(0.05, kTilt), Path::kGs);
  EXPECT_EQ(b.map.stats.texelsOwned, 32u * 32u);
  EXPECT_EQ(b.map.stats.texelsOverlapped, 32u * 32u);
  for (std::int32_t o : b.map.owner) ASSERT_LT(o, 2);  // the first copy's two triangles
}

// The round trip passes the bake and catches the faults: the other handedness everywhere,
// and the per-texel renormalisation where the corner frames differ (the coarse torus).
TEST(Baker, TheTextureRoundTripPassesTheBakeAndCatchesTheFaults) {
  const Baked good = bake(square(false), plane(0.05, kTilt), Path::kGs);
  EXPECT_TRUE(checkRoundTrip(good.tris, good.map, good.map.codes, 255).pass());
  const Baked flipped = bake(square(false), plane(0.05, kTilt), Path::kGs, 0.5, BakeFault::kFlipHandedness);
  const RoundTrip f = checkRoundTrip(good.tris, flipped.map, flipped.map.codes, 255);
  EXPECT_EQ(f.overBudget, f.texels);

  const bakepairs::Pair torus = bakepairs::makePairs()[0];
  ASSERT_EQ(torus.name, "torus");
  for (Path p : {Path::kGs, Path::kCpuSmooth, Path::kMikktspace, Path::kUp, Path::kGsKilgard}) {
    const Baked t = bake(torus.low, torus.high, p, 0.2, BakeFault::kNone, 128);
    const RoundTrip r = checkRoundTrip(t.tris, t.map, t.map.codes, 255);
    EXPECT_TRUE(r.pass()) << method(p).name << ": " << r.overBudget << " of " << r.texels << ", worst " << r.worstOverBudget;
    EXPECT_GT(r.texels, 128u * 128u * 9 / 10);
    const Baked t16 = bake(torus.low, torus.high, p, 0.2, BakeFault::kNone, 128, 65535);
    const RoundTrip r16 = checkRoundTrip(t16.tris, t16.map, t16.map.codes, 65535);
    EXPECT_TRUE(r16.pass()) << method(p).name << " 16-bit: " << r16.overBudget << " of " << r16.texels << ", worst " << r16.worstOverBudget
                            << " at " << r16.worstX << "," << r16.worstY << " max " << r16.maxDeg;
    if (p == Path::kUp || p == Path::kGsKilgard) continue;
    const Baked n = bake(torus.low, torus.high, p, 0.2, BakeFault::kRenormalized, 128);
    const RoundTrip rn = checkRoundTrip(t.tris, n.map, n.map.codes, 255);
    EXPECT_GT(rn.overBudget, rn.texels / 20) << method(p).name << ": the renormalised bake passed at " << rn.texels - rn.overBudget
                                             << " of " << rn.texels;
  }
}

// The 16-bit file reads back as written, and an 8-bit one as its codes times 257.
TEST(MapPng, CodesSurviveTheFileAtBothDepths) {
  std::vector<glm::u16vec3> codes;
  for (int i = 0; i < 5 * 3; ++i) codes.emplace_back(std::uint16_t(i * 4001), std::uint16_t(65535 - i * 17), std::uint16_t(i));
  auto png16 = encodeMapPng(5, 3, codes, 16);
  ASSERT_TRUE(png16.isOk());
  auto back16 = decodeMapPng("m.png", png16.value());
  ASSERT_TRUE(back16.isOk()) << back16.status().message;
  EXPECT_EQ(back16->bits, 16);
  EXPECT_EQ(back16->codes, codes);
  for (glm::u16vec3& c : codes) c = c / std::uint16_t(257);
  auto png8 = encodeMapPng(5, 3, codes, 8);
  ASSERT_TRUE(png8.isOk());
  auto back8 = decodeMapPng("m.png", png8.value());
  ASSERT_TRUE(back8.isOk());
  EXPECT_EQ(back8->bits, 8);
  EXPECT_EQ(back8->codes, codes);
}

}  // namespace
}  // namespace gsb
