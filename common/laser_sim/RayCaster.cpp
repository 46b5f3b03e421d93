#include "laser_sim/RayCaster.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>

#include "laser_sim/ParallelFor.hpp"

namespace ariadne::laser_sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::string ErrorText(RTCError e) {
    switch (e) {
        case RTC_ERROR_NONE:
            return "no error";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION:
            return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "unsupported CPU";
        case RTC_ERROR_CANCELLED:
            return "cancelled";
        default:
            return "unknown error";
    }
}

// Distance along a ray to the floor (z = 0, unbounded) or the ceiling (bounded by the world's
// planar extent: beyond it, through a window, lies open sky), +inf when it meets neither.
struct Planes {
    bool floor;
    bool ceiling;
    float ceiling_z;
    Eigen::Vector2f lo, hi;  ///< the ceiling's extent
    float Distance(float ox, float oy, float oz, float dx, float dy, float dz,
                   bool* hit_ceiling) const {
        *hit_ceiling = false;
        if (floor && dz < 0.0F && oz >= 0.0F) return -oz / dz;
        if (ceiling && dz > 0.0F && oz <= ceiling_z) {
            const float t = (ceiling_z - oz) / dz;
            const float x = ox + t * dx, y = oy + t * dy;
            if (x < lo.x() || x > hi.x() || y < lo.y() || y > hi.y()) return kInf;
            *hit_ceiling = true;
            return t;
        }
        return kInf;
    }
};

// Embree's packet traversal replaces direction components below 1e-18 in magnitude by +1e-18
// when it takes their reciprocals, losing the sign: a ray with dz = -1e-19 then misses every box
// around its origin's height. Components this small change the direction by nothing measurable,
// so they are snapped to zero, whose reciprocal keeps a consistent sign.
float SnapTiny(float d) { return std::abs(d) < 1e-9F ? 0.0F : d; }

}  // namespace

struct RayCaster::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    ~Embree() {
        if (scene != nullptr) rtcReleaseScene(scene);
        if (device != nullptr) rtcReleaseDevice(device);
    }
};

RayCaster::~RayCaster() = default;

std::unique_ptr<RayCaster> RayCaster::Create(const world::World& world, std::string* error) {
    std::unique_ptr<RayCaster> caster(new RayCaster());
    caster->embree_ = std::make_unique<Embree>();
    Embree& e = *caster->embree_;
    const auto fail = [&](const std::string& what) -> std::unique_ptr<RayCaster> {
        if (error != nullptr) *error = what + ": " + ErrorText(rtcGetDeviceError(e.device));
        return nullptr;
    };
    e.device = rtcNewDevice("threads=1");
    if (e.device == nullptr) return fail("cannot create the Embree device");
    e.scene = rtcNewScene(e.device);
    rtcSetSceneFlags(e.scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(e.scene, RTC_BUILD_QUALITY_HIGH);
    const world::TriangleMesh& mesh = world.mesh;
    if (!mesh.triangles.empty()) {
        RTCGeometry geometry = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              mesh.vertices.size()));
        auto* t = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), mesh.triangles.size()));
        if (v == nullptr || t == nullptr) {
            rtcReleaseGeometry(geometry);
            return fail("cannot allocate the Embree buffers");
        }
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
        }
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
            for (int k = 0; k < 3; ++k)
                t[3 * i + k] = mesh.triangles[i][static_cast<std::size_t>(k)];
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(e.scene, geometry);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(e.scene);
    if (rtcGetDeviceError(e.device) != RTC_ERROR_NONE) return fail("cannot build the Embree scene");
    caster->triangle_object_ = mesh.triangle_object;
    caster->floor_index_ = world.floor_index;
    caster->ceiling_index_ = world.ceiling_index;
    caster->ceiling_m_ = static_cast<float>(world.ceiling_m.value_or(0.0));
    const auto [lo, hi] = world::PlanarExtent(world);
    caster->ceiling_lo_ = lo.cast<float>();
    caster->ceiling_hi_ = hi.cast<float>();
    return caster;
}

RayHit RayCaster::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double max_range_m) const {
    RayPacket packet;
    packet.count = 1;
    const Eigen::Vector3d d = direction.normalized();
    packet.org_x[0] = static_cast<float>(origin.x());
    packet.org_y[0] = static_cast<float>(origin.y());
    packet.org_z[0] = static_cast<float>(origin.z());
    packet.dir_x[0] = static_cast<float>(d.x());
    packet.dir_y[0] = static_cast<float>(d.y());
    packet.dir_z[0] = static_cast<float>(d.z());
    packet.max_range[0] = static_cast<float>(max_range_m);
    HitPacket hits;
    CastPacket(packet, hits);
    RayHit hit;
    hit.distance_m = hits.distance[0];
    hit.object_index = hits.object[0];
    hit.normal = {hits.normal_x[0], hits.normal_y[0], hits.normal_z[0]};
    return hit;
}

