#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "ReferenceUnion.hpp"
#include "SyntheticScene.hpp"
#include "mapping/EdgeIndex.hpp"
#include "mapping/LabelRecovery.hpp"
#include "mapping/LabeledUnion.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/RingCheck.hpp"
#include "mapping/ScanPolygon.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
using geometry::EdgeLabel;
constexpr EdgeLabel S = EdgeLabel::kSeen;
constexpr EdgeLabel U = EdgeLabel::kUnseen;

/// Axis-aligned rectangle, CCW from the lower left; labels bottom, right, top, left.
geometry::LabeledPolygon Rect(double x0, double y0, double x1, double y1,
                              std::vector<EdgeLabel> labels = {S, S, S, S}) {
    geometry::LabeledPolygon p;
    p.outer.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    p.outer.labels = std::move(labels);
    return p;
}

double TotalArea(const UnionResult& r) {
    double a = 0.0;
    for (const auto& p : r.polygons) a += geometry::Area(p);
    return a;
}

double Length(const UnionResult& r, EdgeLabel label) {
    double l = 0.0;
    for (const auto& p : r.polygons) l += geometry::LabeledLength(p, label);
    return l;
}

void ExpectValid(const UnionResult& r) {
    for (const auto& p : r.polygons) {
        EXPECT_GT(geometry::SignedArea(p.outer.vertices), 0.0);
        EXPECT_TRUE(IsSimpleExact(p.outer.vertices));
        EXPECT_EQ(p.outer.labels.size(), p.outer.vertices.size());
        for (const auto& h : p.holes) {
            EXPECT_LT(geometry::SignedArea(h.vertices), 0.0);
            EXPECT_TRUE(IsSimpleExact(h.vertices));
            EXPECT_EQ(h.labels.size(), h.vertices.size());
        }
    }
}

TEST(LabeledUnion, ReversedKeepsEveryLabelOnItsEdge) {
    geometry::LabeledRing r{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {S, U, U, S}};
    const auto rev = Reversed(r);
    for (const auto& e : geometry::Edges(geometry::LabeledPolygon{r, {}})) {
        bool found = false;
        for (const auto& f : geometry::Edges(geometry::LabeledPolygon{rev, {}})) {
            if (f.a == e.b && f.b == e.a) found = (f.label == e.label);
        }
        EXPECT_TRUE(found);
    }
}

