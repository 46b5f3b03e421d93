// Map-building benchmarks (docs/benchmarks.md, "Map building"). Run on one core:
//   taskset -c 0 build/bin/bench_mapping
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <polyclipping/clipper.hpp>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Polygon2.hpp"
#include "mapping/LabeledMap.hpp"
#include "mapping/LabeledUnion.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/ScanMapping.hpp"
#include "mapping/ScanPolygon.hpp"

// Under valgrind --tool=callgrind --instr-atstart=no, only the measured loops are instrumented
// (the map set-up would otherwise take minutes): instructions per iteration = Ir / iterations.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define ARIADNE_INSTRUMENT_START() CALLGRIND_START_INSTRUMENTATION
#define ARIADNE_INSTRUMENT_STOP() CALLGRIND_STOP_INSTRUMENTATION
#else
#define ARIADNE_INSTRUMENT_START()
#define ARIADNE_INSTRUMENT_STOP()
#endif

namespace {

using namespace ariadne;
using namespace ariadne::mapping;
using Eigen::Vector2d;

/// An office room 10 x 7 m: walls with a door, two pillars, a cabinet and table legs.
test::Scene Office() {
    test::Scene scene;
    test::AddLoop(scene, {{0, 0}, {10, 0}, {10, 7}, {6, 7}, {6, 7.5}, {5, 7.5}, {5, 7}, {0, 7}});
    test::AddPillar(scene, {3.0, 3.5}, {0.2, 0.2});
    test::AddPillar(scene, {7.0, 3.5}, {0.2, 0.2});
    test::AddPillar(scene, {8.5, 1.0}, {0.6, 0.3});  // cabinet
    for (const Vector2d& leg :
         {Vector2d(4.5, 5.0), Vector2d(5.7, 5.0), Vector2d(4.5, 5.8), Vector2d(5.7, 5.8)}) {
        test::AddPillar(scene, leg, {0.025, 0.025});
    }
    return scene;
}

/// A hall 100 x 60 m with a pillar every 4 m and 1500 boxes of clutter, for maps of many edges.
test::Scene Hall() {
    std::mt19937 rng(99);
    test::Scene scene;
    test::AddLoop(scene, {{0, 0}, {100, 0}, {100, 60}, {0, 60}});
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double x = 4; x < 100; x += 4) {
        for (double y = 4; y < 60; y += 4) test::AddPillar(scene, {x, y}, {0.2, 0.2});
    }
    for (int i = 0; i < 1500; ++i) {
        test::AddPillar(scene, {2 + 96 * u(rng), 2 + 56 * u(rng)},
                        {0.05 + 0.3 * u(rng), 0.05 + 0.3 * u(rng)});
    }
    return scene;
}

/// The walls of `scene` within `range_m` of p (ray casting only needs those).
test::Scene Near(const test::Scene& scene, const Vector2d& p, double range_m) {
    test::Scene local;
    local.ceiling_m = scene.ceiling_m;
    for (const auto& w : scene.walls) {
        if (geometry::DistanceToSegment(p, w.a, w.b) <= range_m) local.walls.push_back(w);
    }
    return local;
}

/// A 180-degree scan polygon of the hall from v (2D slice of 361 rays, 1 cm noise, 12 m range).
geometry::LabeledPolygon HallScan(const test::Scene& hall, const SliceViewpoint& v,
                                  std::mt19937& rng) {
    const auto slice = test::SimulateSlice(Near(hall, v.position_m, 12.5), v, 361, 0.01, rng, 12.0);
    return BuildScanPolygon(DetectLines(slice, LineDetectionConfig{}).lines, v, PolygonConfig{})
        .polygon;
}

