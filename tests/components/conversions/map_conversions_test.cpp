#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "conversions/MapConversions.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

geometry::LabeledRing RandomRing(std::mt19937& rng, int n, bool clockwise) {
    std::uniform_real_distribution<double> radius(1.0, 5.0);
    geometry::LabeledRing ring;
    for (int i = 0; i < n; ++i) {
        const double a = (clockwise ? -1.0 : 1.0) * 2.0 * M_PI * i / n;
        const double r = radius(rng);
        ring.vertices.emplace_back(r * std::cos(a), r * std::sin(a));
        ring.labels.push_back(rng() % 2 ? geometry::EdgeLabel::kUnseen
                                        : geometry::EdgeLabel::kSeen);
    }
    return ring;
}

TEST(MapConversions, PolygonWithHolesRoundTripIsExact) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 50; ++trial) {
        geometry::LabeledPolygon p;
        p.outer = RandomRing(rng, 3 + trial % 20, false);
        for (int h = 0; h < trial % 4; ++h) p.holes.push_back(RandomRing(rng, 4 + h, true));
        const auto back = FromIdl(ToIdl(p));
        ASSERT_TRUE(back.ok()) << back.error;
        EXPECT_EQ(back.value->outer.vertices, p.outer.vertices);
        EXPECT_EQ(back.value->outer.labels, p.outer.labels);
        ASSERT_EQ(back.value->holes.size(), p.holes.size());
        for (std::size_t h = 0; h < p.holes.size(); ++h) {
            EXPECT_EQ(back.value->holes[h].vertices, p.holes[h].vertices);
            EXPECT_EQ(back.value->holes[h].labels, p.holes[h].labels);
        }
    }
}

TEST(MapConversions, MalformedPolygonsAreRejectedWithTheirPlace) {
    std::mt19937 rng(12);
    geometry::LabeledPolygon p;
    p.outer = RandomRing(rng, 6, false);
    p.holes.push_back(RandomRing(rng, 4, true));

    idl::LabeledPolygon labels = ToIdl(p);
    labels.outer().labels().pop_back();
    EXPECT_NE(FromIdl(labels).error.find("outer ring has 5 labels for 6 edges"), std::string::npos);

    idl::LabeledPolygon nan = ToIdl(p);
    nan.holes()[0].vertices()[1].x_m(std::nan(""));
    EXPECT_NE(FromIdl(nan).error.find("hole 0 has a non-finite vertex"), std::string::npos);

    idl::LabeledPolygon label_value = ToIdl(p);
    label_value.outer().labels()[2] = static_cast<idl::EdgeLabel>(9);
    EXPECT_NE(FromIdl(label_value).error.find("edge label 9"), std::string::npos);

    idl::LabeledPolygon tiny = ToIdl(p);
    tiny.outer().vertices().resize(2);
    tiny.outer().labels().resize(2);
    EXPECT_NE(FromIdl(tiny).error.find("2 vertices"), std::string::npos);
}

TEST(MapConversions, BoxRoundTripIsExactAndChecked) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> d(-10.0, 10.0), h(0.0, 2.0);
    for (int i = 0; i < 200; ++i) {
        geometry::OrientedBox box;
        box.center_xy = {d(rng), d(rng)};
        box.half_extent = {h(rng), h(rng)};
        box.yaw_rad = d(rng) * 0.3;
        box.z_min_m = h(rng);
        box.z_max_m = box.z_min_m + h(rng);
        const auto back = FromIdl(ToIdl(box));
        ASSERT_TRUE(back.ok()) << back.error;
        EXPECT_EQ(back.value->center_xy, box.center_xy);
        EXPECT_EQ(back.value->half_extent, box.half_extent);
        EXPECT_EQ(back.value->yaw_rad, box.yaw_rad);
        EXPECT_EQ(back.value->z_min_m, box.z_min_m);
        EXPECT_EQ(back.value->z_max_m, box.z_max_m);
    }
    idl::ObjectBox bad = ToIdl(geometry::OrientedBox{});
    bad.z_min_m(1.0);
    EXPECT_NE(FromIdl(bad).error.find("z_min_m above z_max_m"), std::string::npos);
    bad = ToIdl(geometry::OrientedBox{});
    bad.half_extent_m().x_m(-0.1);
    EXPECT_NE(FromIdl(bad).error.find("negative half extent"), std::string::npos);
}

TEST(MapConversions, MessageValidationFindsTheBadElement) {
    std::mt19937 rng(14);
    idl::MapUpdate map;
    map.sequence_number(4);
    idl::MapSlice slice;
    slice.height_m(0.5);
    slice.half_thickness_m(0.05);
    geometry::LabeledPolygon p;
    p.outer = RandomRing(rng, 5, false);
    slice.polygons().push_back(ToIdl(p));
    map.slices().push_back(slice);
    EXPECT_TRUE(Validated(map).ok());
    map.slices()[0].polygons()[0].outer().labels().clear();
    const auto d = Validated(map);
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.error.find("MapUpdate 4: slice 0 polygon 0 outer ring has 0 labels"),
              std::string::npos)
        << d.error;

    idl::PlanUpdate plan;
    plan.outcome(idl::PLAN_GOAL_CHOSEN);
    EXPECT_TRUE(Validated(plan).ok());
    plan.chosen().x_m(std::nan(""));
    EXPECT_NE(Validated(plan).error.find("chosen is not finite"), std::string::npos);
    plan = {};
    plan.outcome(static_cast<idl::PlanOutcome>(17));
    EXPECT_NE(Validated(plan).error.find("unknown outcome"), std::string::npos);

    idl::ObjectsUpdate objects;
    objects.boxes().push_back(ToIdl(geometry::OrientedBox{}));
    EXPECT_TRUE(Validated(objects).ok());
    objects.boxes()[0].yaw_rad(std::nan(""));
    EXPECT_NE(Validated(objects).error.find("box 0 holds a non-finite value"), std::string::npos);

    idl::PoseCorrection c;
    c.map_pose(ToIdl(geometry::Pose2{1.0, 2.0, 3.0}));
    EXPECT_TRUE(Validated(c).ok());
    c.odom_pose().y_m(std::nan(""));
    EXPECT_NE(Validated(c).error.find("odom_pose is not finite"), std::string::npos);
}

}  // namespace
}  // namespace ariadne::conversions
