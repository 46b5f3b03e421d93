// Scanner simulation benchmark: ms per scan and rays per second for 181 x 256 and 721 x 256
// scans in castle_hall and in a generated world with a mesh of more than 200 000 triangles, on
// one thread and on all hardware threads. Prints a markdown table.
//   bench_laser_sim [--repeat N] [--mesh-file /tmp/ariadne_bench_terrain.obj]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "laser_sim/LaserSimulator.hpp"
#include "laser_sim/ParallelFor.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace {

using namespace ariadne;
using Clock = std::chrono::steady_clock;

// A 20 x 15 m bumpy terrain (2 x 320 x 320 triangles, z in [-0.15, -0.01]) written as OBJ.
std::size_t WriteTerrain(const std::string& path) {
    std::ofstream out(path);
    const int n = 320;
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            const double x = 20.0 * i / n, y = 15.0 * j / n;
            const double z = -0.08 + 0.07 * std::sin(1.3 * x) * std::cos(1.7 * y);
            out << "v " << x << ' ' << y << ' ' << z << '\n';
        }
    }
    std::size_t triangles = 0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, d = c + 1;
            out << "f " << a << ' ' << b << ' ' << d << "\nf " << a << ' ' << d << ' ' << c << '\n';
            triangles += 2;
        }
    }
    return triangles;
}

world::World LoadOrExit(const world::WorldLoadResult& r) {
    if (!r.ok()) {
        std::fprintf(stderr, "%s", r.ErrorText().c_str());
        std::exit(1);
    }
    return *r.world;
}

world::World MeshWorld(const std::string& obj) {
    const std::string yaml =
        "format: ariadne-world/1\nname: bench_terrain\nrobot: {start: [4, 7.5, 0]}\nfloor: false\n"
        "ceiling: 4.0\nobjects:\n"
        "  - walls: {points: [[0, 0], [20, 0], [20, 15], [0, 15]], closed: true, height: 4, "
        "thickness: 0.3}\n"
        "  - mesh: {file: " +
        obj + ", scale: 1, position: [0, 0, 0], yaw: 0}\n";
    return LoadOrExit(world::LoadWorldText(yaml, "/", "bench_terrain.yaml"));
}

struct Row {
    std::string world;
    std::size_t triangles;
    int points, slices, threads;
    double ms_median, ms_min, cpu_ms_median;
};

// CPU time of the whole process, ms (all threads).
double CpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

Row Measure(const std::string& name, const world::World& w, int points, int threads, int repeat) {
    laser_sim::LaserSimConfig config;
    config.geometry.points_per_slice = points;
    config.threads = threads;
    auto created = laser_sim::LaserSimulator::Create(w, config);
    if (!created.simulator) {
        std::fprintf(stderr, "%s\n", created.errors.front().c_str());
        std::exit(1);
    }
    std::vector<double> ms, cpu_ms;
    std::size_t valid = 0;
    for (int k = 0; k < repeat + 1; ++k) {
        const double c0 = CpuMs();
        const auto t0 = Clock::now();
        const auto scan =
            created.simulator->Simulate(w.robot_start, {}, static_cast<std::uint64_t>(k), 0.0);
        const auto t1 = Clock::now();
        const double c1 = CpuMs();
        valid +=
            static_cast<std::size_t>(std::count(scan.scan.valid.begin(), scan.scan.valid.end(), 1));
        if (k == 0) continue;  // warm-up
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        cpu_ms.push_back(c1 - c0);
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu_ms.begin(), cpu_ms.end());
    if (valid == 0) std::fprintf(stderr, "warning: no valid return in %s\n", name.c_str());
    return {name,
            created.simulator->caster().TriangleCount(),
            points,
            config.geometry.slices,
            laser_sim::ResolveThreads(threads),
            ms[ms.size() / 2],
            ms.front(),
            cpu_ms[cpu_ms.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
    int repeat = 20;
    std::string obj = "/tmp/ariadne_bench_terrain.obj";
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--repeat") == 0) repeat = std::max(1, std::atoi(argv[i + 1]));
        if (std::strcmp(argv[i], "--mesh-file") == 0) obj = argv[i + 1];
    }
    const world::WorldLocation castle = world::FindWorld("castle_hall");
    if (!castle.ok()) {
        std::fprintf(stderr, "%s\n", castle.error.c_str());
        return 1;
    }
    const world::World castle_hall = LoadOrExit(world::LoadWorldFile(castle.file));
    const std::size_t terrain_triangles = WriteTerrain(obj);
    const world::World terrain = MeshWorld(obj);
    std::printf("terrain mesh: %zu triangles in %s\n\n", terrain_triangles, obj.c_str());
    std::printf(
        "| world | triangles | scan | threads | wall ms/scan (median) | wall ms/scan (min) | "
        "CPU ms/scan (median) | Mrays/s (wall median) | Mrays/s per CPU-s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    const int all = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    for (const auto& [name, w] :
         {std::pair<std::string, const world::World&>{"castle_hall", castle_hall},
          {"terrain mesh", terrain}}) {
        for (const int points : {181, 721}) {
            for (const int threads : {1, all}) {
                const Row r = Measure(name, w, points, threads,
                                      points == 721 ? std::max(1, repeat / 4) : repeat);
                const double rays = static_cast<double>(r.points) * r.slices;
                std::printf("| %s | %zu | %d x %d | %d | %.2f | %.2f | %.2f | %.1f | %.1f |\n",
                            r.world.c_str(), r.triangles, r.points, r.slices, r.threads,
                            r.ms_median, r.ms_min, r.cpu_ms_median, rays / r.ms_median / 1e3,
                            rays / r.cpu_ms_median / 1e3);
            }
        }
    }
    return 0;
}
