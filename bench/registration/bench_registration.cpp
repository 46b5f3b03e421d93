// Registration benchmark: our ICP (point-to-point, point-to-plane) on the real pairs of
// ../shared/data/real-scans and on a simulated 181 x 256 scan-to-map sequence, on one core.
// Times are process CPU time (the machine is shared; CPU time is what one core spends) and wall
// time, medians over repeats. With --export DIR the same downsampled inputs, initial guesses and
// references are written for open3d_icp.py.
//   bench_registration [--export DIR] [--repeat N] [--only pairs|s2m] [--pair NAME]
// (--pair: only the real pairs whose name starts with NAME, e.g. velodyne, for profiling)
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "io/PcdReader.hpp"
#include "io/UosReader.hpp"
#include "io/VtkReader.hpp"
#include "registration/Icp.hpp"
#include "registration/KdTree.hpp"
#include "registration/Normals.hpp"
#include "registration/PointCloudTarget.hpp"
#include "registration/ScanRegistrar.hpp"
#include "registration/VoxelDownsample.hpp"

namespace fs = std::filesystem;
using namespace ariadne;
using namespace ariadne::registration;

namespace {

struct Timing {
    double cpu_ms = 0.0;
    double wall_ms = 0.0;
};

double CpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// Median CPU and wall time of `repeat` runs of f.
Timing Measure(int repeat, const std::function<void()>& f) {
    std::vector<double> cpu, wall;
    for (int i = 0; i < repeat; ++i) {
        const double c0 = CpuMs();
        const auto w0 = std::chrono::steady_clock::now();
        f();
        wall.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0)
                .count());
        cpu.push_back(CpuMs() - c0);
    }
    std::sort(cpu.begin(), cpu.end());
    std::sort(wall.begin(), wall.end());
    return {cpu[cpu.size() / 2], wall[wall.size() / 2]};
}

Eigen::Isometry3d ReadRowMajor(const fs::path& path) {
    std::ifstream in(path);
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) in >> M(r, c);
    }
    Eigen::Isometry3d T;
    T.matrix() = M;
    return T;
}

/// SE(3) midpoint: mean translation, rotation half-way (slerp).
Eigen::Isometry3d Midpoint(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(a.linear())
                     .slerp(0.5, Eigen::Quaterniond(b.linear()))
                     .toRotationMatrix();
    T.translation() = 0.5 * (a.translation() + b.translation());
    return T;
}

nlohmann::json Json(const Eigen::Isometry3d& T) {
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
    return rows;
}

void WriteXyz(const fs::path& path, const std::vector<Eigen::Vector3d>& points) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    for (const auto& p : points) std::fprintf(f, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    std::fclose(f);
}

/// A published reference transform of a pair (README of real-scans: other tools' outputs).
struct NamedReference {
    std::string name;
    Eigen::Isometry3d T_target_source;
};

/// One real pair, downsampled like the README's Open3D baseline.
struct PairCase {
    std::string name;
    std::vector<Eigen::Vector3d> source, target;  // downsampled
    Eigen::Isometry3d guess, reference;           // reference: the one the tables' rows use
    double voxel_m = 0.1, max_distance_m = 1.0, final_distance_m = 1.0;
    std::vector<NamedReference> references;  // every reference the README lists for the pair
    std::vector<Eigen::Vector3d> source_full, target_full;  // before downsampling (exported)
};

