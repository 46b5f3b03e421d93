#pragma once

#include <string>
#include <vector>

#include "common/scan_processing/SyntheticScene.hpp"
#include "scan_processing/ScanProcessingResult.hpp"

namespace ariadne::scan_processing::test {

/// Samples seen at a shallower incidence are not counted as measurable: a laser spot there is
/// smeared over more than 11 times its width.
inline constexpr double kMinMeasurableIncidenceDeg = 5.0;

/// How well the boxes of one result cover one ground-truth object.
struct ObjectCoverage {
    std::string name;
    bool table = false;
    int visible_samples = 0;              ///< dense visible surface samples, any incidence
    int covered_samples = 0;              ///< of them inside some box
    int measurable_samples = 0;           ///< visible samples seen at >= kMinMeasurableIncidenceDeg
    int measurable_covered = 0;           ///< of them inside some box
    double nearest_m = 0.0;               ///< nearest visible sample from the scanner, m
    double z_min_m = 0.0;                 ///< bottom of the object, m
    bool top_corners_in_one_box = false;  ///< the 4 corners of its footprint, at the floor and at
                                          ///< its top, inside one single box

    double Fraction() const {
        return visible_samples ? double(covered_samples) / visible_samples : 1.0;
    }
    double MeasurableFraction() const {
        return measurable_samples ? double(measurable_covered) / measurable_samples : 1.0;
    }
};

/// How one box relates to the ground truth.
struct BoxVerdict {
    int majority_label = kLabelNothing;  ///< most frequent true label of its cells
    double structure_fraction = 0.0;     ///< fraction of its cells on floor, walls or ceiling
    double area_ratio = 0.0;  ///< box footprint area / true footprint area of its objects
    double excess_m = 0.0;    ///< farthest box corner from those objects' footprints, m
};

struct SceneEvaluation {
    std::vector<ObjectCoverage> objects;
    std::vector<BoxVerdict> boxes;
};

/// Evaluates `result` (scan of `scene` from T_world_robot, cell labels from SyntheticScene::Scan).
/// A box's objects are those with at least 10 % of their visible samples inside it.
SceneEvaluation Evaluate(const SyntheticScene& scene, const ScanProcessingResult& result,
                         const geometry::ScannerGeometry& geometry,
                         const geometry::Pose2& T_world_robot, const std::vector<int>& labels,
                         double sample_step_deg);

}  // namespace ariadne::scan_processing::test
