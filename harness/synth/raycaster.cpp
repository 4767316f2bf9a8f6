#include "harness/synth/raycaster.hpp"

#include <algorithm>
#include <string>

#include <embree3/rtcore.h>

#include "harness/core/error.hpp"

namespace rgbd::synth {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

namespace {

void embree_error(void*, RTCError code, const char* message) {
  throw InputError("Embree error " + std::to_string(int(code)) + ": " + (message ? message : ""));
}

template <class Packet>
void fill_ray8(Packet& r, const Ray* rays, size_t n, int* valid) {
  for (size_t i = 0; i < 8; ++i) {
    const Ray& ray = rays[std::min(i, n - 1)];
    valid[i] = i < n ? -1 : 0;
    r.org_x[i] = ray.origin.x(), r.org_y[i] = ray.origin.y(), r.org_z[i] = ray.origin.z();
    r.dir_x[i] = ray.direction.x(), r.dir_y[i] = ray.direction.y(), r.dir_z[i] = ray.direction.z();
    r.tnear[i] = ray.t_near, r.tfar[i] = ray.t_far;
    r.time[i] = 0.f, r.mask[i] = ~0u, r.id[i] = unsigned(i), r.flags[i] = 0;
  }
}

}  // namespace

RayCaster::RayCaster(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.triangles.empty()) throw InputError("ray caster: the mesh has no triangles");
  for (const auto& t : mesh.triangles)
    if (t.minCoeff() < 0 || size_t(t.maxCoeff()) >= mesh.vertices.size())
      throw InputError("ray caster: a triangle indexes a vertex out of range");
  impl_->device = rtcNewDevice(kEmbreeDeviceConfig);
  if (!impl_->device) throw InputError("Embree: cannot create a device (rtcNewDevice)");
  rtcSetDeviceErrorFunction(impl_->device, embree_error, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);  // built once, traced millions of times
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    v[3 * i] = mesh.vertices[i].x(), v[3 * i + 1] = mesh.vertices[i].y(), v[3 * i + 2] = mesh.vertices[i].z();
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = unsigned(mesh.triangles[i][k]);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
}

RayCaster::~RayCaster() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

void RayCaster::intersect(const Ray* rays, RayHit* hits, size_t n) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring pixels: coherent packets
  for (size_t first = 0; first < n; first += 8) {
    const size_t m = std::min<size_t>(8, n - first);
    alignas(32) RTCRayHit8 rh;
    alignas(32) int valid[8];
    fill_ray8(rh.ray, rays + first, m, valid);
    for (int i = 0; i < 8; ++i)
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect8(valid, impl_->scene, &ctx, &rh);
    for (size_t i = 0; i < m; ++i) {
      RayHit& h = hits[first + i];
      if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
        h = RayHit{};
        continue;
      }
      h.t = rh.ray.tfar[i];
      h.triangle = int(rh.hit.primID[i]);
      h.b1 = rh.hit.u[i], h.b2 = rh.hit.v[i];
    }
  }
}

void RayCaster::occluded(const Ray* rays, uint8_t* blocked, size_t n) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (size_t first = 0; first < n; first += 8) {
    const size_t m = std::min<size_t>(8, n - first);
    alignas(32) RTCRay8 r;
    alignas(32) int valid[8];
    fill_ray8(r, rays + first, m, valid);
    rtcOccluded8(valid, impl_->scene, &ctx, &r);
    for (size_t i = 0; i < m; ++i) blocked[first + i] = r.tfar[i] < 0 ? 1 : 0;  // Embree sets tfar = -inf when blocked
  }
}

}  // namespace rgbd::synth