std::vector<PairCase> LoadPairs(const fs::path& dir) {
    std::vector<PairCase> cases;
    io::ReaderConfig zeros;
    zeros.drop_origin_points = true;
    const auto velodyne = dir / "koide3-velodyne-pair";
    const auto lpm = dir / "libpointmatcher-examples";
    const auto tk = dir / "3dtk-dat";
    // Reference: the midpoint of fast_gicp's and small_gicp's (they differ by 0.23 deg / 1.9 cm).
    PairCase v{"velodyne",
               io::ReadPcd(velodyne / "251371071.pcd", zeros).cloud.points,
               io::ReadPcd(velodyne / "251370668.pcd", zeros).cloud.points,
               Eigen::Isometry3d::Identity(),
               Midpoint(ReadRowMajor(velodyne / "relative.txt"),
                        ReadRowMajor(velodyne / "small_gicp_T_target_source.txt")),
               0.25,
               1.0,
               0.25,
               {},
               {},
               {}};
    PairCase l{"lpm cloud1->0",
               io::ReadVtk(lpm / "cloud.00001.vtk").cloud.points,
               io::ReadVtk(lpm / "cloud.00000.vtk").cloud.points,
               Eigen::Isometry3d::Identity(),
               ReadRowMajor(lpm / "icp_data/defaultIdentityDataPointsFilter.ref_trans"),
               0.1,
               1.0,
               0.5,
               {},
               {},
               {}};
    std::vector<io::UosScan> s;
    for (const char* n : {"scan000.3d", "scan001.3d", "scan002.3d"})
        s.push_back(io::ReadUosScan(tk / n, io::Uos3dtkDatRangeFilter()));
    const auto frames = [&](const char* scan) {
        return io::ReadUosFrames(tk / "frames-history/4cc29d4c" / scan).T_world_scan.back();
    };
    PairCase t1{"3dtk scan001->000",
                s[1].cloud_scan.points,
                s[0].cloud_scan.points,
                *s[1].T_world_scan,
                frames("scan001.frames"),
                0.05,
                0.25,
                0.1,
                {},
                {},
                {}};
    PairCase t2{"3dtk scan002->001",
                s[2].cloud_scan.points,
                s[1].cloud_scan.points,
                s[1].T_world_scan->inverse() * *s[2].T_world_scan,
                frames("scan001.frames").inverse() * frames("scan002.frames"),
                0.05,
                0.25,
                0.1,
                {},
                {},
                {}};
    v.references = {
        {"fast_gicp relative.txt", ReadRowMajor(velodyne / "relative.txt")},
        {"small_gicp T_target_source", ReadRowMajor(velodyne / "small_gicp_T_target_source.txt")},
        {"midpoint of the two", v.reference}};
    l.references = {{"lpm defaultIdentity ref_trans", l.reference}};
    // The four slam6d runs of frames-history; 89ad9082 equals the .pose files, i.e. the guess.
    for (const char* run : {"4cc29d4c", "1604b63b", "cf17522d", "89ad9082"}) {
        const auto last = [&](const char* scan) {
            return io::ReadUosFrames(tk / "frames-history" / run / scan).T_world_scan.back();
        };
        const std::string label = std::string("slam6d ") + run;
        t1.references.push_back({label, last("scan001.frames")});
        t2.references.push_back({label, last("scan001.frames").inverse() * last("scan002.frames")});
    }
    for (PairCase c : {v, l, t1, t2}) {
        c.source_full = c.source;
        c.target_full = c.target;
        c.source = VoxelDownsample(c.source, c.voxel_m);
        c.target = VoxelDownsample(c.target, c.voxel_m);
        cases.push_back(std::move(c));
    }
    return cases;
}

void PrintRow(const char* pair, const char* variant, const Timing& t, const IcpResult& r,
              const Eigen::Isometry3d& reference) {
    const geometry::PoseError e = geometry::ComparePoses(reference, r.T_target_source);
    std::printf("| %-18s | %-34s | %8.1f | %8.1f | %4d | %6.3f deg / %5.2f cm | %s |\n", pair,
                variant, t.cpu_ms, t.wall_ms, r.iterations, geometry::RadToDeg(e.rotation_rad),
                100.0 * e.translation_m, ToString(r.status).c_str());
}

/// One data association of the whole source at the reference pose (CPU ms): the plain nearest
/// neighbour and the facing rule's nearest facing neighbour, and how often the nearest faces away.
void BenchAssociation(const PairCase& c, const PointCloudTarget& target,
                      const std::vector<Eigen::Vector3d>& source_normals, int repeat) {
    std::vector<Eigen::Vector3d> at_ref(c.source.size()), normals_ref(c.source.size());
    for (std::size_t i = 0; i < c.source.size(); ++i) {
        at_ref[i] = c.reference * c.source[i];
        normals_ref[i] = c.reference.linear() * source_normals[i];
    }
    std::vector<Correspondence> plain, facing;
    const double min_cos = std::cos(IcpConfig{}.max_facing_angle_rad);
    const Timing tp =
        Measure(repeat, [&] { target.FindCorrespondences(at_ref, c.max_distance_m, plain); });
    const Timing tf = Measure(repeat, [&] {
        target.FindFacingCorrespondences(at_ref, normals_ref, c.max_distance_m, min_cos, facing);
    });
    std::size_t away = 0;
    for (const Correspondence& m : plain)
        away += Faces(normals_ref[m.source_index], m.target_normal, min_cos) ? 0 : 1;
    std::printf(
        "| %-18s | %-34s | %8.1f | %8.1f |      | plain %zu pairs; facing %.1f ms, %zu pairs; "
        "nearest faces away for %zu | |\n",
        c.name.c_str(), "association at the reference", tp.cpu_ms, tp.wall_ms, plain.size(),
        tf.cpu_ms, facing.size(), away);
}

