#include "app/bake_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gsbump/core/shader_kit.h>
#include "app/session.h"
#include "app/text.h"
#include "app/view_options.h"
#include "bake/bake_frames.h"
#include "bake/map_png.h"
#include "io/file_bytes.h"
#include "verify/reference_shading.h"
#include "verify/shading.h"

namespace gsb {
namespace {

// Every material plain (base colour 1, no base texture, LOW's specular); `map`, where
// given, as every material's normal map.
void plainMaterials(Scene& s, const Material& like, std::shared_ptr<const ImageRGBA8> map) {
  for (Material& m : s.materials) {
    m.baseColor = nullptr;
    m.baseTint = glm::vec3(1.0f);
    m.specular = like.specular;
    m.shininess = like.shininess;
    if (map) m.normalMap = map;
  }
  s.features &= ~std::uint32_t(kFeatureBaseTexture);
}

// The camera and first light turned by `yawDeg` about the camera's up vector around its target.
void turnView(Scene& s, const Camera& camera, const std::vector<Light>& lights, float yawDeg) {
  Orbit o = defaultOrbit(camera);
  o.yawDeg += yawDeg;
  s.camera = orbitCamera(camera, o);
  s.lights = lights;
  if (!lights.empty()) {
    Camera lc = camera;
    lc.eye = lights[0].position;
    Orbit lo = defaultOrbit(lc);
    lo.yawDeg += yawDeg;
    s.lights[0].position = orbitCamera(lc, lo).eye;
  }
}

struct Sums {
  double squared = 0;
  std::size_t values = 0;
  // Over the pixels `mask` marks (one per pixel).
  void add(const ImageF& a, const std::vector<glm::dvec3>& b, const std::vector<std::uint8_t>& mask) {
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(a.width) + std::size_t(x);
        if (!mask[i]) continue;
        for (int c = 0; c < 3; ++c) {
          const double d = std::clamp(double(a.at(x, y, c)), 0.0, 1.0) - b[i][c];  // as displayed (and written)
          squared += d * d;
        }
        values += 3;
      }
  }
  double rmse() const { return values ? std::sqrt(squared / double(values)) : NAN; }
};

std::vector<glm::dvec3> colours(const ImageF& img) {
  std::vector<glm::dvec3> c(std::size_t(img.width) * std::size_t(img.height));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      c[std::size_t(y) * std::size_t(img.width) + std::size_t(x)] = glm::clamp(glm::dvec3(img.at(x, y, 0), img.at(x, y, 1),
                                                                                          img.at(x, y, 2)),
                                                                               0.0, 1.0);
  return c;
}

// The ideal picture of `low` (its visibility buffer `vis`; `surface` = surfaceScene(low)):
// every pixel of a bump-mapped draw shaded in double with HIGH's normal at the pixel's
// surface point (the bake's ray rule; LOW's own normal where the rays miss); `mask`
// marks those pixels.
std::vector<glm::dvec3> idealPicture(const Scene& low, const Scene& surface, const VisibilityBuffer& vis, const RayCaster& caster,
                                     double maxDistance, std::vector<std::uint8_t>& mask) {
  std::vector<glm::dvec3> out(vis.texels.size(), glm::dvec3(kClearColor));
  mask.assign(vis.texels.size(), 0);
  const Material mat = low.materials.empty() ? Material{} : low.materials[0];
  const int lights = int(std::min(low.lights.size(), std::size_t(kMaxLights)));
  std::array<glm::dvec3, kMaxLights> lightColor{};
  for (int k = 0; k < lights; ++k) lightColor[std::size_t(k)] = glm::dvec3(low.lights[std::size_t(k)].color);
  for (std::size_t i = 0; i < vis.texels.size(); ++i) {
    const glm::vec4 t = vis.texels[i];
    if (t.w == 0) continue;
    const Draw& d = surface.draws[std::size_t(t.w) - 1];
    if (!d.bump) continue;
    const Mesh& m = surface.meshes[std::size_t(d.mesh)];
    const std::size_t tri = std::size_t(t.z);
    const double b[3] = {1.0 - double(t.x) - double(t.y), double(t.x), double(t.y)};
    glm::dvec3 p(0.0), n(0.0);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[3 * tri + std::size_t(k)];
      p += b[k] * glm::dvec3(d.model * glm::vec4(m.positions[v], 1.0f));
      n += b[k] * glm::dvec3(glm::mat3(d.model) * m.normals[v]);
    }
    n = glm::normalize(n);
    const RayHit hit = caster.cast(p, n, maxDistance);
    const glm::dvec3 normal = (hit.found && glm::length(hit.normal) > 0) ? hit.normal : n;
    std::array<glm::dvec3, kMaxLights> toLight{};
    for (int k = 0; k < lights; ++k) toLight[std::size_t(k)] = glm::dvec3(low.lights[std::size_t(k)].position) - p;
    const glm::dvec3 c = shadeTangentSpace<double>(normal, glm::dvec3(mat.baseTint), glm::dvec3(low.camera.eye) - p, toLight, lightColor,
                                                   lights, double(low.ambient), glm::dvec3(mat.specular), double(mat.shininess),
                                                   (low.features & kFeatureSpecular) != 0);
    out[i] = glm::clamp(c, 0.0, 1.0);
    mask[i] = 1;
  }
  return out;
}

