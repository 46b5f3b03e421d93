#include "control/Rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "TestWorlds.hpp"
#include "control/DriveLoop.hpp"
#include "control/SimDrive.hpp"
#include "control/Unicycle.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::DegToRad;
using geometry::LabeledPolygon;
using geometry::OrientedBox;
using geometry::Pose2;

LabeledPolygon Rect(double x0, double y0, double x1, double y1) {
    LabeledPolygon p;
    p.outer.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    p.outer.labels.assign(4, geometry::EdgeLabel::kSeen);
    return p;
}

std::vector<OrientedBox> Boxes(const std::vector<NamedBox>& named) {
    std::vector<OrientedBox> out;
    for (const auto& n : named) out.push_back(n.box);
    return out;
}

TEST(Rollout, ValidateNamesTheBadField) {
    EXPECT_TRUE(Validate(RolloutConfig{}).empty());
    RolloutConfig c;
    c.max_sweep_step_m = 0.0;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("max_sweep_step_m"), std::string::npos);
}

TEST(Rollout, StraightDriveInAnEmptyRoom) {
    const CollisionScene scene({}, Rect(-2, -2, 8, 2));
    const RolloutResult r = Rollout(RolloutConfig{}, scene, {0, 0, 0}, {5, 0, 0});
    ASSERT_TRUE(r.collision_free) << r.reason;
    EXPECT_TRUE(r.reason.empty());
    EXPECT_NEAR(r.path_length_m, 5.0, 0.011);  // stops within the 1 cm tolerance
    EXPECT_NEAR(r.total_rotation_rad, 0.0, 1e-9);
    EXPECT_GT(r.duration_s, 5.0 / 0.8);
    EXPECT_LT(r.duration_s, 15.0);
    EXPECT_NEAR(r.T_map_final.x_m, 5.0, 0.011);
}

TEST(Rollout, TurningDriveMeasuresRotation) {
    const CollisionScene scene({}, Rect(-10, -10, 10, 10));
    RolloutConfig c;
    c.keep_path = true;
    const RolloutResult r = Rollout(c, scene, {0, 0, 0}, {-4, 3, DegToRad(180.0)});
    ASSERT_TRUE(r.collision_free) << r.reason;
    // At least the net heading change, and the path is longer than the straight line.
    EXPECT_GE(r.total_rotation_rad, std::numbers::pi - DegToRad(0.5));
    EXPECT_GT(r.path_length_m, 5.0);
    double length = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
        length += (r.path[i].Translation() - r.path[i - 1].Translation()).norm();
    }
    EXPECT_NEAR(length, r.path_length_m, 0.01);  // chords vs arcs
    EXPECT_EQ(r.path.size(), static_cast<std::size_t>(std::lround(r.duration_s * 50.0)) + 1);
}

// The table: legs alone would let the robot pass, the top at 0.70-0.75 m does not.
TEST(Rollout, StandingTableIsACollisionThoughItsLegsLetThrough) {
    const auto legs_only = test::Table(0.0, 0.0, 1.6, 1.0, /*with_top=*/false);
    const auto table = test::Table(0.0, 0.0, 1.6, 1.0, /*with_top=*/true);
    const Pose2 from{-4, 0, 0}, to{4, 0, 0};
    const RolloutResult pass =
        Rollout(RolloutConfig{}, CollisionScene(Boxes(legs_only), Rect(-6, -3, 6, 3)), from, to);
    EXPECT_TRUE(pass.collision_free) << pass.reason;
    const RolloutResult blocked =
        Rollout(RolloutConfig{}, CollisionScene(Boxes(table), Rect(-6, -3, 6, 3)), from, to);
    EXPECT_FALSE(blocked.collision_free);
    ASSERT_TRUE(blocked.hit.has_value());
    EXPECT_EQ(blocked.hit->kind, HitKind::kBox);
    EXPECT_EQ(table[blocked.hit->index].name, "table top");
    // It stops at the top's edge (x = -0.8), the front being 0.4 m ahead of the robot origin.
    EXPECT_NEAR(blocked.hit->T_map_robot.x_m + 0.4, -0.8, 0.03);
    EXPECT_NE(blocked.reason.find("box 0"), std::string::npos);
}