/// Relabelling splits an edge where its cover changes; an input edge starting a hair after the
/// result edge (1e-13 m, below the piece resolution) must not leave the first piece without its
/// start vertex (a crash once).
TEST(LabelRecovery, SplitsWhereTheCoverChanges) {
    const UnionConfig config;
    const EdgeIndex index({{{1e-13, 0}, {0.5, 0}, S},
                           {{0.5, 0}, {1, 0}, U},
                           {{1, 0}, {1, 1}, S},
                           {{1, 1}, {0, 1}, U},
                           {{0, 1}, {0, 0}, U}},
                          config.label_tolerance_m);
    const RelabeledRing r = RelabelRing({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, index, config);
    ASSERT_EQ(r.ring.vertices.size(), 5u);
    EXPECT_EQ(r.ring.vertices[0], Vector2d(0, 0));
    EXPECT_EQ(r.ring.vertices[1], Vector2d(0.5, 0));
    EXPECT_EQ(r.ring.labels, (std::vector<EdgeLabel>{S, U, S, U, U}));
    EXPECT_NEAR(r.stats.seen_m, 1.5, 1e-9);
    EXPECT_NEAR(r.stats.unseen_m, 2.5, 1e-9);
    EXPECT_NEAR(r.stats.uncovered_m, 0.0, 1e-9);
}

TEST(LabelRecovery, PartsOnNoInputEdgeAreUnseenAndCounted) {
    const UnionConfig config;
    const EdgeIndex index({{{0, 0}, {0.4, 0}, S}}, config.label_tolerance_m);
    const RelabeledRing r = RelabelRing({{0, 0}, {1, 0}, {1, 1}}, index, config);
    EXPECT_NEAR(r.stats.seen_m, 0.4, 1e-9);
    EXPECT_NEAR(r.stats.uncovered_m, 0.6 + 1.0 + std::sqrt(2.0), 1e-9);
}

TEST(LabeledUnion, EmptyInputGivesEmptyMap) {
    EXPECT_TRUE(LabeledUnion({}, UnionConfig{}).polygons.empty());
}

TEST(LabeledUnion, OneRectangleComesBackUnchanged) {
    const auto r = LabeledUnion({Rect(0, 0, 3, 2, {S, U, S, U})}, UnionConfig{});
    ASSERT_EQ(r.polygons.size(), 1u);
    EXPECT_NEAR(TotalArea(r), 6.0, 1e-9);
    EXPECT_NEAR(Length(r, S), 6.0, 1e-9);
    EXPECT_NEAR(Length(r, U), 4.0, 1e-9);
    EXPECT_NEAR(r.uncovered_length_m, 0.0, 1e-9);
}

TEST(LabeledUnion, WrongOrientationOfAnInputIsCorrected) {
    auto p = Rect(0, 0, 3, 2, {S, U, S, U});
    p.outer = Reversed(p.outer);
    const auto r = LabeledUnion({p}, UnionConfig{});
    ASSERT_EQ(r.polygons.size(), 1u);
    EXPECT_NEAR(TotalArea(r), 6.0, 1e-9);
    EXPECT_NEAR(Length(r, S), 6.0, 1e-9);
}

/// Inputs already oriented as the union needs are used as they are; others are copied and
/// corrected first. Either way the union is the same, vertex for vertex and label for label.
TEST(LabeledUnion, InputsNeedingCorrectionGiveTheSameUnionAsCorrectOnes) {
    auto a = Rect(0, 0, 3, 2, {S, U, S, U});
    a.holes.push_back(Reversed(Rect(0.5, 0.5, 1.0, 1.0, {U, S, U, S}).outer));  // CW
    const auto b = Rect(2, 1, 5, 3, {U, U, S, S});
    const auto correct = LabeledUnion({a, b}, UnionConfig{});
    auto turned = a;
    turned.outer = Reversed(a.outer);
    turned.holes.front() = Reversed(a.holes.front());
    auto degenerate = b;
    degenerate.outer.vertices.resize(2);
    for (const auto& inputs : {std::vector{turned, b}, std::vector{a, b, degenerate, b}}) {
        const auto r = LabeledUnion(inputs, UnionConfig{});
        ASSERT_EQ(r.polygons.size(), correct.polygons.size());
        for (std::size_t i = 0; i < r.polygons.size(); ++i) {
            EXPECT_EQ(r.polygons[i].outer.vertices, correct.polygons[i].outer.vertices);
            EXPECT_EQ(r.polygons[i].outer.labels, correct.polygons[i].outer.labels);
            ASSERT_EQ(r.polygons[i].holes.size(), correct.polygons[i].holes.size());
            for (std::size_t h = 0; h < r.polygons[i].holes.size(); ++h) {
                EXPECT_EQ(r.polygons[i].holes[h].vertices, correct.polygons[i].holes[h].vertices);
                EXPECT_EQ(r.polygons[i].holes[h].labels, correct.polygons[i].holes[h].labels);
            }
        }
    }
}

/// An unseen rectangle poking out of a seen square: the poking part stays unseen, the square's
/// edge inside the rectangle and the rectangle's edge inside the square vanish.
TEST(LabeledUnion, EdgesInsideTheOtherPolygonDisappear) {
    const auto r =
        LabeledUnion({Rect(0, 0, 2, 2), Rect(1, 0.5, 3, 1.5, {U, U, U, U})}, UnionConfig{});
    ASSERT_EQ(r.polygons.size(), 1u);
    ExpectValid(r);
    EXPECT_NEAR(TotalArea(r), 5.0, 1e-9);
    EXPECT_NEAR(Length(r, S), 7.0, 1e-9);
    EXPECT_NEAR(Length(r, U), 3.0, 1e-9);
}

TEST(LabeledUnion, SeenWinsOnASharedEdge) {
    const auto r = LabeledUnion({Rect(0, 0, 2, 2, {S, S, S, U}), Rect(0, 0, 1, 2)}, UnionConfig{});
    ASSERT_EQ(r.polygons.size(), 1u);
    EXPECT_NEAR(TotalArea(r), 4.0, 1e-9);
    EXPECT_NEAR(Length(r, S), 8.0, 1e-9);
    EXPECT_NEAR(Length(r, U), 0.0, 1e-9);
}

TEST(LabeledUnion, PartlyCoveredEdgeIsSplitWhereTheLabelChanges) {
    const auto r =
        LabeledUnion({Rect(0, 0, 4, 2, {S, S, S, U}), Rect(0, 0.5, 1, 1.5)}, UnionConfig{});
    ASSERT_EQ(r.polygons.size(), 1u);
    ExpectValid(r);
    EXPECT_NEAR(Length(r, S), 11.0, 1e-9);
    EXPECT_NEAR(Length(r, U), 1.0, 1e-9);
    int on_left = 0;
    for (const auto& v : r.polygons[0].outer.vertices) on_left += std::abs(v.x()) < 1e-9;
    EXPECT_EQ(on_left, 4);  // two corners and the two vertices where seen begins and ends
}

/// Four rooms around a pillar: the pillar survives as a hole whose walls are seen.
TEST(LabeledUnion, HoleAroundAPillarSurvives) {
    const auto r = LabeledUnion({Rect(0, 0, 3, 1, {U, U, S, U}), Rect(0, 2, 3, 3, {S, U, U, U}),
                                 Rect(0, 0, 1, 3, {U, S, U, U}), Rect(2, 0, 3, 3, {U, U, U, S})},
                                UnionConfig{});
    ASSERT_EQ(r.polygons.size(), 1u);
    ExpectValid(r);
    ASSERT_EQ(r.polygons[0].holes.size(), 1u);
    EXPECT_NEAR(TotalArea(r), 8.0, 1e-9);
    EXPECT_NEAR(geometry::LabeledLength(geometry::LabeledPolygon{r.polygons[0].holes[0], {}}, S),
                4.0, 1e-9);
    EXPECT_NEAR(Length(r, U), 12.0, 1e-9);
}

TEST(LabeledUnion, SliversAndTinyIslandsAreRemovedButPillarsStay) {
    // A 3 mm gap between two rooms closed at both ends: a sliver hole. A 4 cm pillar: a real hole.
    const std::vector<geometry::LabeledPolygon> rooms{Rect(0, 0, 2, 1), Rect(0, 1.003, 2, 2),
                                                      Rect(0, 0, 0.5, 2), Rect(1.5, 0, 2, 2)};
    UnionConfig config;
    const auto r = LabeledUnion(rooms, config);
    ASSERT_EQ(r.polygons.size(), 1u);
    EXPECT_TRUE(r.polygons[0].holes.empty());
    EXPECT_EQ(r.slivers_removed, 1u);
    EXPECT_NEAR(TotalArea(r), 4.0, 1e-9);

    auto with_pillar = Rect(0, 0, 2, 2);
    with_pillar.holes.push_back(Reversed(Rect(1, 1, 1.04, 1.04).outer));
    const auto island = Rect(5, 5, 5.03, 5.03);  // 9 cm^2 of free space alone: an artefact
    const auto p = LabeledUnion({with_pillar, island}, config);
    ASSERT_EQ(p.polygons.size(), 1u);
    EXPECT_EQ(p.polygons[0].holes.size(), 1u);
    EXPECT_NEAR(TotalArea(p), 4.0 - 0.0016, 1e-9);
}

/// Scan polygons of a real-looking room: the union is valid, at least as large as each input,
/// no larger than their sum, independent of the order of the inputs, and labels are kept: every
/// seen result edge lies on a seen input edge and every seen input edge on the boundary stays seen.
TEST(LabeledUnion, ScanPolygonsOfARoomUniteWithTheirLabels) {
    test::Scene scene;
    test::AddLoop(scene, {{0, 0}, {8, 0}, {8, 3}, {5, 3}, {5, 6}, {0, 6}});  // an L-shaped room
    test::AddPillar(scene, {2.5, 3.0}, {0.2, 0.2});
    std::mt19937 rng(21);
    std::vector<geometry::LabeledPolygon> scans;
    for (const auto& [x, y, yaw] : std::vector<std::array<double, 3>>{{1, 1, 0.6},
                                                                      {6.5, 1.5, 3.0},
                                                                      {1.5, 5, -1.0},
                                                                      {4, 1.5, 1.8},
                                                                      {3.5, 4.5, -2.5},
                                                                      {7, 2, 2.5}}) {
        const SliceViewpoint v{{x, y}, yaw, std::numbers::pi};
        const auto lines =
            DetectLines(test::SimulateSlice(scene, v, 361, 0.005, rng), LineDetectionConfig{});
        const auto polygon = BuildScanPolygon(lines.lines, v, PolygonConfig{});
        ASSERT_TRUE(polygon.valid) << polygon.reason;
        scans.push_back(polygon.polygon);
    }
    const UnionConfig config;
    const auto all = LabeledUnion(scans, config);
    ExpectValid(all);
    double sum = 0.0;
    for (const auto& s : scans) {
        EXPECT_GE(TotalArea(all), geometry::Area(s) - 1e-6);
        sum += geometry::Area(s);
    }
    EXPECT_LE(TotalArea(all), sum + 1e-6);
    EXPECT_LE(TotalArea(all), 39.0 - 0.16 + 0.5);  // the room's free area, plus line noise

    std::vector<std::size_t> order{0, 1, 2, 3, 4, 5};
    for (int shuffle = 0; shuffle < 5; ++shuffle) {
        std::shuffle(order.begin(), order.end(), rng);
        std::vector<geometry::LabeledPolygon> permuted;
        for (std::size_t i : order) permuted.push_back(scans[i]);
        EXPECT_NEAR(TotalArea(LabeledUnion(permuted, config)), TotalArea(all), 1e-6);
    }

    std::vector<geometry::LabeledSegment> input_edges, result_edges;
    for (const auto& s : scans) {
        for (const auto& e : geometry::Edges(s)) input_edges.push_back(e);
    }
    for (const auto& p : all.polygons) {
        for (const auto& e : geometry::Edges(p)) result_edges.push_back(e);
    }
    const double tol = 2.0 * config.label_tolerance_m;
    const auto on = [&](const Vector2d& x, const geometry::LabeledSegment& e) {
        return geometry::DistanceToSegment(x, e.a, e.b) <= tol;
    };
    for (const auto& r : result_edges) {
        if (r.label != S || (r.b - r.a).norm() < 4 * tol) continue;
        const Vector2d mid = 0.5 * (r.a + r.b);
        EXPECT_TRUE(std::any_of(input_edges.begin(), input_edges.end(),
                                [&](const auto& e) { return e.label == S && on(mid, e); }));
    }
    int checked = 0;
    for (const auto& e : input_edges) {
        if (e.label != S) continue;
        for (double t = 0.1; t < 1.0; t += 0.2) {
            const Vector2d x = e.a + t * (e.b - e.a);
            const auto hit =
                std::find_if(result_edges.begin(), result_edges.end(), [&](const auto& r) {
                    const Vector2d ur = (r.b - r.a).normalized(), ue = (e.b - e.a).normalized();
                    const bool parallel = std::abs(ur.x() * ue.y() - ur.y() * ue.x()) < 0.03;
                    return on(x, r) && parallel && (r.b - r.a).norm() > 4 * tol;
                });
            if (hit == result_edges.end()) continue;  // inside the union now
            EXPECT_EQ(hit->label, S);
            ++checked;
        }
    }
    EXPECT_GT(checked, 50);
}

/// Maps of a hall wider than tall (pillars and boxes), each the union of 25 random scans.
std::vector<geometry::LabeledPolygon> WideHallMaps(std::mt19937& rng, int maps) {
    test::Scene scene;
    test::AddLoop(scene, {{0, 0}, {24, 0}, {24, 16}, {0, 16}});
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double x = 3; x < 24; x += 3) {
        for (double y = 3; y < 16; y += 3)
            test::AddPillar(scene, {x, y}, {0.1 + 0.2 * u(rng), 0.1 + 0.2 * u(rng)});
    }
    for (int i = 0; i < 40; ++i)
        test::AddPillar(scene, {1 + 22 * u(rng), 1 + 14 * u(rng)},
                        {0.05 + 0.2 * u(rng), 0.05 + 0.2 * u(rng)});
    std::vector<geometry::LabeledPolygon> out;
    for (int m = 0; m < maps; ++m) {
        std::vector<geometry::LabeledPolygon> scans;
        for (int k = 0; k < 25; ++k) {
            const SliceViewpoint v{
                {1 + 22 * u(rng), 1 + 14 * u(rng)}, 6.3 * u(rng), std::numbers::pi};
            const auto lines =
                DetectLines(test::SimulateSlice(scene, v, 361, 0.005, rng), LineDetectionConfig{});
            const auto polygon = BuildScanPolygon(lines.lines, v, PolygonConfig{});
            if (polygon.valid) scans.push_back(polygon.polygon);
        }
        for (auto& p : LabeledUnion(scans, UnionConfig{}).polygons) out.push_back(std::move(p));
    }
    return out;
}