void BenchPairs(const fs::path& dir, int repeat, const fs::path& export_dir,
                const std::string& only_pair, nlohmann::json& manifest) {
    std::printf(
        "\n| pair | ours | CPU ms | wall ms | iter | error vs reference | status "
        "|\n|---|---|---|---|---|---|---|\n");
    // Experiment switches (defaults = the library's defaults): PAIR_K normals' k, PAIR_LIN
    // max_linearity, PAIR_INC max_incidence_deg, PAIR_VAR max_surface_variation, PAIR_CONV
    // convergence thresholds, PAIR_FACING 0/1 and PAIR_FACING_DEG its angle, PAIR_COARSE stride,
    // PAIR_LOSS kernel, PAIR_DEGEN degeneracy handling 0/1, PAIR_STEP step control 0/1,
    // PAIR_SCALE a fixed kernel scale (m; 0 = automatic).
    NormalConfig normals;
    if (const char* e = std::getenv("PAIR_K")) normals.neighbours = std::atoi(e);
    if (const char* e = std::getenv("PAIR_LIN")) normals.max_linearity = std::atof(e);
    if (const char* e = std::getenv("PAIR_INC")) normals.max_incidence_deg = std::atof(e);
    if (const char* e = std::getenv("PAIR_VAR")) normals.max_surface_variation = std::atof(e);
    for (const PairCase& c : LoadPairs(dir)) {
        if (c.name.rfind(only_pair, 0) != 0) continue;
        std::unique_ptr<PointCloudTarget> target;
        const Timing prep = Measure(
            repeat, [&] { target = std::make_unique<PointCloudTarget>(c.target, normals); });
        std::printf("| %-18s | %-34s | %8.1f | %8.1f |      | %zu source / %zu target points | |\n",
                    c.name.c_str(), "k-d tree + normals (k=20, r=1 m)", prep.cpu_ms, prep.wall_ms,
                    c.source.size(), c.target.size());
        // Source normals for the facing rule (oriented towards the sensor at the source origin):
        // the rule needs them; Open3D's point-to-plane ICP has no such rule and needs none.
        std::vector<Eigen::Vector3d> source_normals;
        const Timing source_prep = Measure(repeat, [&] {
            const KdTree tree(c.source);
            source_normals = EstimateNormals(c.source, tree, normals);
        });
        std::printf("| %-18s | %-34s | %8.1f | %8.1f |      | facing rule: source normals | |\n",
                    c.name.c_str(), "source k-d tree + normals", source_prep.cpu_ms,
                    source_prep.wall_ms);
        BenchAssociation(c, *target, source_normals, repeat);
        nlohmann::json ours;  // each variant's T_target_source, for evaluate_registration.py
        struct Variant {
            const char* label;
            IcpMethod method;
            bool fixed_distance, ceres;
        };
        for (const Variant& v :
             {Variant{"point-to-point, fixed d", IcpMethod::kPointToPoint, true, false},
              Variant{"point-to-plane, fixed d", IcpMethod::kPointToPlane, true, false},
              Variant{"point-to-plane, fixed d, + Ceres", IcpMethod::kPointToPlane, true, true},
              Variant{"point-to-plane, shrinking d", IcpMethod::kPointToPlane, false, false},
              Variant{"point-to-plane, shrinking d, + Ceres", IcpMethod::kPointToPlane, false,
                      true}}) {
            IcpConfig config;
            config.method = v.method;
            config.max_iterations = 100;
            config.initial_max_distance_m = c.max_distance_m;
            config.final_max_distance_m = v.fixed_distance ? c.max_distance_m : c.final_distance_m;
            config.ceres_refinement = v.ceres;
            if (const char* e = std::getenv("PAIR_CONV")) {
                config.convergence_translation_m = config.convergence_rotation_rad = std::atof(e);
            }
            if (const char* e = std::getenv("PAIR_FACING")) config.facing_rule = std::atoi(e) != 0;
            if (const char* e = std::getenv("PAIR_FACING_DEG"))
                config.max_facing_angle_rad = geometry::DegToRad(std::atof(e));
            if (const char* e = std::getenv("PAIR_COARSE")) config.coarse_stride = std::atoi(e);
            if (const char* e = std::getenv("PAIR_LOSS"))  // 0 none, 1 Huber, 2 Cauchy
                config.loss = static_cast<RobustLoss>(std::atoi(e));
            if (const char* e = std::getenv("PAIR_DEGEN")) config.handle_degeneracy = std::atoi(e);
            if (const char* e = std::getenv("PAIR_STEP")) config.step_control = std::atoi(e) != 0;
            if (const char* e = std::getenv("PAIR_SCALE")) config.loss_scale_m = std::atof(e);
            IcpResult r;
            const Timing t = Measure(
                repeat, [&] { r = AlignIcp(c.source, source_normals, *target, c.guess, config); });
            PrintRow(c.name.c_str(), v.label, t, r, c.reference);
            ours[v.label] = Json(r.T_target_source);
        }
        if (export_dir.empty()) continue;
        const std::string stem = c.name.substr(0, c.name.find(' '));
        const std::string id = stem + (c.name.find("002") != std::string::npos     ? "_2_1"
                                       : c.name.find("001->") != std::string::npos ? "_1_0"
                                                                                   : "");
        WriteXyz(export_dir / (id + "_source.xyz"), c.source);
        WriteXyz(export_dir / (id + "_target.xyz"), c.target);
        WriteXyz(export_dir / (id + "_source_full.xyz"), c.source_full);
        WriteXyz(export_dir / (id + "_target_full.xyz"), c.target_full);
        nlohmann::json references = nlohmann::json::array();
        for (const NamedReference& ref : c.references)
            references.push_back({{"name", ref.name}, {"T", Json(ref.T_target_source)}});
        manifest["pairs"].push_back({{"name", c.name},
                                     {"source", id + "_source.xyz"},
                                     {"target", id + "_target.xyz"},
                                     {"source_full", id + "_source_full.xyz"},
                                     {"target_full", id + "_target_full.xyz"},
                                     {"guess", Json(c.guess)},
                                     {"reference", Json(c.reference)},
                                     {"references", references},
                                     {"ours", ours},
                                     {"max_distance_m", c.max_distance_m},
                                     {"voxel_m", c.voxel_m}});
    }
}

