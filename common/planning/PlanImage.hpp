#pragma once

#include <cstddef>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "planning/PlanResult.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/PlanningInput.hpp"

namespace ariadne::planning {

/// How the plan picture is drawn.
struct PlanImageConfig {
    double pixels_per_m = 40.0;  ///< scale, px/m (reduced so the picture stays within max_side_px)
    int max_side_px = 3000;      ///< longest side of the picture, px
    int margin_px = 30;          ///< white border, px
    double fan_radius_m = 3.0;   ///< radius of the drawn 180 deg fan at the chosen view, m
    RobotShapeConfig robot;      ///< footprint drawn at the robot and the view
};

/// A picture of one slice's plan like the paper's figure 4, x right and y up: free area grey,
/// seen edges black, unseen edges red (dashed), obstacle boxes brown (outlined when above the
/// robot), the robot blue, candidates
/// as dots shaded by their bound score (grey crosses where the footprint does not fit, grey dots
/// where the gain is too low, orange dots where the overlap is too small, red rings where
/// unreachable), the chosen view green with its fan and the
/// route. BGR, 8 bit. An empty or unknown slice gives a small picture saying so.
cv::Mat RenderPlan(const PlanningInput& input, const NextBestViewPlan& plan, std::size_t slice,
                   const PlanImageConfig& config = {});

/// Writes a picture as PNG. Returns an empty string on success, otherwise what went wrong.
std::string WritePng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace ariadne::planning