std::size_t HoleCount(const UnionResult& r) {
    std::size_t n = 0;
    for (const auto& p : r.polygons) n += p.holes.size();
    return n;
}

/// The turned sweep gives the plain sweep's union: Clipper rounds crossings to the grid in the
/// turned frame, so a crossing vertex may move by one unit (0.1 mm), which bounds the area
/// difference by the perimeter times 1e-4 m; rings, slivers and label lengths must agree.
void ExpectSameUnion(const UnionResult& turned, const UnionResult& plain,
                     const UnionConfig& c = UnionConfig{}) {
    ExpectValid(turned);
    EXPECT_EQ(turned.polygons.size(), plain.polygons.size());
    EXPECT_EQ(HoleCount(turned), HoleCount(plain));
    const double perimeter = plain.seen_length_m + plain.unseen_length_m;
    EXPECT_NEAR(turned.area_m2, plain.area_m2, perimeter * 1e-4);
    EXPECT_NEAR(turned.seen_length_m, plain.seen_length_m, 0.01);
    EXPECT_NEAR(turned.unseen_length_m, plain.unseen_length_m, 0.01);
    EXPECT_EQ(turned.slivers_removed, plain.slivers_removed);
    // Same place: every vertex of each lies on the other's boundary. CleanPolygon's choice of
    // vertices depends on where Clipper starts a ring, so the bound is the cleaning distance plus
    // two grid units.
    const double bound = c.clean_distance_m + 2.0 / c.scale_per_m;
    const auto all_edges = [](const UnionResult& r) {
        std::vector<geometry::LabeledSegment> edges;
        for (const auto& p : r.polygons) {
            for (const auto& e : geometry::Edges(p)) edges.push_back(e);
        }
        return edges;
    };
    const auto off_boundary = [&](const UnionResult& from, const UnionResult& to) {
        const EdgeIndex index(all_edges(to), 1e-3);
        std::vector<std::size_t> near;
        double worst = 0.0;
        for (const auto& e : all_edges(from)) {
            index.Near(e.a, e.a, near);
            double d = std::numeric_limits<double>::infinity();
            for (std::size_t k : near) {
                d = std::min(
                    d, geometry::DistanceToSegment(e.a, index.edges()[k].a, index.edges()[k].b));
            }
            worst = std::max(worst, d);
        }
        return worst;
    };
    EXPECT_LE(off_boundary(turned, plain), bound);
    EXPECT_LE(off_boundary(plain, turned), bound);
}