TEST(Rollout, ThinWallAndLeavingTheFreeSpace) {
    // A zero-thickness wall across the path, inside the room.
    const CollisionScene wall({}, Rect(-2, -3, 9, 3), {{{3.0, -1.0}, {3.0, 1.0}}});
    const RolloutResult r = Rollout(RolloutConfig{}, wall, {0, 0, 0}, {6, 0, 0});
    ASSERT_TRUE(r.hit.has_value());
    EXPECT_EQ(r.hit->kind, HitKind::kEdge);
    EXPECT_EQ(r.hit->index, 4u);  // after the room's four edges
    EXPECT_NEAR(r.hit->T_map_robot.x_m + 0.4, 3.0, 0.03);
    // A goal beyond the room's wall: the room's edge is hit.
    const CollisionScene room({}, Rect(-2, -3, 5, 3));
    const RolloutResult out = Rollout(RolloutConfig{}, room, {0, 0, 0}, {7, 0, 0});
    ASSERT_TRUE(out.hit.has_value());
    EXPECT_EQ(out.hit->kind, HitKind::kEdge);
    // Starting outside the room.
    const RolloutResult outside = Rollout(RolloutConfig{}, room, {10, 10, 0}, {0, 0, 0});
    ASSERT_TRUE(outside.hit.has_value());
    EXPECT_EQ(outside.hit->kind, HitKind::kOutside);
    EXPECT_FALSE(outside.collision_free);
}

TEST(Rollout, ClearanceIsRequired) {
    // A pillar 5 cm beside the straight path.
    const auto pillar = std::vector<OrientedBox>{test::Box(2.0, 0.45, 0.2, 0.2, 0.0, 2.0)};
    const CollisionScene scene(pillar, Rect(-2, -3, 6, 3));
    RolloutConfig c;
    EXPECT_TRUE(Rollout(c, scene, {0, 0, 0}, {4, 0, 0}).collision_free);
    c.clearance_m = 0.06;
    EXPECT_FALSE(Rollout(c, scene, {0, 0, 0}, {4, 0, 0}).collision_free);
}

TEST(Rollout, GivesUpAfterMaxDuration) {
    RolloutConfig c;
    c.max_duration_s = 2.0;
    const RolloutResult r = Rollout(c, CollisionScene({}, std::nullopt), {0, 0, 0}, {10, 0, 0});
    EXPECT_FALSE(r.reached);
    EXPECT_FALSE(r.collision_free);
    EXPECT_NE(r.reason.find("not reached"), std::string::npos);
}

