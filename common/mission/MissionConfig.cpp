#include "mission/MissionConfig.hpp"

#include <cmath>
#include <sstream>

namespace ariadne::mission {

std::string_view ToString(PlannerKind kind) {
    switch (kind) {
        case PlannerKind::kNextBestView: return "nbv";
        case PlannerKind::kRandom: return "random";
        case PlannerKind::kFrontier: return "frontier";
    }
    return "unknown";
}

std::optional<PlannerKind> ParsePlannerKind(std::string_view name) {
    if (name == "nbv") return PlannerKind::kNextBestView;
    if (name == "random") return PlannerKind::kRandom;
    if (name == "frontier") return PlannerKind::kFrontier;
    return std::nullopt;
}

namespace {

void Append(std::vector<std::string>& out, const std::string& prefix,
            std::vector<std::string> errors) {
    for (auto& e : errors) out.push_back(prefix + e);
}

}  // namespace

std::vector<std::string> Validate(const MissionConfig& config) {
    std::vector<std::string> errors;
    Append(errors, "scan_processing: ", scan_processing::Validate(config.scan_processing));
    Append(errors, "registration: ", registration::Validate(config.registration));
    Append(errors, "mapping: ", mapping::Validate(config.mapping));
    Append(errors, "planning: ", planning::Validate(config.planning));
    Append(errors, "rollout: ", control::Validate(config.rollout));
    Append(errors, "", control::Validate(config.maneuver));
    Append(errors, "", Validate(config.back_off));
    Append(errors, "", Validate(config.return_obstacles));
    Append(errors, "", Validate(config.route_cut));
    Append(errors, "", Validate(config.stop_over));
    Append(errors, "", Validate(config.seen_free));
    Append(errors, "", Validate(config.mapped_structure));
    if (std::isnan(config.driven_path_free_radius_m)) {
        errors.push_back("driven_path_free_radius_m must be a number");
    }
    Append(errors, "scene: ", control::Validate(config.scene));
    if (!std::isfinite(config.standing_footprint_margin_m)) {
        errors.push_back("standing_footprint_margin_m must be finite");
    }
    if (config.max_scans < 1) errors.push_back("max_scans must be >= 1");
    if (config.max_stalled_drives < 1) errors.push_back("max_stalled_drives must be >= 1");
    if (std::isnan(config.max_arrival_error_m)) {
        errors.push_back("max_arrival_error_m must be a number");
    }
    if (!(config.objects.merge_overlap_ratio > 0.0 && config.objects.merge_overlap_ratio <= 1.0)) {
        errors.push_back("objects.merge_overlap_ratio must be in (0, 1]");
    }
    if (!(config.objects.max_merged_extent_m > 0.0)) {
        errors.push_back("objects.max_merged_extent_m must be > 0");
    }
    return errors;
}

SliceListParse ParseSliceList(const std::string& text) {
    SliceListParse out;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ',')) {
        char* end = nullptr;
        const double h = std::strtod(item.c_str(), &end);
        if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(h) || h <= 0.0) {
            out.error = "slice height '" + item + "' is not a positive number (e.g. 0.5,1.2)";
            return out;
        }
        out.slices.push_back({h, 0.05});
    }
    if (out.slices.empty()) out.error = "no slice heights given (e.g. 0.5,1.2)";
    return out;
}

}  // namespace ariadne::mission
