// Milliseconds per scan for the whole chain (lines per slice, surfaces, levelling,
// classification, segmentation, boxes, voxel reduction) on synthetic scans of the office and
// corridor scenes (tests/common/scan_processing/SyntheticScene) and, when ../shared is present,
// on the real 3DTK scans, and on laser_sim scans (Embree) of the shipped worlds cluttered_hall
// and castle_hall from their start poses. One thread. Results go to docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <string>

#include "common/scan_processing/SyntheticScene.hpp"
#include "common/scan_processing/ThreeDtkScan.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "scan_processing/ScanProcessor.hpp"
#include "support/TestPaths.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::scan_processing {
namespace {

geometry::Scan3D SyntheticScan(int points_per_slice, bool office) {
    geometry::ScannerGeometry g;
    g.points_per_slice = points_per_slice;
    const test::SyntheticScene scene = office ? test::MakeOfficeScene() : test::MakeCorridorScene();
    return scene.Scan(g, {0.0, 0.0, 0.0}, 0.01, 42u);
}

void Run(benchmark::State& state, const geometry::Scan3D& scan) {
    const ScanProcessingConfig config;
    std::size_t objects = 0;
    for (auto _ : state) {
        const ScanProcessingResult result = ProcessScan(scan, config);
        objects = result.objects.size();
        benchmark::DoNotOptimize(objects);
    }
    state.counters["objects"] = static_cast<double>(objects);
    state.counters["cells"] = static_cast<double>(scan.CellCount());
}

// A simulated scan of a shipped world from its start pose (1 cm noise, seed 1).
bool SimulatedScan(const char* world_name, int points_per_slice, geometry::Scan3D& scan,
                   std::string& error) {
    const auto file = ariadne::test::SourceDir() / "deploy" / "worlds" / world_name;
    const world::WorldLoadResult loaded = world::LoadWorldFile(file);
    if (!loaded.ok()) {
        error = loaded.ErrorText();
        return false;
    }
    laser_sim::LaserSimConfig config;
    config.geometry.points_per_slice = points_per_slice;
    auto created = laser_sim::LaserSimulator::Create(*loaded.world, config);
    if (!created.simulator) {
        error = created.errors.front();
        return false;
    }
    const geometry::Pose2 start = loaded.world->robot_start;
    scan = created.simulator->Simulate(start, start, 0u, 0.0).scan;
    return true;
}

void RunWorld(benchmark::State& state, const char* world_name) {
    geometry::Scan3D scan;
    std::string error;
    if (!SimulatedScan(world_name, static_cast<int>(state.range(0)), scan, error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    Run(state, scan);
}

void BM_ClutteredHall(benchmark::State& state) { RunWorld(state, "cluttered_hall.yaml"); }
void BM_CastleHall(benchmark::State& state) { RunWorld(state, "castle_hall.yaml"); }

void BM_Office(benchmark::State& state) {
    Run(state, SyntheticScan(static_cast<int>(state.range(0)), true));
}
void BM_Corridor(benchmark::State& state) {
    Run(state, SyntheticScan(static_cast<int>(state.range(0)), false));
}
void BM_ThreeDtk(benchmark::State& state) {
    const auto dir = ariadne::test::RealScansDir();
    if (!dir) {
        state.SkipWithError("../shared/data/real-scans is absent");
        return;
    }
    const auto loaded = test::LoadThreeDtkScan(*dir / "3dtk-dat" / "scan000.3d", 0.35);
    if (!loaded.ok) {
        state.SkipWithError(loaded.error.c_str());
        return;
    }
    Run(state, loaded.scan);
}

BENCHMARK(BM_Office)->Arg(181)->Arg(361)->Arg(721)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Corridor)->Arg(181)->Arg(721)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ClutteredHall)->Arg(181)->Arg(721)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_CastleHall)->Arg(181)->Arg(721)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ThreeDtk)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace ariadne::scan_processing

BENCHMARK_MAIN();