void BM_SliceToLabeledPolygon(benchmark::State& state) {
    const test::Scene scene = Office();
    std::mt19937 rng(1);
    const geometry::ScannerGeometry g;  // 181 x 256
    const geometry::Pose2 T{2.0, 2.0, 0.6};
    const geometry::PointCloud cloud = test::SimulateScan(scene, T, g, 0.01, rng);
    const SliceViewpoint v = MakeViewpoint(geometry::ToIsometry3(T), g);
    const MappingConfig config;
    SliceScanResult r;
    for (auto _ : state) {
        r = ProcessSlice(cloud, v, SliceSpec{}, config);
        benchmark::DoNotOptimize(r);
    }
    state.counters["cloud_points"] = static_cast<double>(cloud.size());
    state.counters["slice_points"] = static_cast<double>(r.slice.size());
    state.counters["lines"] = static_cast<double>(r.lines.lines.size());
    state.counters["edges"] = static_cast<double>(r.polygon.polygon.outer.vertices.size());
    state.counters["valid"] = r.polygon.valid;
    state.counters["stray_returns"] = static_cast<double>(r.stray_returns);
}
BENCHMARK(BM_SliceToLabeledPolygon)->Unit(benchmark::kMillisecond);

/// Stage timings of the same slice.
void BM_SliceStages(benchmark::State& state) {
    const test::Scene scene = Office();
    std::mt19937 rng(1);
    const geometry::ScannerGeometry g;
    const geometry::Pose2 T{2.0, 2.0, 0.6};
    const geometry::PointCloud cloud = test::SimulateScan(scene, T, g, 0.01, rng);
    const SliceViewpoint v = MakeViewpoint(geometry::ToIsometry3(T), g);
    const MappingConfig config;
    const Slice2D slice = ExtractSlice(cloud, v, SliceSpec{}, config.slice);
    const LineDetectionResult lines = DetectLines(slice, config.lines);
    for (auto _ : state) {
        switch (state.range(0)) {
            case 0:
                benchmark::DoNotOptimize(ExtractSlice(cloud, v, SliceSpec{}, config.slice));
                break;
            case 1:
                benchmark::DoNotOptimize(DetectLines(slice, config.lines));
                break;
            default:
                benchmark::DoNotOptimize(BuildScanPolygon(lines.lines, v, config.polygon));
                break;
        }
    }
    state.SetLabel(state.range(0) == 0 ? "slice" : state.range(0) == 1 ? "hough lines" : "polygon");
}
BENCHMARK(BM_SliceStages)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

/// A map of at least `edges` edges from 180-degree scans at random places in the hall.
LabeledMap HallMap(std::size_t edges, unsigned seed) {
    static const test::Scene hall = Hall();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    LabeledMap map;
    for (int scans = 0; scans < 20000 && EdgeCount(map.data()) < edges; ++scans) {
        const SliceViewpoint v{
            {1 + 98 * u(rng), 1 + 58 * u(rng)}, 2 * std::numbers::pi * u(rng), std::numbers::pi};
        map.Merge(HallScan(hall, v, rng));
    }
    return map;
}

