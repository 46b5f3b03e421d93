#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "PlanningFixtures.hpp"
#include "geometry/Angles.hpp"
#include "planning/ViewGain.hpp"

namespace ariadne::planning {
namespace {

using geometry::DegToRad;
using geometry::EdgeLabel;

EdgeGrid GridOf(const std::vector<geometry::LabeledPolygon>& polygons) {
    return EdgeGrid(SliceEdges(polygons));
}

// Rays k whose direction k * step lies in the interval from angle_lo to angle_hi (deg, lo < hi).
int RaysBetween(double angle_lo_deg, double angle_hi_deg, double step_deg) {
    return static_cast<int>(std::floor(angle_hi_deg / step_deg) -
                            std::ceil(angle_lo_deg / step_deg)) +
           1;
}

// From p inside RoomWithUnseenGap(3, 7), the unseen edge spans these directions (deg).
std::pair<double, double> GapAngles(const Eigen::Vector2d& p) {
    return {geometry::RadToDeg(std::atan2(10.0 - p.y(), 7.0 - p.x())),
            geometry::RadToDeg(std::atan2(10.0 - p.y(), 3.0 - p.x()))};
}

TEST(ViewGain, OneUnseenEdgeGivesTheAnalyticRayCountAndHeading) {
    const auto grid = GridOf({test::RoomWithUnseenGap()});
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coord(1.0, 9.0);
    for (const double step_deg : {1.0, 0.5, 0.25}) {
        LaserConfig laser;
        laser.angular_step_deg = step_deg;
        ViewRater rater(grid, laser, {0.5, 15.0});
        for (int trial = 0; trial < 50; ++trial) {
            const Eigen::Vector2d p(coord(rng), coord(rng));
            const auto [lo_deg, hi_deg] = GapAngles(p);
            const double first = std::ceil(lo_deg / step_deg), last = std::floor(hi_deg / step_deg);
            const ViewRating rating = rater.Rate(p);
            EXPECT_EQ(rating.gain_rays, RaysBetween(lo_deg, hi_deg, step_deg)) << p.transpose();
            // Ties are broken at the centre of the best windows: theta bisects the first and last
            // ray on the unseen edge, i.e. phi_max = theta - 90 deg is the window's start.
            const double theta_deg = 0.5 * (first + last) * step_deg;
            EXPECT_NEAR(geometry::RadToDeg(rating.heading_rad), theta_deg, 1e-9) << p.transpose();
            EXPECT_EQ(rating.overlap_rays, rater.Fan().window_rays - rating.gain_rays);
        }
    }
}

TEST(ViewGain, WindowConventionRayIndexAndHeading) {
    const auto grid = GridOf({test::RoomWithUnseenGap()});
    ViewRater rater(grid, LaserConfig{}, {0.5, 15.0});
    EXPECT_EQ(rater.Fan().num_rays, 360);
    EXPECT_EQ(rater.Fan().window_rays, 181);
    EXPECT_NEAR(rater.Fan().dir[90].y(), 1.0, 1e-15);  // ray k points at k degrees
    // From (5, 5) the gap spans 68.2..111.8 deg: rays 69..111, windows starting at -69..-1
    // (mod 360) all hold them; the centre window starts at 0, so theta = 90 deg.
    const ViewRating rating = rater.Rate({5.0, 5.0});
    EXPECT_EQ(rating.gain_rays, 43);
    EXPECT_EQ(rating.window_start, 0);
    EXPECT_NEAR(rating.heading_rad, std::numbers::pi / 2, 1e-12);
    // A window that looks away from the gap sees none of it.
    EXPECT_EQ(rater.RateWindow({5.0, 5.0}, 180).gain_rays, 0);
    EXPECT_EQ(rater.RateWindow({5.0, 5.0}, 180).overlap_rays, 181);
}

TEST(ViewGain, RangeLimitsDropFarHits) {
    const auto grid = GridOf({test::RoomWithUnseenGap()});
    const Eigen::Vector2d p(5.0, 2.0);  // 8 m below the gap
    const double max_range = 8.5;
    ViewRater rater(grid, LaserConfig{}, {0.5, max_range});
    // Ray at phi hits y = 10 at range 8 / sin(phi): within range when sin(phi) >= 8 / 8.5.
    const double phi_min = geometry::RadToDeg(std::asin(8.0 / max_range));
    const auto [lo, hi] = GapAngles(p);
    const double from = std::max(lo, phi_min), to = std::min(hi, 180.0 - phi_min);
    EXPECT_EQ(rater.Rate(p).gain_rays, RaysBetween(from, to, 1.0));
    // With a minimum range of 8.5 m exactly the other rays on the gap count.
    ViewRater far_only(grid, LaserConfig{}, {max_range, 15.0});
    EXPECT_EQ(far_only.Rate(p).gain_rays, RaysBetween(lo, hi, 1.0) - RaysBetween(from, to, 1.0));
}

// Overlap (rays on seen edges) counts out to the overlap range, gain only to max_m: from
// (4, 2) the window facing south sees walls 2 to 6.3 m away; with a 5 m laser but a 15 m
// overlap range all 181 rays overlap, while the gain (the gap, 8 m away) is the same.
TEST(ViewGain, OverlapCountsSeenEdgesBeyondTheGainRange) {
    const auto grid = GridOf({test::RoomWithUnseenGap()});
    const Eigen::Vector2d p(4.0, 2.0);
    ViewRater gain_range_only(grid, LaserConfig{}, {0.5, 5.0});
    ViewRater with_overlap(grid, LaserConfig{}, {0.5, 5.0, 15.0});
    const ViewRating a = gain_range_only.RateWindow(p, 180);
    const ViewRating b = with_overlap.RateWindow(p, 180);
    EXPECT_EQ(b.overlap_rays, RaysPerWindow(LaserConfig{}));
    EXPECT_LT(a.overlap_rays, b.overlap_rays);
    EXPECT_EQ(a.gain_rays, b.gain_rays);
    // The gap 8 m away is beyond the 5 m gain range either way.
    EXPECT_EQ(with_overlap.Rate(p).gain_rays, 0);
    EXPECT_EQ(RangeForHeight(PlanningConfig{}, 0.5).overlap_max_m, 30.0);
}

// Right behind a first scan's fan the best half turn sees nearly only unseen edges: the
// window must turn until enough of it lands on seen walls to register, giving up some gain,
// instead of the view being refused for its best window's overlap.
TEST(ViewGain, TheBestWindowThatStillOverlapsIsChosen) {
    // 10 x 10 room, its left wall unseen; from (1, 5) the left-facing window is almost all gap.
    geometry::LabeledPolygon room;
    room.outer = test::Rectangle(0, 0, 10, 10);
    room.outer.labels[3] = EdgeLabel::kUnseen;  // (0, 10) -> (0, 0)
    const auto grid = GridOf({room});
    ViewRater rater(grid, LaserConfig{}, {0.5, 15.0});
    const Eigen::Vector2d p(1.0, 5.0);
    const ViewRating free = rater.Rate(p);
    const ViewRating needs_overlap = rater.Rate(p, 60);
    EXPECT_LT(free.overlap_rays, 60);
    EXPECT_GE(needs_overlap.overlap_rays, 60);
    EXPECT_LT(needs_overlap.gain_rays, free.gain_rays);
    EXPECT_GT(needs_overlap.gain_rays, 0);
    // The gain is then the best of the windows with enough overlap.
    int best = 0;
    for (int k = 0; k < rater.Fan().num_rays; ++k) {
        const ViewRating r = rater.RateWindow(p, k);
        if (r.overlap_rays >= 60) best = std::max(best, r.gain_rays);
    }
    EXPECT_EQ(needs_overlap.gain_rays, best);
    // No window with 400 rays exists: the unconstrained best comes back.
    EXPECT_EQ(rater.Rate(p, 400).gain_rays, free.gain_rays);
}

TEST(ViewGain, PillarShadowsPartOfTheGap) {
    auto room = test::RoomWithUnseenGap();
    // A 1 m pillar centred straight above p: it hides directions 90 +- atan(0.5 / 2.5) deg.
    room.holes.push_back(test::Rectangle(4.5, 7.5, 5.5, 8.5, /*clockwise=*/true));
    const auto grid = GridOf({room});
    ViewRater rater(grid, LaserConfig{}, {0.5, 15.0});
    const double half = geometry::RadToDeg(std::atan2(0.5, 2.5));
    const int hidden = RaysBetween(90.0 - half, 90.0 + half, 1.0);
    const ViewRating rating = rater.Rate({5.0, 5.0});
    EXPECT_EQ(rating.gain_rays, 43 - hidden);
}

// Reference: every ray against every edge.
std::pair<double, bool> BruteForceRay(const std::vector<geometry::LabeledSegment>& edges,
                                      const Eigen::Vector2d& p, const Eigen::Vector2d& u) {
    double best = std::numeric_limits<double>::infinity();
    bool unseen = false;
    for (const auto& e : edges) {
        const Eigen::Vector2d d = e.b - e.a, w = e.a - p;
        const double denom = u.x() * d.y() - u.y() * d.x();
        if (std::abs(denom) < 1e-15) continue;
        const double t = (w.x() * d.y() - w.y() * d.x()) / denom;
        const double s = (w.x() * u.y() - w.y() * u.x()) / denom;
        if (t > 0 && s >= 0 && s <= 1 && t < best) {
            best = t;
            unseen = e.label == EdgeLabel::kUnseen;
        }
    }
    return {best, unseen};
}

geometry::LabeledPolygon RandomStarRoom(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> radius(4.0, 12.0), jitter(-0.3, 0.3);
    std::bernoulli_distribution unseen(0.3);
    geometry::LabeledPolygon polygon;
    const int n = 40;
    for (int i = 0; i < n; ++i) {
        const double a = (i + 0.5 + jitter(rng)) * 2 * std::numbers::pi / n;
        polygon.outer.vertices.push_back(radius(rng) * Eigen::Vector2d(std::cos(a), std::sin(a)));
        polygon.outer.labels.push_back(unseen(rng) ? EdgeLabel::kUnseen : EdgeLabel::kSeen);
    }
    for (const auto& c :
         {Eigen::Vector2d(-2, -1), Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(2, -2)}) {
        polygon.holes.push_back(
            test::Rectangle(c.x() - 0.4, c.y() - 0.4, c.x() + 0.4, c.y() + 0.4, true));
    }
    return polygon;
}

TEST(ViewGain, AngularZBufferMatchesBruteForceRayCasting) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> coord(-3.5, 3.5);
    int compared = 0;
    for (int scene = 0; scene < 20; ++scene) {
        const std::vector<geometry::LabeledPolygon> polygons{RandomStarRoom(rng)};
        const auto edges = SliceEdges(polygons);
        const EdgeGrid grid(edges);
        const RayFan fan = MakeRayFan(LaserConfig{});
        RayHits hits;
        for (int trial = 0; trial < 10; ++trial) {
            const Eigen::Vector2d p(coord(rng), coord(rng));
            if (!geometry::PointInPolygon(polygons[0], p)) continue;
            CastFullTurn(grid, fan, p, 100.0, hits);
            for (int k = 0; k < fan.num_rays; ++k) {
                const auto [range, unseen] = BruteForceRay(edges, p, fan.dir[k]);
                ASSERT_GE(hits.edge[k], 0);
                EXPECT_NEAR(hits.range_m[k], range, 1e-9 * (1 + range));
                EXPECT_EQ(edges[hits.edge[k]].label == EdgeLabel::kUnseen, unseen);
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 20000);
}

TEST(ViewGain, EqualRangeOnASharedVertexCountsAsSeen) {
    // From (5, 5) ray 45 deg passes exactly through the corner (10, 10) joining a seen and an
    // unseen edge; the tie goes to the seen edge.
    geometry::LabeledPolygon room;
    room.outer = test::Rectangle(0, 0, 10, 10);
    room.outer.labels[2] = EdgeLabel::kUnseen;  // the top edge
    const auto grid = GridOf({room});
    const RayFan fan = MakeRayFan(LaserConfig{});
    RayHits hits;
    CastFullTurn(grid, fan, {5.0, 5.0}, 15.0, hits);
    EXPECT_EQ(grid.Edges()[hits.edge[45]].label, EdgeLabel::kSeen);
    EXPECT_EQ(grid.Edges()[hits.edge[46]].label, EdgeLabel::kUnseen);
    EXPECT_NEAR(hits.range_m[45], 5.0 * std::sqrt(2.0), 1e-9);
}

TEST(ViewGain, NoRaySlipsThroughAVertexLyingOnARay) {
    // A 72-gon around p whose vertices lie exactly on ray directions (every 5 deg), at
    // alternating radii; each ray must hit an edge at the right range.
    const Eigen::Vector2d p(0.3, -0.2);
    geometry::LabeledPolygon polygon;
    for (int k = 0; k < 72; ++k) {
        const double a = DegToRad(5.0 * k), r = k % 2 ? 4.0 : 6.0;
        polygon.outer.vertices.push_back(p + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
        polygon.outer.labels.push_back(k % 3 ? EdgeLabel::kSeen : EdgeLabel::kUnseen);
    }
    const EdgeGrid grid(SliceEdges({polygon}));
    for (const double step : {1.0, 0.5, 5.0}) {
        LaserConfig laser;
        laser.angular_step_deg = step;
        const RayFan fan = MakeRayFan(laser);
        RayHits hits;
        CastFullTurn(grid, fan, p, 15.0, hits);
        for (int k = 0; k < fan.num_rays; ++k) {
            ASSERT_GE(hits.edge[k], 0) << "ray " << k << " at step " << step << " slipped through";
            EXPECT_GE(hits.range_m[k], 4.0 * std::cos(DegToRad(2.5)) - 1e-9);
            EXPECT_LE(hits.range_m[k], 6.0 + 1e-9);
        }
    }
}

}  // namespace
}  // namespace ariadne::planning