TEST(LabeledUnion, TurnedSweepGivesTheSameUnionOnHallMaps) {
    std::mt19937 rng(31);
    UnionConfig plain;
    plain.sweep_along_longer_side = false;
    for (int round = 0; round < 3; ++round) {
        const auto maps = WideHallMaps(rng, 2);
        const UnionResult a = LabeledUnion(maps, UnionConfig{});
        const UnionResult b = LabeledUnion(maps, plain);
        EXPECT_TRUE(a.sweep_turned);
        EXPECT_FALSE(b.sweep_turned);
        EXPECT_GT(HoleCount(a), 5u);
        ExpectSameUnion(a, b);
    }
}

/// Random rounds: overlapping labelled rectangles with rectangular holes, wide and tall sets.
TEST(LabeledUnion, TurnedSweepGivesTheSameUnionOnRandomRectangles) {
    std::mt19937 rng(32);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    UnionConfig plain;
    plain.sweep_along_longer_side = false;
    int turned = 0;
    for (int round = 0; round < 40; ++round) {
        const double w = round % 2 == 0 ? 30.0 : 8.0, h = round % 2 == 0 ? 8.0 : 30.0;
        std::vector<geometry::LabeledPolygon> inputs;
        for (int k = 0; k < 12; ++k) {
            const double x = w * u(rng), y = h * u(rng);
            const double dx = 0.5 + 4 * u(rng), dy = 0.5 + 4 * u(rng);
            auto p = Rect(x, y, x + dx, y + dy,
                          {u(rng) < 0.5 ? S : U, u(rng) < 0.5 ? S : U, u(rng) < 0.5 ? S : U,
                           u(rng) < 0.5 ? S : U});
            if (dx > 1.0 && dy > 1.0) {  // a pillar inside, CW
                const double cx = x + dx * (0.3 + 0.4 * u(rng)), cy = y + dy * (0.3 + 0.4 * u(rng));
                const double r = 0.05 + 0.15 * u(rng);
                p.holes.push_back(
                    {{{cx - r, cy - r}, {cx - r, cy + r}, {cx + r, cy + r}, {cx + r, cy - r}},
                     {S, S, S, S}});
            }
            inputs.push_back(std::move(p));
        }
        const UnionResult a = LabeledUnion(inputs, UnionConfig{});
        const UnionResult b = LabeledUnion(inputs, plain);
        turned += a.sweep_turned;
        EXPECT_EQ(a.sweep_turned, round % 2 == 0) << round;
        ExpectSameUnion(a, b);
    }
    EXPECT_EQ(turned, 20);
}

