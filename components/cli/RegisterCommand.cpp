#include "RegisterCommand.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <limits>
#include <memory>

#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "io/ReadPointCloud.hpp"
#include "registration/RegisterPair.hpp"

namespace ariadne::components::cli {
namespace {

nlohmann::json Error(const std::string& message) { return {{"error", message}}; }

nlohmann::json Matrix(const Eigen::Matrix4d& M) {
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({M(r, 0), M(r, 1), M(r, 2), M(r, 3)});
    return rows;
}

nlohmann::json Vec(const Eigen::VectorXd& v) {
    nlohmann::json out = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
    return out;
}

/// Options -> configurations; an empty string when valid, else what is wrong.
std::string Configure(const RegisterOptions& o, io::ReaderConfig& reader,
                      registration::PairRegistrationConfig& pair) {
    reader.drop_origin_points = o.drop_origin_points;
    reader.min_range_m = o.min_range_m;
    reader.max_range_m =
        o.max_range_m > 0.0 ? o.max_range_m : std::numeric_limits<double>::infinity();
    pair.voxel_m = o.voxel_m;
    pair.icp.initial_max_distance_m = o.max_distance_m;
    pair.icp.final_max_distance_m = o.final_distance_m;
    pair.icp.ceres_refinement = o.ceres;
    if (!registration::ParseIcpMethod(o.method, pair.icp.method))
        return "unknown --method '" + o.method + "'";
    if (!registration::ParseRobustLoss(o.loss, pair.icp.loss))
        return "unknown --loss '" + o.loss + "'";
    for (const auto& e : io::Validate(reader)) return "reader: " + e;
    for (const auto& e : registration::Validate(pair)) return e;
    return {};
}

nlohmann::json Report(const RegisterOptions& o, const registration::PairRegistrationResult& r) {
    const registration::IcpResult& icp = r.icp;
    const Eigen::Isometry3d& T = icp.T_target_source;
    const Eigen::Vector3d rpy = geometry::ToRpy(T.linear());
    nlohmann::json j;
    j["source"] = o.source_path;
    j["target"] = o.target_path;
    j["T_target_source"] = Matrix(T.matrix());
    j["converged"] = icp.converged;
    j["status"] = registration::ToString(icp.status);
    j["iterations"] = icp.iterations;
    j["ceres_rounds"] = icp.ceres_rounds;
    j["rmse_m"] = icp.rmse_m;
    j["inliers"] = icp.num_inliers;
    j["inlier_fraction"] = icp.inlier_fraction;
    j["source_points"] = r.source_points;
    j["target_points"] = r.target_points;
    j["xyz_m"] = Vec(T.translation());
    j["rpy_deg"] = {geometry::RadToDeg(rpy.x()), geometry::RadToDeg(rpy.y()),
                    geometry::RadToDeg(rpy.z())};
    j["initial"] = {{"xyz_m", {o.initial[0], o.initial[1], o.initial[2]}},
                    {"rpy_deg", {o.initial[3], o.initial[4], o.initial[5]}}};
    j["voxel_m"] = o.voxel_m;
    j["method"] = o.method;
    j["loss"] = o.loss;
    j["degenerate"] = icp.kept_guess_in_degenerate_directions;
    j["constraint"] = {{"available", icp.constraint.available},
                       {"translation_eigenvalues", Vec(icp.constraint.translation_eigenvalues)},
                       {"rotation_eigenvalues", Vec(icp.constraint.rotation_eigenvalues)},
                       {"axis_constraint", Vec(icp.constraint.axis_constraint)},
                       {"degenerate_directions", icp.constraint.DescribeDegenerate()}};
    j["message"] = icp.message;
    return j;
}

}  // namespace

nlohmann::json RunRegister(const RegisterOptions& o) {
    io::ReaderConfig reader;
    registration::PairRegistrationConfig pair;
    if (const std::string problem = Configure(o, reader, pair); !problem.empty())
        return Error(problem);
    const io::CloudReadResult source = io::ReadPointCloud(o.source_path, reader);
    if (!source.ok()) return Error(source.error);
    const io::CloudReadResult target = io::ReadPointCloud(o.target_path, reader);
    if (!target.ok()) return Error(target.error);
    const Eigen::Isometry3d guess = geometry::FromXyzRpy(
        o.initial[0], o.initial[1], o.initial[2], geometry::DegToRad(o.initial[3]),
        geometry::DegToRad(o.initial[4]), geometry::DegToRad(o.initial[5]));
    return Report(o, registration::RegisterPair(source.cloud, target.cloud, guess, pair));
}

void RegisterRegister(CLI::App& app) {
    auto options = std::make_shared<RegisterOptions>();
    auto initial = std::make_shared<std::vector<double>>();
    CLI::App* sub =
        app.add_subcommand("register", "Register a point cloud onto another by ICP; prints JSON");
    sub->add_option("--source", options->source_path,
                    "cloud to move (.ply .pcd .vtk .csv .xyz .txt .3d)")
        ->required();
    sub->add_option("--target", options->target_path, "cloud to register onto")->required();
    sub->add_option("--initial", *initial,
                    "initial guess X,Y,Z,ROLL,PITCH,YAW (m, deg) of T_target_source")
        ->delimiter(',')
        ->expected(6);
    sub->add_option("--voxel", options->voxel_m, "voxel filter for both clouds, m (0 = none)")
        ->capture_default_str();
    sub->add_option("--method", options->method, "point_to_plane | point_to_point")
        ->capture_default_str();
    sub->add_option("--loss", options->loss, "robust loss: none | huber | cauchy")
        ->capture_default_str();
    sub->add_option("--max-distance", options->max_distance_m, "initial correspondence distance, m")
        ->capture_default_str();
    sub->add_option("--final-distance", options->final_distance_m,
                    "final correspondence distance, m")
        ->capture_default_str();
    sub->add_flag("!--no-ceres", options->ceres, "skip the Ceres refinement");
    sub->add_flag("--drop-origin", options->drop_origin_points,
                  "drop exact (0,0,0) points (LiDAR no-returns)");
    sub->add_option("--min-range", options->min_range_m,
                    "drop points closer to the cloud's origin, m");
    sub->add_option("--max-range", options->max_range_m,
                    "drop points farther from the cloud's origin, m (0 = off)");
    sub->callback([options, initial] {
        if (initial->size() == 6)
            std::copy(initial->begin(), initial->end(), options->initial.begin());
        const nlohmann::json report = RunRegister(*options);
        std::cout << report.dump(2) << std::endl;
        if (report.contains("error") || !report.value("converged", false))
            throw CLI::RuntimeError(1);
    });
}

}  // namespace ariadne::components::cli