// How far two methods' frames are apart: |r_a - r_b| / |r_b| over every corner row, its
// root mean square and its largest value.
struct Apart {
  double rms = INFINITY, max = INFINITY;
};
Apart rowsApart(const std::vector<BakeTriangle>& a, const std::vector<BakeTriangle>& b) {
  if (a.size() != b.size() || a.empty()) return {};
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for (std::size_t t = 0; t < a.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const FrameRows<double>&ra = a[t].rows[i], &rb = b[t].rows[i];
      const glm::dvec3 pa[3] = {ra.t, ra.b, ra.n}, pb[3] = {rb.t, rb.b, rb.n};
      for (int k = 0; k < 3; ++k) {
        const double len = glm::length(pb[k]);
        const double d = len > 0 ? glm::length(pa[k] - pb[k]) / len : INFINITY;
        sum += d * d, worst = std::max(worst, d), ++n;
      }
    }
  return {std::sqrt(sum / double(n)), worst};
}

}  // namespace

Result<BakeCheckReport> runBakeCheck(const BakeCheckSetup& s, const Args& args) {
  BakeCheckReport r;
  // 1. Texture space, from the file as written.
  Result<std::string> bytes = io::readFileBytes(s.mapPath, "the map", s.mapPath);
  if (!bytes.isOk()) return bytes.status();
  Result<MapCodes> codes = decodeMapPng(s.mapPath, bytes.value());
  if (!codes.isOk()) return codes.status();
  if (codes->width != s.map->width || codes->height != s.map->height)
    return makeError(ErrorCode::kInternal, "the map read back is " + std::to_string(codes->width) + "x" + std::to_string(codes->height));
  r.fileBits = codes->bits;
  r.texture = checkRoundTrip(*s.lowTriangles, *s.map, codes->codes, codes->bits == 16 ? 65535 : 255);

  // 2. Image space.
  const Material like = s.low->materials.empty() ? Material{} : s.low->materials[0];
  Scene low = *s.low, high = *s.high, flat = *s.low;
  plainMaterials(low, like, codes->image);  // the file as every image input reads it
  plainMaterials(high, like, nullptr);
  auto flatMap = std::make_shared<ImageRGBA8>(1, 1);
  flatMap->data = {128, 128, 255, 255};
  plainMaterials(flat, like, flatMap);
  for (Draw& d : high.draws) d.bump = false;
  high.ambient = flat.ambient = low.ambient;
  const Scene surface = surfaceScene(low);
  // Two maps whose frames are this close differ by no more than two encodings of one map can
  // (sqrt(3) code steps each, core/normal_bake.h): no map of this depth tells them apart.
  const double indistinguishable = 2 * std::sqrt(3.0) / (codes->bits == 16 ? 65535.0 : 255.0);
  std::vector<Path> drawn;
  for (const Method& m : kMethods)
    if ((m.available & kInRender) && pathAvailable(low, m.id)) drawn.push_back(m.id);

  auto session = openSession(s.backend, args);
  if (!session.isOk()) return session.status();
  Renderer& renderer = *session->renderer;
  std::vector<Sums> ideal(drawn.size()), drawnHigh(drawn.size());
  Sums noMap, noMapHigh;
  for (const float yaw : {0.0f, 120.0f, 240.0f}) {
    for (Scene* sc : {&low, &high, &flat}) turnView(*sc, s.low->camera, s.low->lights, yaw);
    auto visHigh = renderer.renderVisibility(high, s.size.x, s.size.y);
    if (!visHigh.isOk()) return visHigh.status();
    auto visLow = renderer.renderVisibility(low, s.size.x, s.size.y);
    if (!visLow.isOk()) return visLow.status();
    auto imgHigh = renderer.render(high, Path::kCpu, s.size.x, s.size.y);
    if (!imgHigh.isOk()) return imgHigh.status();
    auto imgFlat = renderer.render(flat, s.baked, s.size.x, s.size.y);
    if (!imgFlat.isOk()) return imgFlat.status();
    std::vector<std::uint8_t> mask;
    const std::vector<glm::dvec3> best = idealPicture(low, surface, visLow.value(), *s.caster, s.maxDistance, mask);
    std::vector<std::uint8_t> both = mask;
    for (std::size_t i = 0; i < both.size(); ++i) both[i] = both[i] && visHigh->texels[i].w != 0;
    const std::vector<glm::dvec3> highColours = colours(imgHigh.value());
    noMap.add(imgFlat.value(), best, mask);
    noMapHigh.add(imgFlat.value(), highColours, both);
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      auto img = renderer.render(low, drawn[k], s.size.x, s.size.y);
      if (!img.isOk()) return img.status();
      ideal[k].add(img.value(), best, mask);
      drawnHigh[k].add(img.value(), highColours, both);
    }
  }
  r.pixels = noMap.values / 3, r.pixelsHigh = noMapHigh.values / 3;
  r.noMapRmse = noMap.rmse(), r.noMapRmseHigh = noMapHigh.rmse();
  r.bestOtherRmse = INFINITY;
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const Method& m = method(drawn[k]);
    BakeCheckRow row{.method = std::string(m.name), .rmse = ideal[k].rmse(), .rmseHigh = drawnHigh[k].rmse(), .baked = drawn[k] == s.baked};
    if (!row.baked && m.stage != SetupStage::kFragment) {
      const Apart apart = rowsApart(bakeTriangles(surface, m, Formulation::kRobust), *s.lowTriangles);
      row.apartRms = apart.rms, row.apartMax = apart.max;
      row.twin = apart.rms <= indistinguishable;
    } else if (row.baked) {
      row.apartRms = row.apartMax = 0;
    }
    if (row.baked) r.bakedRmse = row.rmse;
    else if (!row.twin && row.rmse < r.bestOtherRmse) r.bestOtherRmse = row.rmse, r.bestOther = row.method;
    r.rows.push_back(row);
  }
  return r;
}

