#include "planning/ViewGain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include "geometry/Angles.hpp"

namespace ariadne::planning {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::uint8_t kNothing = 0, kSeen = 1, kUnseen = 2;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

double AngleOf(const Eigen::Vector2d& v) {
    const double a = std::atan2(v.y(), v.x());
    return a < 0.0 ? a + kTwoPi : a;
}

// The longest circular run of windows with the best gain: its first window and length.
std::pair<int, int> LongestBestRun(const std::vector<int>& gain, int best) {
    const int n = static_cast<int>(gain.size());
    const auto k0 = std::find_if(gain.begin(), gain.end(), [&](int g) { return g != best; });
    if (k0 == gain.end()) return {0, n};
    const int start0 = static_cast<int>(k0 - gain.begin());
    int run_start = 0, run_len = 0, best_start = 0, best_len = 0;
    for (int i = 1; i <= n; ++i) {
        const int k = (start0 + i) % n;
        if (gain[k] == best) {
            if (run_len++ == 0) run_start = k;
        } else {
            if (run_len > best_len) std::tie(best_start, best_len) = std::pair{run_start, run_len};
            run_len = 0;
        }
    }
    return {best_start, best_len};
}

}  // namespace

RayFan MakeRayFan(const LaserConfig& laser) {
    RayFan fan;
    fan.num_rays = RaysPerTurn(laser);
    fan.window_rays = RaysPerWindow(laser);
    fan.step_rad = kTwoPi / fan.num_rays;
    fan.dir.resize(fan.num_rays);
    for (int k = 0; k < fan.num_rays; ++k) {
        fan.dir[k] = {std::cos(k * fan.step_rad), std::sin(k * fan.step_rad)};
    }
    return fan;
}

void CastFullTurn(const EdgeGrid& grid, const RayFan& fan, const Eigen::Vector2d& p,
                  double max_range_m, RayHits& out) {
    const int n = fan.num_rays;
    out.range_m.assign(n, std::numeric_limits<double>::infinity());
    out.edge.assign(n, -1);
    const double inv_step = 1.0 / fan.step_rad;
    const auto& edges = grid.Edges();
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(max_range_m);
    grid.ForEachEdgeIn(p - reach, p + reach, [&](std::size_t i) {
        Eigen::Vector2d va = edges[i].a - p, vb = edges[i].b - p;
        double cross = Cross(va, vb);
        if (std::abs(cross) <= 1e-12 * va.norm() * vb.norm()) return;
        if (geometry::DistanceToSegment(p, edges[i].a, edges[i].b) > max_range_m) return;
        if (cross < 0.0) {  // orient a -> b counter-clockwise as seen from p
            std::swap(va, vb);
            cross = -cross;
        }
        const double angle_a = AngleOf(va), angle_b = AngleOf(vb);
        const int k_a = static_cast<int>(std::ceil(angle_a * inv_step));
        int k_b = static_cast<int>(std::floor(angle_b * inv_step));
        if (angle_b < angle_a) k_b += n;  // the edge straddles phi = 0
        const Eigen::Vector2d d = vb - va;
        const bool seen = edges[i].label == geometry::EdgeLabel::kSeen;
        for (int k = k_a; k <= k_b; ++k) {
            const int kk = k % n;
            const double denom = Cross(fan.dir[kk], d);
            if (denom <= 0.0) continue;
            const double t = cross / denom;  // p + t u = a + s (b - a)
            double& best = out.range_m[kk];
            const double tol = 1e-9 * (1.0 + t);
            if (t < best - tol || (t <= best + tol && seen)) {
                best = t;
                out.edge[kk] = static_cast<std::int32_t>(i);
            }
        }
    });
    for (int k = 0; k < n; ++k) {
        if (out.range_m[k] > max_range_m) {
            out.range_m[k] = std::numeric_limits<double>::infinity();
            out.edge[k] = -1;
        }
    }
}

ViewRater::ViewRater(const EdgeGrid& grid, const LaserConfig& laser, RangeLimits range)
    : grid_(grid), fan_(MakeRayFan(laser)), range_(range) {}

void ViewRater::Classify(const Eigen::Vector2d& p) {
    CastFullTurn(grid_, fan_, p, range_.max_m, hits_);
    class_.assign(fan_.num_rays, kNothing);
    for (int k = 0; k < fan_.num_rays; ++k) {
        if (hits_.edge[k] < 0 || hits_.range_m[k] < range_.min_m) continue;
        const bool unseen = grid_.Edges()[hits_.edge[k]].label == geometry::EdgeLabel::kUnseen;
        class_[k] = unseen ? kUnseen : kSeen;
    }
}

int ViewRater::CountInWindow(int start, std::uint8_t ray_class) const {
    int count = 0;
    for (int j = 0; j < fan_.window_rays; ++j) {
        count += class_[(start + j) % fan_.num_rays] == ray_class;
    }
    return count;
}

ViewRating ViewRater::Rate(const Eigen::Vector2d& p) {
    Classify(p);
    const int n = fan_.num_rays, w = fan_.window_rays;
    // Eq. V(p): sliding window sums over the circular ray results, O(n).
    window_gain_.resize(n);
    int sum = CountInWindow(0, kUnseen);
    for (int k = 0; k < n; ++k) {
        window_gain_[k] = sum;
        sum += (class_[(k + w) % n] == kUnseen) - (class_[k] == kUnseen);
    }
    const int best = *std::max_element(window_gain_.begin(), window_gain_.end());
    const auto [run_start, run_len] = LongestBestRun(window_gain_, best);
    ViewRating rating;
    rating.gain_rays = best;
    rating.window_start = (run_start + (run_len - 1) / 2) % n;
    // theta = phi_max + pi/2 with phi_max the centre of the run of best windows.
    const double phi_max = (run_start + 0.5 * (run_len - 1)) * fan_.step_rad;
    rating.heading_rad = geometry::WrapToPi(phi_max + 0.5 * std::numbers::pi);
    rating.overlap_rays = CountInWindow(rating.window_start, kSeen);
    return rating;
}

ViewRating ViewRater::RateWindow(const Eigen::Vector2d& p, int window_start) {
    Classify(p);
    ViewRating rating;
    rating.window_start = ((window_start % fan_.num_rays) + fan_.num_rays) % fan_.num_rays;
    rating.gain_rays = CountInWindow(rating.window_start, kUnseen);
    rating.overlap_rays = CountInWindow(rating.window_start, kSeen);
    rating.heading_rad =
        geometry::WrapToPi(rating.window_start * fan_.step_rad + 0.5 * std::numbers::pi);
    return rating;
}

}  // namespace ariadne::planning