// Soundness: whenever densely sweeping the exact body (1 mm per body point, geometry's own
// segment test) touches a tiny obstacle, the rollout reports a hit. Obstacles are 1 mm slivers
// placed near the swept region, where a sparse check would miss them.
TEST(Rollout, NeverTunnelsThroughTinyObstacles) {
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> xy(-4.0, 4.0), yaw(-std::numbers::pi, std::numbers::pi),
        u(0.0, 1.0);
    const RolloutConfig config;
    const RobotFootprint fp;
    int truth_hits = 0, rollout_hits = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const Pose2 from{xy(rng), xy(rng), yaw(rng)}, to{xy(rng), xy(rng), yaw(rng)};
        // Dense reference sweep of the same controller.
        std::vector<Pose2> dense;
        TrackingController ctl(config.controller);
        Pose2 p = from;
        for (int k = 0; k < 20000; ++k) {
            const ControlOutput out = ctl.Step(to, p);
            if (out.mode == ControlMode::kReached) break;
            const double travel =
                (out.command.v_mps + std::abs(out.command.omega_radps) * CornerRadius(fp)) *
                ctl.PeriodS();
            const int subs = std::max(1, static_cast<int>(std::ceil(travel / 0.001)));
            for (int j = 1; j <= subs; ++j) {
                dense.push_back(IntegrateUnicycle(p, out.command.v_mps, out.command.omega_radps,
                                                  ctl.PeriodS() * j / subs));
            }
            p = dense.back();
        }
        ASSERT_FALSE(dense.empty());
        // Slivers near body corners at random moments of the drive, pushed slightly outwards.
        for (int s = 0; s < 10; ++s) {
            const Pose2& at =
                dense[static_cast<std::size_t>(u(rng) * static_cast<double>(dense.size() - 1))];
            const auto corners = geometry::FootprintCorners(FootprintBox(fp, at));
            const Eigen::Vector2d c = corners[static_cast<std::size_t>(u(rng) * 3.999)];
            const Eigen::Vector2d out_dir = (c - at.Translation()).normalized();
            const Eigen::Vector2d a = c + out_dir * (0.015 * u(rng)),
                                  b = a + Eigen::Vector2d(0.001, 0.0005);
            bool truth = false;
            for (const Pose2& q : dense) {
                if (geometry::FootprintIntersectsSegment(FootprintBox(fp, q), a, b)) {
                    truth = true;
                    break;
                }
            }
            if (geometry::FootprintIntersectsSegment(FootprintBox(fp, from), a, b)) continue;
            const RolloutResult r =
                Rollout(config, CollisionScene({}, std::nullopt, {{a, b}}), from, to);
            const bool hit = r.hit.has_value();
            if (truth) {
                ++truth_hits;
                EXPECT_TRUE(hit) << "tunnelled: trial " << trial << " sliver " << s;
            }
            rollout_hits += hit;
        }
    }
    EXPECT_GT(truth_hits, 50);  // the slivers do lie in the swept region often
    std::printf("dense sweep hits %d, rollout hits %d (the rest are within the %.0f mm margin)\n",
                truth_hits, rollout_hits, 1000 * 0.5 * config.max_sweep_step_m);
}

// A robot whose body already touches something (it collided, or the map grew onto it) must be
// able to leave it, but never push further in, touch anything else, or keep scraping along it.
TEST(Rollout, ARobotTouchingAnObstacleMayOnlyLeaveIt) {
    // A post at the robot's left rear corner, 2 cm into the body (3 cm with the sweep margin).
    const auto post = std::vector<OrientedBox>{test::Box(-0.35, 0.38, 0.2, 0.2, 0.0, 1.0)};
    const CollisionScene scene(post, Rect(-4, -4, 6, 4));
    const RolloutConfig config;
    // Straight ahead the side slides off the post (no deeper) within 0.2 m.
    const RolloutResult ahead = Rollout(config, scene, {0, 0, 0}, {3, 0, 0});
    EXPECT_TRUE(ahead.collision_free) << ahead.reason;
    EXPECT_EQ(ahead.start_contacts, 1u);
    // Turning right at once swings the rear left corner deeper into the post.
    const RolloutResult right = Rollout(config, scene, {0, 0, 0}, {0, -3, DegToRad(-90.0)});
    ASSERT_FALSE(right.collision_free);
    ASSERT_TRUE(right.hit.has_value());
    EXPECT_EQ(right.hit->kind, HitKind::kBox);
    EXPECT_TRUE(right.hit->escaping);
    EXPECT_NE(right.reason.find("touched at the start"), std::string::npos) << right.reason;
    // Without the escape rule the start itself is a collision.
    RolloutConfig strict = config;
    strict.escape_distance_m = 0.0;
    const RolloutResult refused = Rollout(strict, scene, {0, 0, 0}, {3, 0, 0});
    ASSERT_TRUE(refused.hit.has_value());
    EXPECT_NEAR(refused.hit->distance_m, 0.0, 1e-12);
    // Leaving the post but then meeting another obstacle is a collision as usual.
    const auto two = std::vector<OrientedBox>{post[0], test::Box(2.0, 0.0, 0.2, 0.2, 0.0, 1.0)};
    const RolloutResult blocked = Rollout(config, CollisionScene(two, Rect(-4, -4, 6, 4)),
                                          {0, 0, 0}, {3, 0, 0});
    ASSERT_TRUE(blocked.hit.has_value());
    EXPECT_EQ(blocked.hit->index, 1u);
    EXPECT_FALSE(blocked.hit->escaping);
    // A long wall along the side: sliding along it for more than the escape distance is not
    // leaving it.
    const auto wall = std::vector<OrientedBox>{test::Box(2.0, 0.38, 6.0, 0.2, 0.0, 1.0)};
    const RolloutResult scrape = Rollout(config, CollisionScene(wall, Rect(-4, -4, 6, 4)),
                                         {0, 0, 0}, {3, 0, 0});
    ASSERT_TRUE(scrape.hit.has_value());
    EXPECT_TRUE(scrape.hit->escaping);
    EXPECT_NEAR(scrape.hit->distance_m, config.escape_distance_m, 0.03);
}