void RayCaster::CastPacket(const RayPacket& rays, HitPacket& hits) const {
    const Planes planes{floor_index_ >= 0, ceiling_index_ >= 0, ceiling_m_, ceiling_lo_,
                        ceiling_hi_};
    RTCRayHit16 rh;
    alignas(64) int valid[RayPacket::kSize];
    alignas(64) float plane_t[RayPacket::kSize];
    bool plane_is_ceiling[RayPacket::kSize];
    for (int i = 0; i < RayPacket::kSize; ++i) {
        const bool active = i < rays.count;
        valid[i] = active ? -1 : 0;
        const int k = active ? i : 0;
        rh.ray.org_x[i] = rays.org_x[k];
        rh.ray.org_y[i] = rays.org_y[k];
        rh.ray.org_z[i] = rays.org_z[k];
        rh.ray.dir_x[i] = SnapTiny(rays.dir_x[k]);
        rh.ray.dir_y[i] = SnapTiny(rays.dir_y[k]);
        rh.ray.dir_z[i] = SnapTiny(rays.dir_z[k]);
        rh.ray.tnear[i] = 0.0F;
        rh.ray.time[i] = 0.0F;
        rh.ray.mask[i] = 0xFFFFFFFFU;
        rh.ray.id[i] = static_cast<unsigned>(i);
        rh.ray.flags[i] = 0;
        plane_t[i] = planes.Distance(rays.org_x[k], rays.org_y[k], rays.org_z[k], rh.ray.dir_x[i],
                                     rh.ray.dir_y[i], rh.ray.dir_z[i], &plane_is_ceiling[i]);
        rh.ray.tfar[i] = std::min(rays.max_range[k], plane_t[i]);
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, embree_->scene, &context, &rh);
    for (int i = 0; i < RayPacket::kSize; ++i) {
        const int k = i < rays.count ? i : 0;
        if (rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) {
            Eigen::Vector3f n(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
            n.normalize();
            if (n.x() * rays.dir_x[k] + n.y() * rays.dir_y[k] + n.z() * rays.dir_z[k] > 0.0F)
                n = -n;
            hits.distance[i] = rh.ray.tfar[i];
            hits.object[i] = triangle_object_[rh.hit.primID[i]];
            hits.normal_x[i] = n.x();
            hits.normal_y[i] = n.y();
            hits.normal_z[i] = n.z();
        } else if (plane_t[i] <= rays.max_range[k]) {
            hits.distance[i] = plane_t[i];
            hits.object[i] = plane_is_ceiling[i] ? ceiling_index_ : floor_index_;
            hits.normal_x[i] = 0.0F;
            hits.normal_y[i] = 0.0F;
            hits.normal_z[i] = plane_is_ceiling[i] ? -1.0F : 1.0F;
        } else {
            hits.distance[i] = kInf;
            hits.object[i] = -1;
            hits.normal_x[i] = hits.normal_y[i] = hits.normal_z[i] = 0.0F;
        }
    }
}

void RayCaster::CastBatch(std::span<const Ray> rays, std::span<RayHit> hits, int threads) const {
    const int packets = static_cast<int>((rays.size() + RayPacket::kSize - 1) / RayPacket::kSize);
    ParallelFor(packets, threads, [&](int p) {
        const std::size_t first = static_cast<std::size_t>(p) * RayPacket::kSize;
        RayPacket packet;
        packet.count =
            static_cast<int>(std::min<std::size_t>(RayPacket::kSize, rays.size() - first));
        for (int i = 0; i < packet.count; ++i) {
            const Ray& r = rays[first + static_cast<std::size_t>(i)];
            packet.org_x[i] = r.origin.x();
            packet.org_y[i] = r.origin.y();
            packet.org_z[i] = r.origin.z();
            packet.dir_x[i] = r.direction.x();
            packet.dir_y[i] = r.direction.y();
            packet.dir_z[i] = r.direction.z();
            packet.max_range[i] = r.max_range_m;
        }
        HitPacket out;
        CastPacket(packet, out);
        for (int i = 0; i < packet.count; ++i) {
            RayHit& h = hits[first + static_cast<std::size_t>(i)];
            h.distance_m = out.distance[i];
            h.object_index = out.object[i];
            h.normal = {out.normal_x[i], out.normal_y[i], out.normal_z[i]};
        }
    });
}

}  // namespace ariadne::laser_sim
