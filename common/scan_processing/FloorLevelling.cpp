#include "scan_processing/FloorLevelling.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing {
namespace {

struct Candidate {
    int surface = -1;
    PlaneFit fit;           // normal pointing up
    double height_m = 0.0;  // plane z at x = y = 0
};

// Near-horizontal, upward-facing surfaces below the scanner that cross the z axis in the band.
std::vector<Candidate> FloorCandidates(const std::vector<MergedSurface>& surfaces,
                                       const Eigen::Vector3d& viewpoint, const LevellingConfig& c) {
    std::vector<Candidate> out;
    const double min_nz = std::cos(geometry::DegToRad(c.max_tilt_deg));
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        Candidate cand;
        cand.surface = static_cast<int>(i);
        cand.fit = FitPlane(surfaces[i].moments);
        if (!cand.fit.valid) continue;
        if (cand.fit.normal.z() < 0.0) {
            cand.fit.normal = -cand.fit.normal;
            cand.fit.offset_m = -cand.fit.offset_m;
        }
        if (cand.fit.normal.z() < min_nz || cand.fit.centroid.z() > viewpoint.z()) continue;
        cand.height_m = cand.fit.offset_m / cand.fit.normal.z();
        if (std::abs(cand.height_m) > c.search_band_m) continue;
        out.push_back(cand);
    }
    return out;
}

// The floor is often split by furniture standing on it: every candidate coplanar with the best
// supported one joins it. Returns the joint moments; `members` receives the surfaces.
geometry::PointMoments GatherFloor(const std::vector<MergedSurface>& surfaces,
                                   const std::vector<Candidate>& candidates,
                                   const LevellingConfig& config, std::vector<int>& members) {
    const Candidate* seed = &candidates.front();
    for (const Candidate& cand : candidates) {
        if (surfaces[static_cast<std::size_t>(cand.surface)].moments.count >
            surfaces[static_cast<std::size_t>(seed->surface)].moments.count) {
            seed = &cand;
        }
    }
    geometry::PointMoments joined;
    const double cos_angle = std::cos(geometry::DegToRad(config.consistency_angle_deg));
    for (const Candidate& cand : candidates) {
        const bool parallel = cand.fit.normal.dot(seed->fit.normal) >= cos_angle;
        const bool coplanar = std::abs(seed->fit.normal.dot(cand.fit.centroid) -
                                       seed->fit.offset_m) <= config.consistency_distance_m;
        if (!parallel || !coplanar) continue;
        joined.Add(surfaces[static_cast<std::size_t>(cand.surface)].moments);
        members.push_back(cand.surface);
    }
    return joined;
}

// Rotates the floor normal onto z (minimal rotation, no yaw), then shifts the floor to z = 0:
// after the rotation the floor is the plane z = offset.
Eigen::Isometry3d LevelOnto(const PlaneFit& floor) {
    Eigen::Isometry3d T_level_robot = Eigen::Isometry3d::Identity();
    T_level_robot.linear() =
        Eigen::Quaterniond::FromTwoVectors(floor.normal, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    T_level_robot.translation() = Eigen::Vector3d(0.0, 0.0, -floor.offset_m);
    return T_level_robot;
}

}  // namespace

FloorEstimate EstimateFloor(const std::vector<MergedSurface>& surfaces,
                            const Eigen::Vector3d& viewpoint_robot, const LevellingConfig& config) {
    FloorEstimate floor;
    const std::vector<Candidate> candidates = FloorCandidates(surfaces, viewpoint_robot, config);
    if (candidates.empty()) {
        floor.note = "no near-horizontal surface below the scanner within +-" +
                     std::to_string(config.search_band_m) + " m of z = 0";
        return floor;
    }
    const geometry::PointMoments joined = GatherFloor(surfaces, candidates, config, floor.surfaces);
    PlaneFit fit = FitPlane(joined);
    if (fit.normal.z() < 0.0) {
        fit.normal = -fit.normal;
        fit.offset_m = -fit.offset_m;
    }
    floor.support_points = static_cast<int>(joined.count);
    floor.normal_robot = fit.normal;
    floor.height_at_origin_m = fit.offset_m / fit.normal.z();
    floor.tilt_deg = geometry::RadToDeg(std::acos(std::clamp(fit.normal.z(), -1.0, 1.0)));
    floor.rms_m = fit.rms_m;
    if (floor.support_points < config.min_points) {
        floor.note = "floor candidate has only " + std::to_string(floor.support_points) +
                     " points (levelling.min_points = " + std::to_string(config.min_points) + ")";
        floor.surfaces.clear();
        return floor;
    }
    floor.found = true;
    if (!config.enabled) {
        floor.note = "levelling disabled: the robot frame is used as the level frame";
        return floor;
    }
    floor.T_level_robot = LevelOnto(fit);
    floor.applied = true;
    return floor;
}

}  // namespace ariadne::scan_processing