// Parked nose-in to a pillar whose box grew after it arrived: no forward goal leaves it (every
// turn swings a front corner deeper), but backing up straight out does, and only that far.
TEST(Rollout, ARobotNoseInToAPillarBacksOut) {
    // The pillar's box reaches 2 cm into the robot's front (x = 0.4).
    const auto pillar = std::vector<OrientedBox>{test::Box(0.48, 0.05, 0.2, 0.3, 0.0, 1.0)};
    const CollisionScene scene(pillar, Rect(-4, -4, 6, 4));
    const RolloutConfig config;
    for (const Pose2& to : {Pose2{0, 3, DegToRad(90.0)}, Pose2{0, -3, DegToRad(-90.0)},
                            Pose2{-3, 0, DegToRad(180.0)}, Pose2{3, 1, 0}}) {
        const RolloutResult forward = Rollout(config, scene, {0, 0, 0}, to);
        EXPECT_FALSE(forward.collision_free) << to.x_m << ", " << to.y_m;
        EXPECT_EQ(forward.start_contacts, 1u);
    }
    RolloutConfig keep = config;
    keep.keep_path = true;
    const RolloutResult back =
        Rollout(keep, scene, {0, 0, 0}, {-0.8, 0, 0}, DriveDirection::kReverse);
    ASSERT_TRUE(back.collision_free) << back.reason;
    EXPECT_EQ(back.start_contacts, 1u);
    EXPECT_NEAR(back.path_length_m, 0.8, 0.02);
    EXPECT_NEAR(back.T_map_final.x_m, -0.8, 0.02);
    for (const Pose2& p : back.path) EXPECT_LE(p.x_m, 1e-9);  // never a step towards it
    // Backing up into something else behind is a collision as usual.
    const auto two = std::vector<OrientedBox>{pillar[0], test::Box(-1.4, 0.0, 0.4, 0.4, 0.0, 1.0)};
    const RolloutResult blocked = Rollout(config, CollisionScene(two, Rect(-4, -4, 6, 4)),
                                          {0, 0, 0}, {-1.0, 0, 0}, DriveDirection::kReverse);
    ASSERT_TRUE(blocked.hit.has_value());
    EXPECT_EQ(blocked.hit->index, 1u);
    EXPECT_FALSE(blocked.hit->escaping);
}