/// Hole pieces give the reference union on maps of a hall full of pillars, built from different
/// scans.
TEST(LabeledUnion, HolePiecesGiveTheReferenceUnionOnPillarHalls) {
    test::Scene scene;
    test::AddLoop(scene, {{0, 0}, {24, 0}, {24, 16}, {0, 16}});
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double x = 3; x < 24; x += 3) {
        for (double y = 3; y < 16; y += 3)
            test::AddPillar(scene, {x, y}, {0.1 + 0.2 * u(rng), 0.1 + 0.2 * u(rng)});
    }
    const UnionConfig config;
    for (int round = 0; round < 3; ++round) {
        std::vector<geometry::LabeledPolygon> maps;
        for (int m = 0; m < 2; ++m) {
            std::vector<geometry::LabeledPolygon> scans;
            for (int k = 0; k < 25; ++k) {
                const SliceViewpoint v{
                    {1 + 22 * u(rng), 1 + 14 * u(rng)}, 6.3 * u(rng), std::numbers::pi};
                const auto lines = DetectLines(test::SimulateSlice(scene, v, 361, 0.005, rng),
                                               LineDetectionConfig{});
                const auto polygon = BuildScanPolygon(lines.lines, v, PolygonConfig{});
                if (polygon.valid) scans.push_back(polygon.polygon);
            }
            for (auto& p : LabeledUnion(scans, config).polygons) maps.push_back(std::move(p));
        }
        const auto a = LabeledUnion(maps, config);
        const auto b = test::ReferenceUnion(maps, config);
        ExpectValid(a);
        EXPECT_GT(a.pieces_clipped, 0u);
        EXPECT_EQ(a.holes_unplaced, 0u);
        EXPECT_NEAR(TotalArea(a), TotalArea(b), 1e-6 * TotalArea(b));
        EXPECT_NEAR(Length(a, S), Length(b, S), 0.01);
        EXPECT_EQ(HoleCount(a), HoleCount(b));
        EXPECT_GT(HoleCount(a), 5u);
    }
}

