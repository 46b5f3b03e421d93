#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "PlanningFixtures.hpp"
#include "planning/EdgeGrid.hpp"

namespace ariadne::planning {
namespace {

using geometry::EdgeLabel;

// A star-shaped room around c with three pillars, and a second, separate rectangular room.
std::vector<geometry::LabeledPolygon> TwoRooms(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> radius(3.0, 8.0);
    geometry::LabeledPolygon star;
    for (int i = 0; i < 30; ++i) {
        const double a = i * 2 * std::numbers::pi / 30;
        star.outer.vertices.push_back(radius(rng) * Eigen::Vector2d(std::cos(a), std::sin(a)));
        star.outer.labels.push_back(i % 3 ? EdgeLabel::kSeen : EdgeLabel::kUnseen);
    }
    star.holes.push_back(test::Rectangle(-1.0, -1.0, 0.2, 0.5, true));
    star.holes.push_back(test::MakeRing({{1.0, 1.0}, {1.5, 2.5}, {2.0, 1.0}}));  // clockwise
    geometry::LabeledPolygon annex;
    annex.outer = test::Rectangle(10.0, -2.0, 14.0, 3.0);
    return {star, annex};
}

bool BruteForceInside(const std::vector<geometry::LabeledPolygon>& polygons,
                      const Eigen::Vector2d& p) {
    for (const auto& polygon : polygons) {
        if (geometry::PointInPolygon(polygon, p)) return true;
    }
    return false;
}

TEST(EdgeGrid, ContainsMatchesPointInPolygonForEveryCellSize) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> x(-9.0, 15.0), y(-9.0, 9.0);
    for (int scene = 0; scene < 5; ++scene) {
        const auto polygons = TwoRooms(rng);
        for (const double cell : {0.0, 0.137, 0.9, 50.0}) {
            const EdgeGrid grid(SliceEdges(polygons), cell);
            for (int i = 0; i < 4000; ++i) {
                const Eigen::Vector2d p(x(rng), y(rng));
                ASSERT_EQ(grid.Contains(p), BruteForceInside(polygons, p))
                    << "cell " << cell << " p " << p.transpose();
            }
        }
    }
}

TEST(EdgeGrid, CellsWithoutEdgesAreClassifiedWhole) {
    std::mt19937_64 rng(5);
    const auto polygons = TwoRooms(rng);
    const EdgeGrid grid(SliceEdges(polygons), 0.25);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int inside = 0, outside = 0;
    for (int r = 0; r < grid.Rows(); ++r) {
        for (int c = 0; c < grid.Cols(); ++c) {
            const auto state = grid.CellState(c, r);
            if (state == EdgeGrid::Cell::kBoundary) continue;
            for (int k = 0; k < 5; ++k) {
                const Eigen::Vector2d p =
                    grid.Origin() + grid.CellSize() * Eigen::Vector2d(c + u(rng), r + u(rng));
                ASSERT_EQ(BruteForceInside(polygons, p), state == EdgeGrid::Cell::kInside);
            }
            (state == EdgeGrid::Cell::kInside ? inside : outside)++;
        }
    }
    EXPECT_GT(inside, 100);
    EXPECT_GT(outside, 100);
}

TEST(EdgeGrid, ProximityAndFootprintQueriesMatchBruteForce) {
    std::mt19937_64 rng(9);
    const auto polygons = TwoRooms(rng);
    const auto edges = SliceEdges(polygons);
    const EdgeGrid grid(edges);
    std::uniform_real_distribution<double> x(-9.0, 15.0), y(-9.0, 9.0), yaw(-3.0, 3.0),
        r(0.05, 1.5);
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector2d p(x(rng), y(rng));
        const double radius = r(rng);
        bool near = false;
        for (const auto& e : edges) near |= geometry::DistanceToSegment(p, e.a, e.b) < radius;
        ASSERT_EQ(grid.AnyEdgeWithin(p, radius), near);

        geometry::OrientedBox box = test::Box(p.x(), p.y(), 2 * radius, radius, yaw(rng));
        bool hits = false;
        for (const auto& e : edges) hits |= geometry::FootprintIntersectsSegment(box, e.a, e.b);
        ASSERT_EQ(grid.AnyEdgeIntersects(box), hits);
    }
}

TEST(EdgeGrid, BoxQueryVisitsEveryNearbyEdgeOnce) {
    std::mt19937_64 rng(13);
    const auto polygons = TwoRooms(rng);
    const auto edges = SliceEdges(polygons);
    const EdgeGrid grid(edges, 0.5);
    const Eigen::Vector2d lo(-2.0, -3.0), hi(4.0, 1.0);
    std::vector<int> visits(edges.size(), 0);
    grid.ForEachEdgeIn(lo, hi, [&](std::size_t i) { ++visits[i]; });
    for (std::size_t i = 0; i < edges.size(); ++i) {
        EXPECT_LE(visits[i], 1);
        const geometry::OrientedBox query = test::Box(1.0, -1.0, 6.0, 4.0);
        if (geometry::FootprintIntersectsSegment(query, edges[i].a, edges[i].b)) {
            EXPECT_EQ(visits[i], 1) << "edge " << i << " crosses the box but was not visited";
        }
    }
}

TEST(EdgeGrid, EmptyGridContainsNothing) {
    const EdgeGrid grid({});
    EXPECT_FALSE(grid.Contains({0.5, 0.5}));
    EXPECT_FALSE(grid.AnyEdgeWithin({0.5, 0.5}, 10.0));
}

}  // namespace
}  // namespace ariadne::planning
