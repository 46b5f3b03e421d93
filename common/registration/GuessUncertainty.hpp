#pragma once

#include <string>
#include <vector>

namespace ariadne::registration {

/// The drift an odometry guess is specified for (defaults: the simulated drive's, see
/// control::OdometryErrorModel and docs/algorithms.md "Robot simulator and odometry error"; the
/// mission's rollout takes its drift terms from these defaults). A real robot sets its own.
struct OdometryDriftModel {
    double drift_per_m = 0.01;                ///< position error per metre driven, m/m
    double heading_drift_per_rad = 0.01;      ///< heading error per radian turned (wheel base)
    double heading_drift_per_m = 0.004;       ///< heading error per metre (unequal radii), rad/m
    double heading_walk_per_sqrt_m = 0.0141;  ///< heading random walk (slip), rad/sqrt(m), 1 sigma
    double walk_sigmas = 3.0;                 ///< the bound takes this many sigmas of the walk
};

/// How far an odometry guess may be off: after driving distance_m and turning turn_rad since the
/// last registered scan, the heading error is at most
///   yaw = heading_drift_per_rad turn + heading_drift_per_m D + walk_sigmas walk sqrt(D),
/// and the position error drift_per_m D + yaw D / 2 (a heading error growing along the drive
/// displaces its end by about half of it times D).
struct GuessBound {
    double distance_m = 0.0;     ///< odometry distance since the last registered scan, m
    double turn_rad = 0.0;       ///< odometry turn since then (sum of |yaw| increments), rad
    double translation_m = 0.0;  ///< bound of the guess's position error, m
    double yaw_rad = 0.0;        ///< bound of its heading error, rad
};

/// The bound after distance_m and turn_rad (both >= 0).
GuessBound BoundGuessError(double distance_m, double turn_rad, const OdometryDriftModel& model);

/// Checks the model; one message per problem (empty when valid).
std::vector<std::string> Validate(const OdometryDriftModel& model);

}  // namespace ariadne::registration
