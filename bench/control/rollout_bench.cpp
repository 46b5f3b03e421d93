// Rollout + collision check of a 10 m trajectory (issue 8: <= 1 ms on one core), and the speed
// of a simulated drive. Results go to docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "control/CollisionScene.hpp"
#include "control/Rollout.hpp"
#include "control/SimulateDrive.hpp"
#include "geometry/Angles.hpp"

namespace {

using namespace ariadne;

// The drives measured: 10 m straight ahead, 10 m with a lateral offset (S-curve), and a U-turn
// to a goal 10 m behind the robot.
const std::vector<std::pair<geometry::Pose2, geometry::Pose2>> kDrives = {
    {{-5, 0, 0}, {5, 0, 0}},
    {{-5, -0.7, 0}, {4.95, 0.7, 0}},
    {{5, 0, 0}, {-5, 0, 3.14159265358979}},
};

// True when the box lies within 0.1 m of the body swept along one of the drives.
bool NearADrive(const geometry::OrientedBox& box) {
    const control::CollisionScene one({box}, std::nullopt);
    control::RolloutConfig config;
    config.clearance_m = 0.1;
    for (const auto& [from, to] : kDrives) {
        if (!control::Rollout(config, one, from, to).collision_free) return true;
    }
    return false;
}

// A 24 x 16 m hall whose walls are jagged (4 vertices per metre: 320 edges) with a pillar
// (a hole), and 60 tables, cupboards and crates scattered as close to the drives as they may be
// without blocking them, so every check along the paths has candidates to test.
control::CollisionScene MakeHall() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    geometry::LabeledPolygon hall;
    const auto side = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
        const int n = static_cast<int>(std::round((b - a).norm() * 4.0));
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
            hall.outer.vertices.push_back(p + Eigen::Vector2d(jitter(rng), jitter(rng)));
            hall.outer.labels.push_back(i % 5 ? geometry::EdgeLabel::kSeen
                                              : geometry::EdgeLabel::kUnseen);
        }
    };
    side({-12, -8}, {12, -8});
    side({12, -8}, {12, 8});
    side({12, 8}, {-12, 8});
    side({-12, 8}, {-12, -8});
    geometry::LabeledRing pillar;
    pillar.vertices = {{-8.0, 5.0}, {-8.0, 5.6}, {-7.4, 5.6}, {-7.4, 5.0}};  // clockwise hole
    pillar.labels.assign(4, geometry::EdgeLabel::kSeen);
    hall.holes.push_back(pillar);
    std::vector<geometry::OrientedBox> boxes;
    std::uniform_real_distribution<double> x(-11.0, 11.0), y(-7.0, 7.0), s(0.3, 1.6),
        yaw(-3.14, 3.14);
    while (boxes.size() < 60) {
        const double z0 = boxes.size() % 3 == 0 ? 0.7 : 0.0;  // a third are table tops
        const geometry::OrientedBox b{Eigen::Vector2d(x(rng), y(rng)),
                                      Eigen::Vector2d(s(rng), s(rng)) * 0.5, yaw(rng), z0,
                                      z0 + 0.75};
        if (!NearADrive(b)) boxes.push_back(b);
    }
    return control::CollisionScene(boxes, hall);
}

void Rollout(benchmark::State& state, geometry::Pose2 from, geometry::Pose2 to) {
    const control::CollisionScene scene = MakeHall();
    const control::RolloutConfig config;
    control::RolloutResult r;
    for (auto _ : state) {
        r = control::Rollout(config, scene, from, to);
        benchmark::DoNotOptimize(r);
    }
    if (!r.collision_free) state.SkipWithError(("not collision-free: " + r.reason).c_str());
    state.counters["path_m"] = r.path_length_m;
    state.counters["rotation_deg"] = geometry::RadToDeg(r.total_rotation_rad);
    state.counters["drive_s"] = r.duration_s;
}

BENCHMARK_CAPTURE(Rollout, straight_10m, kDrives[0].first, kDrives[0].second)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Rollout, s_curve_10m, kDrives[1].first, kDrives[1].second)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Rollout, u_turn_10m, kDrives[2].first, kDrives[2].second)
    ->Unit(benchmark::kMicrosecond);

void SceneCheck(benchmark::State& state) {
    const control::CollisionScene scene = MakeHall();
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> x(-11.0, 11.0), y(-7.0, 7.0), yaw(-3.14, 3.14);
    std::vector<geometry::OrientedBox> fps;
    for (int i = 0; i < 4096; ++i) {
        fps.push_back(
            control::FootprintBox(control::RobotFootprint{}, {x(rng), y(rng), yaw(rng)}, 0.01));
    }
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        hits += scene.Check(fps[i++ & 4095]).kind != control::HitKind::kNone;
    }
    benchmark::DoNotOptimize(hits);
}
BENCHMARK(SceneCheck)->Unit(benchmark::kNanosecond);

// A whole simulated 10 m drive (1 ms physics steps, 50 Hz control, odometry errors).
void SimulatedDrive(benchmark::State& state) {
    const control::DriveSimConfig config;
    control::DriveResult r;
    for (auto _ : state) {
        r = control::SimulateDrive(config, {-5, 0, 0}, {5, 0, 0});
        benchmark::DoNotOptimize(r);
    }
    state.counters["sim_s_per_wall_s"] = benchmark::Counter(
        r.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(SimulatedDrive)->Unit(benchmark::kMillisecond);

}  // namespace