std::vector<std::string> bakeCheckLines(const BakeCheckReport& r, const std::string& baked) {
  std::vector<std::string> out;
  const RoundTrip& t = r.texture;
  const std::string bits = std::to_string(r.fileBits) + "-bit";
  std::string texture =
      t.pass()        ? format("the map round-trips within its %s budget at all %zu hit texels (worst %.3f deg, bound %.3f)", bits.c_str(),
                               t.texels, t.maxDeg, t.maxBudgetDeg)
      : t.texels == 0 ? std::string("no texel's ray hit the high mesh: nothing to check in texture space")
                      : format("%zu of %zu hit texels do not round-trip within the %s budget (worst %.2f times its bound, at texel %d,%d)",
                               t.overBudget, t.texels, bits.c_str(), t.worstOverBudget, t.worstX, t.worstY);
  if (t.unbounded) texture += format("; %zu texels not checked (frame too ill-conditioned for a bound)", t.unbounded);
  const std::string image =
      r.imagePass() ? format(
                          "%s, the method it was baked for, draws it nearest to the ideal picture: rmse %.5f against %.5f for the next "
                          "(%s); no map %.5f",
                          baked.c_str(), r.bakedRmse, r.bestOtherRmse, r.bestOther.c_str(), r.noMapRmse)
                    : format("%s draws it nearer to the ideal picture (rmse %.5f) than %s, the method it was baked for (%.5f); no map %.5f",
                             r.bestOther.c_str(), r.bestOtherRmse, baked.c_str(), r.bakedRmse, r.noMapRmse);
  out.push_back(std::string(r.pass() ? "PASS" : "FAIL") + ": " + texture + "; " + image);
  out.push_back(
      format("image round trip, rmse of each runtime method over 3 views: against the ideal picture (%zu pixels of LOW), "
             "against HIGH drawn (%zu pixels both cover), and how far its corner frames are from %s's "
             "(|row difference| / |row|, rms and max over the corners):",
             r.pixels, r.pixelsHigh, baked.c_str()));
  for (const BakeCheckRow& row : r.rows) {
    const std::string apart = std::isfinite(row.apartRms) ? format("frames %.4f rms, %.4f max apart", row.apartRms, row.apartMax)
                                                          : "no corner frames";
    out.push_back(format("  %-14s %.7f  %.7f  %s%s", row.method.c_str(), row.rmse, row.rmseHigh, apart.c_str(),
                         row.baked  ? ", baked for"
                         : row.twin ? ", not told apart by this map"
                                    : ""));
  }
  out.push_back(format("  %-14s %.7f  %.7f  (a flat map through %s)", "no map", r.noMapRmse, r.noMapRmseHigh, baked.c_str()));
  return out;
}

}  // namespace gsb
