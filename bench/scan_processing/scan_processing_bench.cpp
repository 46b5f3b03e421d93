// Milliseconds per scan for the whole chain (lines per slice, surfaces, levelling,
// classification, segmentation, boxes, voxel reduction) on synthetic scans of the office and
// corridor scenes (tests/common/scan_processing/SyntheticScene) and, when ../shared is present,
// on the real 3DTK scans. One thread. Results go to docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include "common/scan_processing/SyntheticScene.hpp"
#include "common/scan_processing/ThreeDtkScan.hpp"
#include "scan_processing/ScanProcessor.hpp"
#include "support/TestPaths.hpp"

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
BENCHMARK(BM_ThreeDtk)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace ariadne::scan_processing

BENCHMARK_MAIN();
