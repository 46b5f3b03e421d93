#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace ariadne::mapping {

/// An occluder seen from the origin: a segment p0-p1 (coordinates relative to the scanner, m) that
/// covers the bearings [phi0, phi1] (relative to the heading, rad, phi0 < phi1, span < pi).
/// `point` marks the stand-in of a line of length 0: a short segment across the bearing of the
/// cluster `centre`, as wide as the shadow the cluster casts.
struct Occluder {
    Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
    Eigen::Vector2d p1 = Eigen::Vector2d::Zero();
    double phi0 = 0.0;
    double phi1 = 0.0;
    bool point = false;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< the cluster (point occluders only)
    std::size_t source = 0;                            ///< index of the detected line
};

/// One maximal bearing interval [phi0, phi1] over which the same occluder is the nearest
/// (`occluder` set) or no occluder covers the bearings (`occluder` empty).
struct EnvelopePiece {
    double phi0 = 0.0;
    double phi1 = 0.0;
    std::optional<std::size_t> occluder;  ///< index into the occluders
};

/// Unit direction of bearing phi (relative to heading_rad) in the scanner-centred frame.
Eigen::Vector2d BearingDirection(double heading_rad, double phi_rad);

/// Distance from the origin along bearing phi to the supporting line of the occluder, m
/// (infinity where the ray runs parallel to it).
double RangeAt(const Occluder& occluder, double heading_rad, double phi_rad);

/// Point of the occluder's supporting line at bearing phi (scanner-centred frame, m).
Eigen::Vector2d PointAt(const Occluder& occluder, double heading_rad, double phi_rad);

/// The lower envelope of the occluders over [phi_begin, phi_end] (the part of each the scanner
/// can see): breakpoints are the occluders' ends and their pairwise crossings, and between two
/// breakpoints the nearest occluder at the middle bearing holds throughout. Adjacent intervals of
/// the same occluder (or of none) are merged.
std::vector<EnvelopePiece> LowerEnvelope(const std::vector<Occluder>& occluders, double heading_rad,
                                         double phi_begin, double phi_end);

}  // namespace ariadne::mapping