/// Without Clipper's CleanPolygon, whose choice of vertices depends on where a ring starts.
UnionConfig Uncleaned() {
    UnionConfig c;
    c.clean_distance_m = 0.0;
    return c;
}

/// Hole pieces against the reference union. Without cleaning, everything must agree as for the
/// turned sweep (crossings rounded in another frame: two grid units). CleanPolygon's choice of
/// vertices depends on where Clipper starts a ring, and cleaning a piece apart starts it elsewhere
/// than in one sweep; removals can follow one another along a ring, so with cleaning only the
/// counts, the area and the labels (by brute force) are compared.
void ExpectReferenceUnion(const UnionResult& pieces, const UnionResult& reference,
                          const std::vector<geometry::LabeledPolygon>& inputs, const UnionConfig& c,
                          double mislabelled_allowed_m = 0.0) {
    EXPECT_EQ(pieces.holes_unplaced, 0u);
    EXPECT_LE(test::MislabelledLength(pieces, inputs, c), mislabelled_allowed_m);
    if (c.clean_distance_m <= 0.0) {
        ExpectSameUnion(pieces, reference, c);
        return;
    }
    ExpectValid(pieces);
    EXPECT_EQ(pieces.polygons.size(), reference.polygons.size());
    EXPECT_EQ(HoleCount(pieces), HoleCount(reference));
    EXPECT_EQ(pieces.slivers_removed, reference.slivers_removed);
    const double perimeter = reference.seen_length_m + reference.unseen_length_m;
    EXPECT_NEAR(pieces.area_m2, reference.area_m2, perimeter * 1e-4);
}

