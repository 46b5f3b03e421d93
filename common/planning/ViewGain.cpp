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

// atan2 in [0, 2 pi) to within 0.005 rad: only a first guess of a ray index, which the exact
// side tests below then correct.
double RoughAngle(const Eigen::Vector2d& v) {
    const double ax = std::abs(v.x()), ay = std::abs(v.y());
    const double r = std::min(ax, ay) / std::max(std::max(ax, ay), 1e-300);
    double a = r * (0.25 * std::numbers::pi + 0.273 * (1.0 - r));  // atan(r), r in [0, 1]
    if (ay > ax) a = 0.5 * std::numbers::pi - a;
    if (v.x() < 0.0) a = std::numbers::pi - a;
    if (v.y() < 0.0) a = kTwoPi - a;
    return a;
}

// The first ray k (counting up from `guess`, indices unwrapped) with cross(v, dir_k) >= 0, i.e.
// on or counter-clockwise of v within a half turn. Exact: neighbouring edges test their shared
// vertex with the same, exactly negated cross products, so no ray slips between them.
int FirstRayFrom(const RayFan& fan, const Eigen::Vector2d& v, int guess) {
    const int n = fan.num_rays;
    const auto at = [&](int k) { return fan.dir[((k % n) + n) % n]; };
    for (int step = 0; step < n && Cross(v, at(guess)) < 0.0; ++step) ++guess;
    for (int step = 0; step < n && Cross(v, at(guess - 1)) >= 0.0; ++step) --guess;
    return guess;
}

// The last ray k with cross(dir_k, v) >= 0: on or clockwise of v within a half turn.
int LastRayTo(const RayFan& fan, const Eigen::Vector2d& v, int guess) {
    const int n = fan.num_rays;
    const auto at = [&](int k) { return fan.dir[((k % n) + n) % n]; };
    for (int step = 0; step < n && Cross(at(guess), v) < 0.0; ++step) --guess;
    for (int step = 0; step < n && Cross(at(guess + 1), v) >= 0.0; ++step) ++guess;
    return guess;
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
    const double max_sq = max_range_m * max_range_m;
    grid.ForEachEdgeIn(p - reach, p + reach, [&](std::size_t i) {
        Eigen::Vector2d va = edges[i].a - p, vb = edges[i].b - p;
        double cross = Cross(va, vb);
        if (cross * cross <= 1e-24 * va.squaredNorm() * vb.squaredNorm()) return;  // edge-on
        const Eigen::Vector2d d = vb - va;
        const double along = std::clamp(-va.dot(d) / d.squaredNorm(), 0.0, 1.0);
        if ((va + along * d).squaredNorm() > max_sq) return;
        if (cross < 0.0) {  // orient a -> b counter-clockwise as seen from p
            std::swap(va, vb);
            cross = -cross;
        }
        const int k_a =
            FirstRayFrom(fan, va, static_cast<int>(std::ceil(RoughAngle(va) * inv_step)));
        int k_b = LastRayTo(fan, vb, static_cast<int>(std::floor(RoughAngle(vb) * inv_step)));
        if (k_b < k_a) k_b += n;               // the edge straddles phi = 0
        if (k_b - k_a >= n / 2 + 1) k_b -= n;  // guesses a turn apart: the span is < pi
        const Eigen::Vector2d e = vb - va;
        const bool seen = edges[i].label == geometry::EdgeLabel::kSeen;
        for (int k = k_a; k <= k_b; ++k) {
            const int kk = ((k % n) + n) % n;
            const double denom = Cross(fan.dir[kk], e);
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
    // Cast to the overlap range: seen edges count there, unseen ones only within max_m.
    CastFullTurn(grid_, fan_, p, std::max(range_.max_m, range_.overlap_max_m), hits_);
    class_.assign(fan_.num_rays, kNothing);
    for (int k = 0; k < fan_.num_rays; ++k) {
        if (hits_.edge[k] < 0 || hits_.range_m[k] < range_.min_m) continue;
        const bool unseen = grid_.Edges()[hits_.edge[k]].label == geometry::EdgeLabel::kUnseen;
        if (unseen && hits_.range_m[k] > range_.max_m) continue;
        if (unseen && !exhausted_m_.empty() && NearExhausted(p + hits_.range_m[k] * fan_.dir[k])) {
            continue;
        }
        class_[k] = unseen ? kUnseen : kSeen;
    }
}

void ViewRater::SetExhausted(const std::vector<Eigen::Vector2d>& points_m, double radius_m) {
    exhausted_m_ = points_m;
    exhausted_radius_m_ = radius_m;
    std::sort(exhausted_m_.begin(), exhausted_m_.end(),
              [](const auto& a, const auto& b) { return a.x() < b.x(); });
}

// Sweep over the points whose x lies within the radius of q.x().
bool ViewRater::NearExhausted(const Eigen::Vector2d& q) const {
    const double r = exhausted_radius_m_;
    auto it = std::lower_bound(exhausted_m_.begin(), exhausted_m_.end(), q.x() - r,
                               [](const Eigen::Vector2d& a, double x) { return a.x() < x; });
    for (; it != exhausted_m_.end() && it->x() <= q.x() + r; ++it) {
        if ((*it - q).squaredNorm() <= r * r) return true;
    }
    return false;
}

std::vector<Eigen::Vector2d> ViewRater::GainPoints(const Eigen::Vector2d& p, int window_start) {
    Classify(p);
    std::vector<Eigen::Vector2d> out;
    const int start = ((window_start % fan_.num_rays) + fan_.num_rays) % fan_.num_rays;
    for (int j = 0; j < fan_.window_rays; ++j) {
        const int k = (start + j) % fan_.num_rays;
        if (class_[k] == kUnseen) out.push_back(p + hits_.range_m[k] * fan_.dir[k]);
    }
    return out;
}

int ViewRater::CountInWindow(int start, std::uint8_t ray_class) const {
    int count = 0;
    for (int j = 0; j < fan_.window_rays; ++j) {
        count += class_[(start + j) % fan_.num_rays] == ray_class;
    }
    return count;
}

ViewRating ViewRater::Rate(const Eigen::Vector2d& p, int min_overlap_rays) {
    Classify(p);
    const int n = fan_.num_rays, w = fan_.window_rays;
    // Eq. V(p): sliding window sums over the circular ray results, O(n).
    window_gain_.resize(n);
    window_overlap_.resize(n);
    int sum = CountInWindow(0, kUnseen), seen = CountInWindow(0, kSeen);
    bool any_overlaps = false;
    for (int k = 0; k < n; ++k) {
        window_gain_[k] = sum;
        window_overlap_[k] = seen;
        any_overlaps |= seen >= min_overlap_rays;
        sum += (class_[(k + w) % n] == kUnseen) - (class_[k] == kUnseen);
        seen += (class_[(k + w) % n] == kSeen) - (class_[k] == kSeen);
    }
    // Windows that cannot register do not compete (unless none can): V(p) = max over the rest.
    if (any_overlaps) {
        for (int k = 0; k < n; ++k) {
            if (window_overlap_[k] < min_overlap_rays) window_gain_[k] = -1;
        }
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
