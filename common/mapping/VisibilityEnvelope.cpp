#include "mapping/VisibilityEnvelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"

namespace ariadne::mapping {
namespace {

constexpr double kAngleEps = 1e-12;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// Crossing point of the closed segments a0-a1 and b0-b1 when they cross at a single point.
std::optional<Eigen::Vector2d> Crossing(const Occluder& a, const Occluder& b) {
    const Eigen::Vector2d da = a.p1 - a.p0;
    const Eigen::Vector2d db = b.p1 - b.p0;
    const double denom = Cross(da, db);
    if (std::abs(denom) <= 1e-15 * da.norm() * db.norm()) return std::nullopt;  // parallel
    const double t = Cross(b.p0 - a.p0, db) / denom;
    const double u = Cross(b.p0 - a.p0, da) / denom;
    if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
    return a.p0 + t * da;
}

std::vector<double> Breakpoints(const std::vector<Occluder>& occluders, double heading_rad,
                                double phi_begin, double phi_end) {
    std::vector<double> b{phi_begin, phi_end};
    const auto add = [&](double phi) {
        if (phi > phi_begin && phi < phi_end) b.push_back(phi);
    };
    for (const Occluder& o : occluders) {
        add(o.phi0);
        add(o.phi1);
    }
    // Where two occluders cross, the nearer one changes.
    for (std::size_t i = 0; i < occluders.size(); ++i) {
        for (std::size_t j = i + 1; j < occluders.size(); ++j) {
            const Occluder& a = occluders[i];
            const Occluder& c = occluders[j];
            if (a.phi1 < c.phi0 || c.phi1 < a.phi0) continue;
            if (const auto x = Crossing(a, c)) {
                add(geometry::WrapToPi(std::atan2(x->y(), x->x()) - heading_rad));
            }
        }
    }
    std::sort(b.begin(), b.end());
    std::vector<double> unique;
    for (double phi : b) {
        if (unique.empty() || phi - unique.back() > kAngleEps) unique.push_back(phi);
    }
    return unique;
}

std::optional<std::size_t> NearestAt(const std::vector<Occluder>& occluders, double heading_rad,
                                     double phi) {
    std::optional<std::size_t> best;
    double best_range = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < occluders.size(); ++k) {
        const Occluder& o = occluders[k];
        if (phi < o.phi0 || phi > o.phi1) continue;
        const double r = RangeAt(o, heading_rad, phi);
        if (r > 0.0 && r < best_range) best = k, best_range = r;
    }
    return best;
}

}  // namespace

Eigen::Vector2d BearingDirection(double heading_rad, double phi_rad) {
    return {std::cos(heading_rad + phi_rad), std::sin(heading_rad + phi_rad)};
}

double RangeAt(const Occluder& o, double heading_rad, double phi_rad) {
    const Eigen::Vector2d d = BearingDirection(heading_rad, phi_rad);
    const Eigen::Vector2d e = o.p1 - o.p0;
    const double denom = Cross(d, e);
    if (denom == 0.0) return std::numeric_limits<double>::infinity();
    return Cross(o.p0, e) / denom;
}

Eigen::Vector2d PointAt(const Occluder& o, double heading_rad, double phi_rad) {
    return RangeAt(o, heading_rad, phi_rad) * BearingDirection(heading_rad, phi_rad);
}

std::vector<EnvelopePiece> LowerEnvelope(const std::vector<Occluder>& occluders, double heading_rad,
                                         double phi_begin, double phi_end) {
    std::vector<EnvelopePiece> pieces;
    const std::vector<double> b = Breakpoints(occluders, heading_rad, phi_begin, phi_end);
    for (std::size_t k = 0; k + 1 < b.size(); ++k) {
        const std::optional<std::size_t> nearest =
            NearestAt(occluders, heading_rad, 0.5 * (b[k] + b[k + 1]));
        if (!pieces.empty() && pieces.back().occluder == nearest) {
            pieces.back().phi1 = b[k + 1];
        } else {
            pieces.push_back({b[k], b[k + 1], nearest});
        }
    }
    return pieces;
}

}  // namespace ariadne::mapping
