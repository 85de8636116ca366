#include "bake/ray_caster.h"

#include <embree3/rtcore.h>

#include <limits>
#include <vector>

namespace gsb {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RayCaster::~RayCaster() = default;

Result<std::unique_ptr<RayCaster>> RayCaster::build(const Mesh& high) {
  auto impl = std::make_unique<Impl>();
  impl->device = rtcNewDevice(nullptr);
  if (!impl->device)
    return makeError(ErrorCode::kInternal, "Embree: rtcNewDevice failed (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  impl->scene = rtcNewScene(impl->device);
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), high.vertexCount()));
  auto* ix = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), high.triangleCount()));
  if (!v || !ix) {
    rtcReleaseGeometry(geom);
    return makeError(ErrorCode::kInternal, "Embree: no memory for the high mesh's " + std::to_string(high.triangleCount()) + " triangles");
  }
  for (std::size_t i = 0; i < high.vertexCount(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + std::size_t(k)] = high.positions[i][k];
  for (std::size_t i = 0; i < high.indices.size(); ++i) ix[i] = high.indices[i];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl->scene);
  if (const RTCError e = rtcGetDeviceError(impl->device); e != RTC_ERROR_NONE)
    return makeError(ErrorCode::kInternal, "Embree: building the high mesh's BVH failed (error " + std::to_string(int(e)) + ")");
  impl->normals = high.normals;
  impl->indices = high.indices;
  return std::unique_ptr<RayCaster>(new RayCaster(std::move(impl)));
}

namespace {

struct OneRay {
  bool found = false;
  float t = 0;
  unsigned prim = 0;
  float u = 0, v = 0;
};

OneRay castOne(RTCScene scene, const glm::dvec3& p, const glm::dvec3& d, double maxDistance) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = float(p.x), rh.ray.org_y = float(p.y), rh.ray.org_z = float(p.z);
  rh.ray.dir_x = float(d.x), rh.ray.dir_y = float(d.y), rh.ray.dir_z = float(d.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = float(maxDistance);
  rh.ray.mask = std::numeric_limits<unsigned>::max();
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return {true, rh.ray.tfar, rh.hit.primID, rh.hit.u, rh.hit.v};
}

}  // namespace

RayHit RayCaster::cast(const glm::dvec3& p, const glm::dvec3& n, double maxDistance) const {
  const OneRay out = castOne(impl_->scene, p, n, maxDistance), in = castOne(impl_->scene, p, -n, maxDistance);
  if (!out.found && !in.found) return {};
  const bool outside = out.found && (!in.found || out.t <= in.t);
  const OneRay& h = outside ? out : in;
  const std::uint32_t* c = &impl_->indices[3 * std::size_t(h.prim)];
  const glm::dvec3 sum = (1.0 - double(h.u) - double(h.v)) * glm::dvec3(impl_->normals[c[0]]) +
                         double(h.u) * glm::dvec3(impl_->normals[c[1]]) + double(h.v) * glm::dvec3(impl_->normals[c[2]]);
  RayHit r;
  r.found = true;
  r.distance = h.t;
  r.outside = outside;
  r.triangle = h.prim;
  const double len = glm::length(sum);
  r.normal = len > 0 ? sum / len : glm::dvec3(0.0);
  return r;
}

}  // namespace gsb