// Backing out of a contact while the odometry drifts: the clearance, kept as it was while the
// start's contact is left, grows from there on. Added at once, the drift of the escape itself
// (here 0.2 per metre over the 6 cm it takes) would grow the body back into the pillar it just
// left, and a contact that ends and starts again is a collision.
TEST(Rollout, TheDriftGrowsTheClearanceFromWhereTheContactWasLeft) {
    const auto pillar = std::vector<OrientedBox>{test::Box(0.48, 0.05, 0.2, 0.3, 0.0, 1.0)};
    const CollisionScene scene(pillar, Rect(-4, -4, 6, 4));
    RolloutConfig config;
    config.drift_per_m = 0.2;
    const RolloutResult back =
        Rollout(config, scene, {0, 0, 0}, {-0.8, 0, 0}, DriveDirection::kReverse);
    EXPECT_TRUE(back.collision_free) << back.reason;
    EXPECT_EQ(back.start_contacts, 1u);
    EXPECT_NEAR(back.drift.margin_m, 0.2 * 0.8, 0.01) << "the drift itself is still carried";
    RolloutConfig jump = config;
    jump.escape_drift_from_release = false;
    const RolloutResult refused =
        Rollout(jump, scene, {0, 0, 0}, {-0.8, 0, 0}, DriveDirection::kReverse);
    ASSERT_TRUE(refused.hit.has_value());
    EXPECT_EQ(refused.hit->kind, HitKind::kBox);
    EXPECT_FALSE(refused.hit->escaping) << "touched again after it was left";
    EXPECT_LT(refused.hit->distance_m, 0.1);
    // An obstacle behind is still met with the grown clearance: 0.8 m back the drift adds
    // 0.15 m beyond the 4 cm, so a box 8 cm behind the final rear (x = -1.2) is touched, and
    // free without drift.
    const auto two = std::vector<OrientedBox>{pillar[0], test::Box(-1.38, 0.0, 0.12, 1.0, 0.0, 1.0)};
    const CollisionScene behind_scene(two, Rect(-4, -4, 6, 4));
    const RolloutResult behind =
        Rollout(config, behind_scene, {0, 0, 0}, {-0.8, 0, 0}, DriveDirection::kReverse);
    ASSERT_TRUE(behind.hit.has_value());
    EXPECT_EQ(behind.hit->index, 1u);
    const RolloutResult exact =
        Rollout(RolloutConfig{}, behind_scene, {0, 0, 0}, {-0.8, 0, 0}, DriveDirection::kReverse);
    EXPECT_TRUE(exact.collision_free) << exact.reason;
}

// The same for a free-space edge the body crosses at the start (a map edge, not a box).
TEST(Rollout, ARobotOverAMapEdgeMayOnlyLeaveIt) {
    // The room's wall at x = 0.35 cuts 5 cm through the robot's front; the centre is inside.
    const CollisionScene scene({}, Rect(-4, -4, 0.35, 4));
    const RolloutResult back = Rollout(RolloutConfig{}, scene, {0, 0, 0}, {-2, 0, DegToRad(180)});
    // Turning in place swings a front corner deeper through the wall: refused.
    ASSERT_TRUE(back.hit.has_value());
    EXPECT_EQ(back.hit->kind, HitKind::kEdge);
    EXPECT_TRUE(back.hit->escaping);
    // Facing away from the wall with the rear over it, driving on leaves it.
    const RolloutResult away =
        Rollout(RolloutConfig{}, scene, {0.0, 0, DegToRad(180)}, {-2, 0, DegToRad(180)});
    EXPECT_TRUE(away.collision_free) << away.reason;
}

TEST(Rollout, ExecutorRefusesGoalsWithoutACollisionFreeTrajectory) {
    const auto table = test::Table(3.0, 0.0, 1.6, 1.0);
    auto scene = std::make_shared<const CollisionScene>(Boxes(table), Rect(-2, -3, 8, 3));
    DriveLoop loop(ExecutorConfig{}, std::make_unique<IdealDrive>(RobotSimConfig{}, Pose2{}));
    loop.SetReachabilityCheck(MakeRolloutCheck(RolloutConfig{}, scene));
    const auto refused = loop.Accept({1, {6.0, 0.0, 0.0}});
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0].reason, GoalReason::kUnreachable);
    EXPECT_NE(refused[0].message.find("box 0 touched"), std::string::npos) << refused[0].message;
    const auto accepted = loop.Accept({2, {1.0, 2.0, DegToRad(90.0)}});
    EXPECT_EQ(accepted.back().state, GoalState::kAccepted);
}

}  // namespace
}  // namespace ariadne::control