/// Poses on an ellipse through the hall (consecutive scans ~1.5 m and 30 degrees apart).
std::vector<Eigen::Isometry3d> HallLoop(int n) {
    std::vector<Eigen::Isometry3d> poses;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * k / 12.0;
        poses.push_back(
            test::PlanarPose(4.5 * std::cos(a) - 0.5, 2.2 * std::sin(a) + 0.2, a + M_PI / 2));
    }
    return poses;
}

void BenchScanToMap(int repeat, const fs::path& export_dir, nlohmann::json& manifest) {
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    const test::Scene scene = test::HallScene();
    const geometry::ScannerGeometry g;  // 181 x 256
    const std::vector<Eigen::Isometry3d> truth = HallLoop(12);
    std::vector<geometry::PointCloud> clouds;
    std::vector<Eigen::Isometry3d> odometry{Eigen::Isometry3d::Identity()};
    for (std::size_t k = 0; k < truth.size(); ++k) {
        clouds.push_back(test::SimulateCloud(scene, g, truth[k], 0.01, rng));
        if (k > 0) {
            odometry.push_back(truth[k - 1].inverse() * truth[k] *
                               geometry::FromXyzRpy(0.08 * n(rng), 0.08 * n(rng), 0, 0, 0,
                                                    geometry::DegToRad(3.0) * n(rng)));
        }
    }
    ScanRegistrarConfig config;
    if (const char* e = std::getenv("S2M_INSERT")) config.insert_voxel_m = std::atof(e);
    if (const char* e = std::getenv("S2M_SPACING")) config.map.spacing_fraction = std::atof(e);
    if (const char* e = std::getenv("S2M_K")) config.normals.neighbours = std::atoi(e);
    if (const char* e = std::getenv("S2M_PTS")) config.map.max_points_per_voxel = std::atoi(e);
    if (const char* e = std::getenv("S2M_SRC")) config.source_voxel_m = std::atof(e);
    if (const char* e = std::getenv("S2M_CERES")) config.icp.ceres_refinement = std::atoi(e) != 0;
    if (const char* e = std::getenv("S2M_GRADUATED")) config.icp.graduated_loss = std::atoi(e) != 0;
    if (const char* e = std::getenv("S2M_FREE_SPACE"))  // the free-space check of each step
        config.icp.free_space.enabled = std::atoi(e) != 0;
    if (const char* e = std::getenv("S2M_CYCLE"))  // IcpConfig::cycle_window (0 = off)
        config.icp.cycle_window = std::atoi(e);
    if (const char* e = std::getenv("S2M_RECOVERY"))  // the wide search after a failure
        config.recovery.enabled = std::atoi(e) != 0;
    std::printf(
        "\n| scan-to-map step (181 x 256, hall) | CPU ms | wall ms | source pts | map pts | "
        "initial error | final error | status |\n"
        "|---|---|---|---|---|---|---|---|\n");
    std::vector<double> step_cpu;
    for (int rep = 0; rep < repeat; ++rep) {
        ScanRegistrar registrar(config);
        Eigen::Isometry3d last = truth[0];
        for (std::size_t k = 0; k < truth.size(); ++k) {
            const Eigen::Isometry3d guess = k == 0 ? truth[0] : last * odometry[k];
            if (rep == 0 && k > 0 && !export_dir.empty()) {
                const std::string id = "s2m_" + std::to_string(k);
                WriteXyz(export_dir / (id + "_source.xyz"),
                         VoxelDownsample(VoxelDownsample(clouds[k].points, config.insert_voxel_m),
                                         config.source_voxel_m));
                WriteXyz(export_dir / (id + "_map.xyz"), registrar.Map().Points(0));
                manifest["scan_to_map"].push_back({{"step", k},
                                                   {"source", id + "_source.xyz"},
                                                   {"target", id + "_map.xyz"},
                                                   {"guess", Json(guess)},
                                                   {"reference", Json(truth[k])},
                                                   {"max_distance_m", 0.5}});
            }
            ScanRegistration r;
            const Timing t = Measure(1, [&] { r = registrar.AddScan(clouds[k], guess); });
            last = r.T_map_robot;
            if (k > 0) step_cpu.push_back(t.cpu_ms);
            if (rep > 0) continue;
            const geometry::PoseError e0 = geometry::ComparePoses(truth[k], guess),
                                      e = geometry::ComparePoses(truth[k], r.T_map_robot);
            std::printf(
                "| step %2zu | %6.1f | %6.1f | %5zu | %6zu | %5.3f m %5.2f deg | %6.2f mm %6.4f "
                "deg | %s |\n",
                k, t.cpu_ms, t.wall_ms, r.source_points, r.map_points, e0.translation_m,
                geometry::RadToDeg(e0.rotation_rad), 1e3 * e.translation_m,
                geometry::RadToDeg(e.rotation_rad),
                k == 0 ? "first scan" : ToString(r.icp.status).c_str());
        }
    }
    std::sort(step_cpu.begin(), step_cpu.end());
    std::printf(
        "\nscan-to-map steps 1..11 over %d runs: median %.1f ms, 90th percentile %.1f ms, max %.1f "
        "ms CPU\n",
        repeat, step_cpu[step_cpu.size() / 2], step_cpu[step_cpu.size() * 9 / 10], step_cpu.back());
}

}  // namespace

int main(int argc, char** argv) {
    fs::path export_dir;
    int repeat = 5;
    std::string only, only_pair;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i];
        if (arg == "--export")
            export_dir = argv[i + 1];
        else if (arg == "--repeat")
            repeat = std::max(1, std::atoi(argv[i + 1]));
        else if (arg == "--only")
            only = argv[i + 1];  // "pairs" or "s2m"
        else if (arg == "--pair")
            only_pair = argv[i + 1];
    }
    if (!export_dir.empty()) fs::create_directories(export_dir);
    nlohmann::json manifest;
    const fs::path dir = fs::path(ARIADNE_SHARED_DIR) / "data/real-scans";
    if (only != "s2m" && fs::is_directory(dir)) {
        BenchPairs(dir, repeat, export_dir, only_pair, manifest);
    } else if (only != "s2m") {
        std::printf("no real scans at %s: skipping the pairs\n", dir.c_str());
    }
    if (only != "pairs") BenchScanToMap(repeat, export_dir, manifest);
    if (!export_dir.empty()) std::ofstream(export_dir / "manifest.json") << manifest.dump(2);
    return 0;
}
