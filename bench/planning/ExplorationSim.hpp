#pragma once

// A simulated 2D exploration in the planner's own terms, for choosing c1 and c2 (bench only).
//
// The world is a known floor plan (free polygon with walls split into 0.25 m pieces, boxes).
// Its labels are the robot's knowledge: a piece is seen once a simulated scan ray has hit it
// (180 deg fan at 0.25 deg, 0.5..15 m, first hit only; boxes do not block the laser), unseen
// otherwise. This is a ray-cast seen/unseen model over the known plan, not a map built by a
// union of scan polygons (that is the mapping module's job). The robot may only drive where a
// scan ray has passed (the explored area, a 0.1 m raster), which the reachability check
// enforces together with the straight-segment footprint check of the tests.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "BenchMaps.hpp"
#include "PlanningFixtures.hpp"
#include "geometry/Angles.hpp"
#include "planning/CandidateSampler.hpp"
#include "planning/EdgeGrid.hpp"
#include "planning/NextBestView.hpp"
#include "planning/PlanImage.hpp"
#include "planning/ViewGain.hpp"

namespace ariadne::planning::bench {

struct World {
    std::string name;
    std::vector<geometry::LabeledPolygon> polygons;  ///< walls in <= 0.25 m pieces
    std::vector<geometry::OrientedBox> boxes;
    geometry::Pose2 start;
};

/// The world with every wall split into pieces of at most 0.25 m, all unseen.
inline World Prepared(World world) {
    const auto split = [](geometry::LabeledRing& ring) {
        SplitEdges(ring,
                   [](double length) { return static_cast<int>(std::ceil(length / 0.25 - 1e-9)); });
        ring.labels.assign(ring.vertices.size(), geometry::EdgeLabel::kUnseen);
    };
    for (auto& polygon : world.polygons) {
        split(polygon.outer);
        for (auto& hole : polygon.holes) split(hole);
    }
    return world;
}

/// The outcome of one simulated exploration.
struct ExplorationResult {
    int scans = 0;          ///< scans taken, the first included
    double coverage = 0.0;  ///< final share of wall length seen
    double path_m = 0.0, rotation_rad = 0.0;
    int scans_to[3] = {-1, -1, -1};  ///< scans to reach 90, 95, 99 % coverage (-1: never)
    double path_to95_m = 0.0, rotation_to95_rad = 0.0;
    std::string stop;      ///< status that ended the run
    double plan_ms = 0.0;  ///< total planning time
};

class ExplorationSim {
  public:
    explicit ExplorationSim(World world)
        : world_(Prepared(std::move(world))),
          truth_(std::make_shared<EdgeGrid>(SliceEdges(world_.polygons))) {
        for (auto& polygon : world_.polygons) {
            for (auto& label : polygon.outer.labels) labels_.push_back(&label);
            for (auto& hole : polygon.holes) {
                for (auto& label : hole.labels) labels_.push_back(&label);
            }
        }
        lo_ = truth_->Origin();
        cols_ = static_cast<int>(std::ceil(truth_->Cols() * truth_->CellSize() / kCell)) + 1;
        rows_ = static_cast<int>(std::ceil(truth_->Rows() * truth_->CellSize() / kCell)) + 1;
        explored_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
        for (const auto& e : truth_->Edges()) total_m_ += (e.b - e.a).norm();
    }