void BM_UnionOfTwoMaps(benchmark::State& state) {
    const auto edges = static_cast<std::size_t>(state.range(0));
    const LabeledMap a = HallMap(edges, 1), b = HallMap(edges, 2);
    std::vector<geometry::LabeledPolygon> inputs = a.polygons();
    inputs.insert(inputs.end(), b.polygons().begin(), b.polygons().end());
    UnionConfig config;
    config.direct_pieces = state.range(1) != 0;  // /1: pieces without Clipper where they can
    UnionResult r;
    ARIADNE_INSTRUMENT_START();
    for (auto _ : state) {
        r = LabeledUnion(inputs, config);
        benchmark::DoNotOptimize(r);
    }
    ARIADNE_INSTRUMENT_STOP();
    state.counters["edges_a"] = static_cast<double>(EdgeCount(a.data()));
    state.counters["edges_b"] = static_cast<double>(EdgeCount(b.data()));
    std::size_t out = 0;
    for (const auto& p : r.polygons) out += geometry::Edges(p).size();
    state.counters["edges_out"] = static_cast<double>(out);
    state.counters["area_m2"] = r.area_m2;
    std::size_t holes_in = 0, outer_in = 0;
    for (const auto& p : inputs) {
        holes_in += p.holes.size();
        outer_in += p.outer.vertices.size();
    }
    state.counters["polygons_in"] = static_cast<double>(inputs.size());
    state.counters["outer_vertices_in"] = static_cast<double>(outer_in);
    state.counters["holes_in"] = static_cast<double>(holes_in);
    state.counters["strict_rerun"] = r.strictly_simple_pass;
    state.counters["seen_m"] = r.seen_length_m;
    state.counters["unseen_m"] = r.unseen_length_m;
    state.counters["turned"] = r.sweep_turned;
    state.counters["pieces_clipped"] = static_cast<double>(r.pieces_clipped);
    state.counters["pieces_direct"] = static_cast<double>(r.pieces_direct);
    state.counters["direct_parts_by_clipper"] = static_cast<double>(r.direct_parts_by_clipper);
    std::size_t holes_out = 0;
    for (const auto& p : r.polygons) holes_out += p.holes.size();
    state.counters["holes_out"] = static_cast<double>(holes_out);
    state.counters["slivers"] = static_cast<double>(r.slivers_removed);
}
BENCHMARK(BM_UnionOfTwoMaps)->Args({10000, 1})->Args({10000, 0})->Unit(benchmark::kMillisecond);

/// The floor under BM_UnionOfTwoMaps: Clipper's own Vatti sweep over every ring of the same
/// inputs (integer conversion included, no labels, no local holes, no cleaning).
void BM_ClipperUnionAlone(benchmark::State& state) {
    const auto edges = static_cast<std::size_t>(state.range(0));
    const LabeledMap a = HallMap(edges, 1), b = HallMap(edges, 2);
    std::vector<geometry::LabeledPolygon> inputs = a.polygons();
    inputs.insert(inputs.end(), b.polygons().begin(), b.polygons().end());
    const double s = UnionConfig{}.scale_per_m;
    const auto to_path = [s](const geometry::Ring2& ring) {
        ClipperLib::Path path;
        for (const Vector2d& v : ring) {
            path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(v.x() * s)),
                              static_cast<ClipperLib::cInt>(std::llround(v.y() * s)));
        }
        return path;
    };
    std::size_t out_rings = 0;
    ARIADNE_INSTRUMENT_START();
    for (auto _ : state) {
        ClipperLib::Paths paths;
        for (const auto& p : inputs) {
            paths.push_back(to_path(p.outer.vertices));
            for (const auto& h : p.holes) paths.push_back(to_path(h.vertices));
        }
        ClipperLib::Clipper clipper;
        clipper.AddPaths(paths, ClipperLib::ptSubject, true);
        ClipperLib::PolyTree tree;
        clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        out_rings = static_cast<std::size_t>(tree.Total());
        benchmark::DoNotOptimize(out_rings);
    }
    ARIADNE_INSTRUMENT_STOP();
    state.counters["rings_out"] = static_cast<double>(out_rings);
}
BENCHMARK(BM_ClipperUnionAlone)->Arg(10000)->Unit(benchmark::kMillisecond);

/// The per-scan cost in practice: one scan polygon merged into a map of that many edges.
void BM_MergeScanIntoMap(benchmark::State& state) {
    const LabeledMap base = HallMap(static_cast<std::size_t>(state.range(0)), 3);
    std::mt19937 rng(4);
    const geometry::LabeledPolygon scan =
        HallScan(Hall(), {{50.5, 31.0}, 0.3, std::numbers::pi}, rng);
    for (auto _ : state) {
        state.PauseTiming();
        LabeledMap map = base;
        state.ResumeTiming();
        benchmark::DoNotOptimize(map.Merge(scan));
    }
    state.counters["map_edges"] = static_cast<double>(EdgeCount(base.data()));
    state.counters["scan_edges"] = static_cast<double>(scan.outer.vertices.size());
}
BENCHMARK(BM_MergeScanIntoMap)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