/// Hole pieces give the reference union (one sweep over every ring) on hall maps of pillars and
/// boxes: every hole is resolved against the rings that reach it, only the outer rings are swept.
/// The labels are checked by brute force too.
TEST(LabeledUnion, HolePiecesGiveTheReferenceUnionOnHallMaps) {
    std::mt19937 rng(41);
    for (int round = 0; round < 4; ++round) {
        const auto maps = WideHallMaps(rng, 2 + round % 2);
        for (const UnionConfig& c : {UnionConfig{}, Uncleaned()}) {
            SCOPED_TRACE(c.clean_distance_m > 0.0 ? "cleaned" : "uncleaned");
            const UnionResult a = LabeledUnion(maps, c);
            EXPECT_GT(a.pieces_clipped, 10u);
            EXPECT_GT(HoleCount(a), 5u);
            ExpectReferenceUnion(a, test::ReferenceUnion(maps, c), maps, c);
        }
    }
}

/// Pieces computed directly (RingIntersection.hpp) give the union of pieces computed by Clipper:
/// without cleaning everything agrees up to the rounding of crossings (ExpectSameUnion); with it
/// the counts and the area, and the labels are no worse by brute force (not zero: on round 0 a
/// seen input edge of 9.9 mm lies on a 2.8 cm result edge, a run below min_label_run_m that
/// LabelRecovery gives its neighbours' label, while the brute force's tolerance reaches the
/// midpoint past the seen edge's end; both paths agree on it). With two maps most
/// intersection pieces go the direct way; with three, pieces meet several later polygons.
TEST(LabeledUnion, DirectIntersectionsGiveClipperPiecesOnHallMaps) {
    std::mt19937 rng(43);
    std::size_t direct_pieces = 0, pieces = 0;
    for (int round = 0; round < 3; ++round) {
        const auto maps = WideHallMaps(rng, 2 + round % 2);
        for (UnionConfig c : {UnionConfig{}, Uncleaned()}) {
            SCOPED_TRACE(c.clean_distance_m > 0.0 ? "cleaned" : "uncleaned");
            const UnionResult direct = LabeledUnion(maps, c);
            c.direct_pieces = false;
            const UnionResult clipper = LabeledUnion(maps, c);
            EXPECT_EQ(clipper.pieces_direct, 0u);
            EXPECT_EQ(direct.pieces_clipped, clipper.pieces_clipped);
            direct_pieces += direct.pieces_direct;
            pieces += direct.pieces_clipped;
            ExpectReferenceUnion(direct, clipper, maps, c,
                                 test::MislabelledLength(clipper, maps, c));
        }
    }
    EXPECT_GT(direct_pieces, pieces / 2);
}

