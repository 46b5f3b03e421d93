// Passes: how RouteField drives a narrow run of its raw route (docs/algorithms.md, "Passes").
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "planning/RobotFootprint.hpp"
#include "planning/Router.hpp"

namespace ariadne::planning {
namespace {

constexpr double kEndStepM = 0.05;        // step along the centre line for entry and exit, m
constexpr std::size_t kMaxPassTries = 4;  // narrow points of one run tried for a pass
constexpr std::size_t kMinimumCells =
    3;  // a local clearance minimum: over this many cells either side
constexpr std::size_t kDirectionCells =
    5;  // the route's direction at a cell: this many either side

// The raw index in [lo, hi] whose cell centre is nearest to p.
template <typename CenterFn>
std::size_t NearestIndex(const std::vector<int>& cells, std::size_t lo, std::size_t hi,
                         const Eigen::Vector2d& p, CenterFn&& center) {
    std::size_t best = lo;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t j = lo; j <= hi; ++j) {
        const double d = (center(cells[j]) - p).squaredNorm();
        if (d < best_d) best_d = d, best = j;
    }
    return best;
}

}  // namespace

double RouteField::ClearanceAt(const Eigen::Vector2d& p, double max_m) const {
    const auto nearest = Nearest(p, max_m);
    return nearest ? nearest->distance_m : max_m;
}

// The first point along the centre line from centre_m in `direction` (unit) that leaves room
// to turn with pass_turn_room_m to spare, reached by a clear line; none within
// max_pass_approach_m.
std::optional<Eigen::Vector2d> RouteField::PassEnd(const Eigen::Vector2d& centre_m,
                                                   const Eigen::Vector2d& direction) const {
    const double room = CircumscribedClearance(robot_) + config_.pass_turn_room_m;
    for (double d = kEndStepM; d <= config_.max_pass_approach_m + 1e-9; d += kEndStepM) {
        const Eigen::Vector2d p = centre_m + d * direction;
        if (!LineClear(centre_m, p, 0.0f)) return std::nullopt;
        if (ClearanceAt(p, room) >= room && grid_->Contains(p)) return p;
    }
    return std::nullopt;
}

// The pass through the narrow raw run [first, last] (cells without room to turn): its local
// clearance minima (no cell within kMinimumCells either side is narrower) are tried narrowest
// first, at most kMaxPassTries of them, since a run may join two passages (a gap beside an
// object, then a door) that no one line passes. A pass must lie ahead of where the route goes
// on from (resume): its entry's nearest raw cell after resume, unless the route starts there.
std::optional<RouteField::Pass> RouteField::PassThrough(const std::vector<int>& cells,
                                                        std::size_t first, std::size_t last,
                                                        std::size_t resume) const {
    std::vector<std::size_t> minima;
    for (std::size_t j = first; j <= last; ++j) {
        const std::size_t lo = j >= first + kMinimumCells ? j - kMinimumCells : first;
        const std::size_t hi = std::min(last, j + kMinimumCells);
        bool minimum = true;
        for (std::size_t i = lo; i <= hi && minimum; ++i) {
            minimum = clearance_m_[cells[i]] > clearance_m_[cells[j]] ||
                      (clearance_m_[cells[i]] == clearance_m_[cells[j]] && i >= j);
        }
        if (minimum && j > resume) minima.push_back(j);
    }
    std::stable_sort(minima.begin(), minima.end(), [&](std::size_t a, std::size_t b) {
        return clearance_m_[cells[a]] < clearance_m_[cells[b]];
    });
    if (minima.size() > kMaxPassTries) minima.resize(kMaxPassTries);
    for (const std::size_t k : minima) {
        auto pass = PassAt(cells, k, resume);
        if (pass && (pass->before > resume || resume == 0)) return pass;
    }
    return std::nullopt;
}

// The pass through raw cell k: the nearest obstacle point on one side and the nearest on the
// other side span the passage; its centre is their midpoint and its centre line runs across
// them, oriented along the route there. Done twice, the second time from the first centre, so
// that a cell near one jamb's corner does not tilt the line.
std::optional<RouteField::Pass> RouteField::PassAt(const std::vector<int>& cells, std::size_t k,
                                                   std::size_t resume) const {
    const double reach = CircumscribedClearance(robot_) + config_.pass_turn_room_m + res_m_;
    Eigen::Vector2d centre = CenterOf(cells[k]), normal;
    for (int round = 0; round < 2; ++round) {
        const auto one = Nearest(centre, reach);
        if (!one || one->distance_m <= 0.0) return std::nullopt;
        const auto other = Nearest(centre, 2.0 * reach, HalfPlane{centre, one->point_m - centre});
        if (!other) return std::nullopt;
        const Eigen::Vector2d span = one->point_m - other->point_m;
        if (span.norm() < 2.0 * InscribedClearance(robot_)) return std::nullopt;
        centre = 0.5 * (one->point_m + other->point_m);
        normal = span.normalized();
    }
    const std::size_t last = cells.size() - 1;
    const Eigen::Vector2d route_dir =
        CenterOf(cells[std::min(last, k + kDirectionCells)]) -
        CenterOf(cells[k >= kDirectionCells ? k - kDirectionCells : 0]);
    Eigen::Vector2d along(-normal.y(), normal.x());
    if (along.dot(route_dir) < 0.0) along = -along;
    const auto entry = PassEnd(centre, -along);
    const auto exit = PassEnd(centre, along);
    if (!entry || !exit) return std::nullopt;
    const auto center_of = [this](int cell) { return CenterOf(cell); };
    return Pass{*entry, *exit, NearestIndex(cells, resume, k - 1, *entry, center_of),
                NearestIndex(cells, k + 1, last, *exit, center_of)};
}

// The route pulled as in Pull, with every narrow run that admits a pass driven as one: pulled
// to the pass's entry, straight to its exit, pulled on from there.
std::vector<Eigen::Vector2d> RouteField::PullWithPasses(const std::vector<int>& cells,
                                                        const Eigen::Vector2d& goal_m) const {
    const float turning = static_cast<float>(CircumscribedClearance(robot_));
    const std::size_t last = cells.size() - 1;
    std::vector<Eigen::Vector2d> points{start_m_};
    std::size_t resume = 0;  // raw index the route goes on from
    Eigen::Vector2d from = start_m_;
    for (std::size_t j = 1; j < last; ++j) {
        if (clearance_m_[cells[j]] >= turning || clearance_m_[cells[j - 1]] < turning) continue;
        std::size_t end = j;  // the narrow run [j, end]
        while (end + 1 <= last && clearance_m_[cells[end + 1]] < turning) ++end;
        if (end >= last) break;  // the goal lies in the narrow part: no room to leave it
        const std::optional<Pass> pass = PassThrough(cells, j, end, resume);
        const auto at = [&](std::size_t k) {
            return k == resume ? from : (k == last ? goal_m : CenterOf(cells[k]));
        };
        if (pass && LineClear(at(pass->before), pass->entry_m, 0.0f) &&
            LineClear(pass->exit_m, at(pass->after), 0.0f)) {
            const std::vector<Eigen::Vector2d> to_entry =
                Pull(cells, resume, pass->before, from, pass->entry_m);
            points.insert(points.end(), to_entry.begin() + 1, to_entry.end());
            points.push_back(pass->exit_m);
            resume = pass->after;
            from = pass->exit_m;
        }
        j = end;
    }
    const std::vector<Eigen::Vector2d> rest = Pull(cells, resume, last, from, goal_m);
    points.insert(points.end(), rest.begin() + 1, rest.end());
    return points;
}

}  // namespace ariadne::planning
