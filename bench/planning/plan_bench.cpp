// Timing of one next-best-view planning step (issue 7): the castle_hall stand-in with 200
// candidates, then how the cost grows with the number of candidates and of map edges.
//   bench_planning_plan_bench [OUTPUT_DIR [castle]]   (pin to one core: taskset -c 1 ...)
// "castle" stops after the first table.
// Writes OUTPUT_DIR/castle_like_plan.{json,png} (default ./ariadne-out/planning).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "BenchMaps.hpp"
#include "PlanningFixtures.hpp"
#include "planning/NextBestView.hpp"
#include "planning/PlanImage.hpp"
#include "planning/PlanJson.hpp"

namespace ariadne::planning::bench {
namespace {

struct Stats {
    double min_ms = 0, median_ms = 0, p90_ms = 0, max_ms = 0;
    PhaseTimes phases;  // medians
    double checks = 0;
    int views = 0;                      // runs that found a view
    int routed = 0;                     // of those, reached through waypoints
    std::map<std::string, int> others;  // statuses of the runs without a view
    int runs = 0;
};

double Quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

test::StraightSegmentCheck GridCheck(const PlanningInput& input) {
    auto check = test::StraightSegmentCheck::For(input);
    check.grid = std::make_shared<EdgeGrid>(SliceEdges(input.slices.front().polygons));
    check.edges.clear();
    return check;
}

// Plans with seeds 1, 2, ... until min_total_ms of planning or max_runs.
Stats Measure(const PlanningInput& input, std::size_t candidates, int max_runs,
              double min_total_ms) {
    const auto check = GridCheck(input);
    PlanningConfig config;
    config.num_candidates = candidates;
    std::vector<double> total, index, sampling, gain, selection, checks;
    Stats stats;
    for (int run = 0; run < max_runs &&
                      (run < 3 || std::accumulate(total.begin(), total.end(), 0.0) < min_total_ms);
         ++run) {
        config.seed = static_cast<std::uint64_t>(run + 1);
        const NextBestViewPlan plan = PlanNextBestView(input, config, check);
        total.push_back(plan.planning_time_ms);
        const SlicePlan& s = plan.slices.front();
        index.push_back(s.times.index_ms);
        sampling.push_back(s.times.sampling_ms);
        gain.push_back(s.times.gain_ms);
        selection.push_back(s.times.selection_ms);
        checks.push_back(static_cast<double>(s.reachability_checks));
        stats.views += plan.has_view;
        if (plan.has_view) {
            stats.routed += plan.waypoints_m.size() > 1;
        } else {
            ++stats.others[std::string(ToString(plan.status))];
        }
    }
    stats.runs = static_cast<int>(total.size());
    stats.min_ms = *std::min_element(total.begin(), total.end());
    stats.median_ms = Quantile(total, 0.5);
    stats.p90_ms = Quantile(total, 0.9);
    stats.max_ms = *std::max_element(total.begin(), total.end());
    stats.phases = {Quantile(index, 0.5), Quantile(sampling, 0.5), Quantile(gain, 0.5),
                    Quantile(selection, 0.5)};
    stats.checks = Quantile(checks, 0.5);
    return stats;
}

void Header(const char* first) {
    std::printf(
        "| %s | runs | min ms | median ms | p90 ms | max ms | index | draw | gain | select | "
        "checks | views | routed | no view |\n",
        first);
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void Row(const std::string& first, const Stats& s) {
    std::string others;
    for (const auto& [status, count] : s.others) {
        others += (others.empty() ? "" : ", ") + std::to_string(count) + " " + status;
    }
    std::printf(
        "| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f | %d | %d | %s "
        "|\n",
        first.c_str(), s.runs, s.min_ms, s.median_ms, s.p90_ms, s.max_ms, s.phases.index_ms,
        s.phases.sampling_ms, s.phases.gain_ms, s.phases.selection_ms, s.checks, s.views, s.routed,
        others.c_str());
    std::fflush(stdout);
}

void WriteCastlePlan(const PlanningInput& input, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    const auto plan = PlanNextBestView(input, PlanningConfig{}, GridCheck(input));
    const std::string json_error = WritePlanJson(dir / "castle_like_plan.json", plan);
    const std::string png_error =
        WritePng(dir / "castle_like_plan.png", RenderPlan(input, plan, 0));
    std::printf("\nplan written to %s/castle_like_plan.{json,png} %s%s\n", dir.c_str(),
                json_error.c_str(), png_error.c_str());
    if (plan.has_view) {
        std::printf("view (%.2f, %.2f, %.1f deg), V = %d, score %.3f, d = %.2f m, %s\n",
                    plan.T_map_view.x_m, plan.T_map_view.y_m,
                    plan.T_map_view.yaw_rad * 180.0 / 3.141592653589793, plan.gain_rays, plan.score,
                    plan.path_length_m, plan.reason.c_str());
    }
}

}  // namespace
}  // namespace ariadne::planning::bench

int main(int argc, char** argv) {
    using namespace ariadne::planning;
    using namespace ariadne::planning::bench;
    const std::filesystem::path out = argc > 1 ? argv[1] : "ariadne-out/planning";
    const PlanningInput castle = CastleHallLike();
    std::printf("castle_hall stand-in: %zu edges, %zu boxes\n\n", EdgeCount(castle),
                castle.boxes.size());

    std::printf("### One plan, castle_hall stand-in, nc = 200, seeds 1..N\n\n");
    Header("map");
    Row("castle_hall stand-in", Measure(castle, 200, 500, 2000.0));
    if (argc > 2 && std::string(argv[2]) == "castle") return 0;

    std::printf("\n### Candidates (castle_hall stand-in)\n\n");
    Header("nc");
    for (const std::size_t nc : {200, 500, 1000, 2000, 5000, 10000, 20000}) {
        Row(std::to_string(nc), Measure(castle, nc, 100, 2000.0));
    }

    std::printf(
        "\n### Edges: castle_hall stand-in with every edge split (same area), nc = 200\n\n");
    Header("edges");
    for (const int pieces : {1, 6, 61, 610}) {
        const PlanningInput map = Subdivided(castle, pieces);
        Row(std::to_string(EdgeCount(map)), Measure(map, 200, 100, 2000.0));
    }

    std::printf("\n### Edges: pillar forest (area grows with the edges), nc = 200\n\n");
    Header("edges (side m)");
    for (const int n : {5, 16, 50, 158}) {
        const PlanningInput map = PillarForest(n);
        Row(std::to_string(EdgeCount(map)) + " (" + std::to_string(5 * n) + ")",
            Measure(map, 200, 100, 2000.0));
    }
    WriteCastlePlan(castle, out);
    return 0;
}