/// A piece whose overlap with one hole the direct way refuses (the two rings share a vertex) gets
/// that part from Clipper and the other from the walk: the hole [4,6]^2 of the first map meets
/// the later map's square [5,7]^2 in general position and its triangle at the corner (4,4).
TEST(LabeledUnion, AnOverlapTheDirectWayRefusesComesFromClipper) {
    geometry::LabeledPolygon a = Rect(0, 0, 10, 10);
    a.holes.push_back({{{4, 4}, {4, 6}, {6, 6}, {6, 4}}, {S, U, S, U}});
    geometry::LabeledPolygon b = Rect(-1, -1, 11, 11);
    b.holes.push_back({{{5, 5}, {5, 7}, {7, 7}, {7, 5}}, {S, S, U, U}});
    b.holes.push_back({{{4, 4}, {4.5, 3}, {5, 4.5}}, {U, S, S}});
    const std::vector<geometry::LabeledPolygon> inputs{a, b};
    UnionConfig c;
    const UnionResult direct = LabeledUnion(inputs, c);
    EXPECT_EQ(direct.pieces_direct, 1u);
    EXPECT_EQ(direct.direct_parts_by_clipper, 1u);
    // The overlaps: [5,6]^2 and the triangle (4,4), (5,4.5), (29/6,4), whose last corner is
    // rounded to the grid (0.05 mm).
    const double holes = 1.0 + 5.0 / 24.0;
    EXPECT_NEAR(TotalArea(direct), 144.0 - holes, 2e-4);
    EXPECT_EQ(HoleCount(direct), 2u);
    c.direct_pieces = false;
    const UnionResult clipper = LabeledUnion(inputs, c);
    EXPECT_EQ(clipper.pieces_direct, 0u);
    ExpectReferenceUnion(direct, clipper, inputs, c);
    ExpectReferenceUnion(direct, test::ReferenceUnion(inputs, c), inputs, c);
}

/// The same on random rounds of overlapping labelled rectangles with holes inside.
TEST(LabeledUnion, HolePiecesGiveTheReferenceUnionOnRandomRectangles) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::size_t clipped = 0;
    for (int round = 0; round < 60; ++round) {
        std::vector<geometry::LabeledPolygon> inputs;
        for (int k = 0; k < 12; ++k) {
            const double x = 12 * u(rng), y = 12 * u(rng);
            const double dx = 0.5 + 5 * u(rng), dy = 0.5 + 5 * u(rng);
            auto p = Rect(x, y, x + dx, y + dy,
                          {u(rng) < 0.5 ? S : U, u(rng) < 0.5 ? S : U, u(rng) < 0.5 ? S : U,
                           u(rng) < 0.5 ? S : U});
            if (dx > 1.0 && dy > 1.0) {  // a hole inside, CW, up to most of the rectangle
                const double cx = x + dx * (0.3 + 0.4 * u(rng)), cy = y + dy * (0.3 + 0.4 * u(rng));
                const double rx = (0.05 + 0.2 * u(rng)) * dx, ry = (0.05 + 0.2 * u(rng)) * dy;
                p.holes.push_back({{{cx - rx, cy - ry},
                                    {cx - rx, cy + ry},
                                    {cx + rx, cy + ry},
                                    {cx + rx, cy - ry}},
                                   {S, U, S, U}});
            }
            inputs.push_back(std::move(p));
        }
        for (const UnionConfig& c : {UnionConfig{}, Uncleaned()}) {
            SCOPED_TRACE(std::string(c.clean_distance_m > 0.0 ? "cleaned" : "uncleaned") +
                         ", round " + std::to_string(round));
            const UnionResult a = LabeledUnion(inputs, c);
            clipped += a.pieces_clipped;
            ExpectReferenceUnion(a, test::ReferenceUnion(inputs, c), inputs, c);
        }
    }
    EXPECT_GT(clipped, 60u);
}

}  // namespace
}  // namespace ariadne::mapping