    /// Explores until no view is left or max_scans; trace != nullptr prints every step there.
    ExplorationResult Run(const PlanningConfig& config, int max_scans, std::FILE* trace = nullptr) {
        ExplorationResult result;
        geometry::Pose2 pose = world_.start;
        const double marks[3] = {0.90, 0.95, 0.99};
        for (result.scans = 1;; ++result.scans) {
            Scan(pose);
            result.coverage = Coverage();
            for (int m = 0; m < 3; ++m) {
                if (result.scans_to[m] < 0 && result.coverage >= marks[m]) {
                    result.scans_to[m] = result.scans;
                    if (m == 1)
                        result.path_to95_m = result.path_m,
                        result.rotation_to95_rad = result.rotation_rad;
                }
            }
            if (result.scans >= max_scans) {
                result.stop = "max_scans";
                break;
            }
            PlanningInput input;
            input.slices.push_back({0.5, world_.polygons});
            input.boxes = world_.boxes;
            input.T_map_robot = pose;
            PlanningConfig step = config;  // a new candidate draw every step, as the mission does
            step.seed = DeriveSeed(config.seed, static_cast<std::uint64_t>(result.scans));
            const NextBestViewPlan plan = PlanNextBestView(input, step, Check());
            result.plan_ms += plan.planning_time_ms;
            if (trace) {
                std::fprintf(trace,
                             "scan %2d at (%5.2f, %5.2f, %4.0f deg) coverage %.3f -> %s: %s\n",
                             result.scans, pose.x_m, pose.y_m,
                             pose.yaw_rad * 180 / std::numbers::pi, result.coverage,
                             std::string(ToString(plan.status)).c_str(), plan.reason.c_str());
            }
            if (trace && !plan.has_view && !plan.slices.empty()) {
                std::map<std::string, int> reasons;
                for (const Candidate& c : plan.slices[0].candidates)
                    ++reasons[std::string(ToString(c.status)) + ": " + c.reason.substr(0, 70)];
                for (const auto& [reason, count] : reasons)
                    std::fprintf(trace, "    %3d x %s\n", count, reason.c_str());
                const char* png = std::getenv("ARIADNE_TRACE_PNG");
                if (png && plan.status == PlanStatus::kNoReachableView)
                    WritePng(png, RenderPlan(input, plan, 0));
            }
            if (!plan.has_view) {
                result.stop = std::string(ToString(plan.status));
                break;
            }
            result.path_m += plan.path_length_m;
            result.rotation_rad += plan.rotation_rad;
            pose = plan.T_map_view;
        }
        return result;
    }

  private:
    static constexpr double kCell = 0.1;

    // The scan: marks the first piece each ray hits within range, and the cells it passes.
    void Scan(const geometry::Pose2& pose) {
        LaserConfig laser;
        laser.angular_step_deg = 0.25;
        const RayFan fan = MakeRayFan(laser);
        RayHits hits;
        CastFullTurn(*truth_, fan, pose.Translation(), 15.0, hits);
        const int first = static_cast<int>(
            std::lround(geometry::WrapToTwoPi(pose.yaw_rad - std::numbers::pi / 2) / fan.step_rad));
        for (int j = 0; j < fan.window_rays; ++j) {
            const int k = (first + j) % fan.num_rays;
            const double range = hits.edge[k] >= 0 ? hits.range_m[k] : 15.0;
            for (double t = 0.0; t <= range; t += 0.5 * kCell)
                Mark(pose.Translation() + t * fan.dir[k]);
            if (hits.edge[k] >= 0 && range >= 0.5)
                *labels_[hits.edge[k]] = geometry::EdgeLabel::kSeen;
        }
    }

    void Mark(const Eigen::Vector2d& p) {
        const int c = static_cast<int>((p.x() - lo_.x()) / kCell),
                  r = static_cast<int>((p.y() - lo_.y()) / kCell);
        if (c >= 0 && r >= 0 && c < cols_ && r < rows_)
            explored_[static_cast<std::size_t>(r) * cols_ + c] = 1;
    }

    bool Explored(const Eigen::Vector2d& p) const {
        const int c = static_cast<int>((p.x() - lo_.x()) / kCell),
                  r = static_cast<int>((p.y() - lo_.y()) / kCell);
        return c >= 0 && r >= 0 && c < cols_ && r < rows_ &&
               explored_[static_cast<std::size_t>(r) * cols_ + c];
    }

    double Coverage() const {
        double seen = 0.0;
        for (std::size_t i = 0; i < labels_.size(); ++i) {
            if (*labels_[i] == geometry::EdgeLabel::kSeen)
                seen += (truth_->Edges()[i].b - truth_->Edges()[i].a).norm();
        }
        return seen / total_m_;
    }

    ReachabilityCheck Check() const {
        auto footprint = test::StraightSegmentCheck::For(test::OneSlice({}, {}, world_.boxes),
                                                         RobotShapeConfig{});
        footprint.grid = truth_;
        return [this, footprint](const geometry::Pose2& from, const geometry::Pose2& to) {
            const Eigen::Vector2d a = from.Translation(), b = to.Translation();
            const int steps = std::max(1, static_cast<int>((b - a).norm() / kCell));
            for (int i = 0; i <= steps; ++i) {
                if (!Explored(a + (b - a) * (static_cast<double>(i) / steps))) {
                    return Reachability{false, "leaves the explored area", std::nan(""),
                                        std::nan("")};
                }
            }
            return footprint(from, to);
        };
    }

    World world_;
    std::shared_ptr<const EdgeGrid> truth_;
    std::vector<geometry::EdgeLabel*> labels_;  // same order as truth_->Edges()
    Eigen::Vector2d lo_;
    int cols_ = 0, rows_ = 0;
    std::vector<std::uint8_t> explored_;
    double total_m_ = 0.0;
};

}  // namespace ariadne::planning::bench
