#include "scan_processing/ResidualMarking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing {
namespace {

// Grid neighbours a region grows over: 4-neighbours and the next-but-one (across a dropout).
constexpr int kGrowOffsets[8][2] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0},
                                    {0, 2}, {0, -2}, {2, 0}, {-2, 0}};

bool InWallBand(const Eigen::Vector3d& p, const WallGroup& g, const SegmentationConfig& c,
                bool bounded) {
    const double in_front = g.normal.dot(p) - g.offset_m;
    // No limit in z: a wall runs from floor to ceiling even where furniture hides its foot.
    if (in_front > c.wall_band_front_m || in_front < -c.wall_band_back_m) return false;
    const double u = (p - g.origin_m).dot(g.axis);
    return !bounded ||
           (u >= g.u_min_m - c.wall_band_margin_m && u <= g.u_max_m + c.wall_band_margin_m);
}

int WallBandGroup(const Eigen::Vector3d& p, const ClassificationResult& classes,
                  const SegmentationConfig& c) {
    for (std::size_t k = 0; k < classes.groups.size(); ++k) {
        if (classes.groups[k].is_wall && InWallBand(p, classes.groups[k], c, true)) {
            return static_cast<int>(k);
        }
    }
    return -1;
}

// What explains one return, or -1 when nothing does (then it is left for clustering).
enum class Explained { kSurface, kBelowFloor, kFloorBand, kCeilingBand, kWallBand, kNothing };

Explained Explain(const SegmentationInput& in, const SegmentationConfig& c, std::size_t i,
                  const Eigen::Vector3d& p, CellStates& st) {
    const int line = in.cell_line[i];
    const int surface = line >= 0 ? in.lines[static_cast<std::size_t>(line)].surface : -1;
    if (surface >= 0) {
        const Surface& s = in.surfaces[static_cast<std::size_t>(surface)];
        if (s.surface_class == SurfaceClass::kWall) st.wall_of_cell[i] = s.wall_group;
        if (s.surface_class == SurfaceClass::kFloor) st.floor[i] = 1;
        if (s.surface_class != SurfaceClass::kOther) return Explained::kSurface;
    }
    if (p.z() < -c.floor_band_m) return Explained::kBelowFloor;
    if (p.z() < c.floor_band_m) {
        st.floor[i] = 1;
        return Explained::kFloorBand;
    }
    if (in.classification.ceiling_found &&
        p.z() > in.classification.ceiling_z_m - c.ceiling_band_m) {
        return Explained::kCeilingBand;
    }
    st.wall_of_cell[i] = WallBandGroup(p, in.classification, c);
    return st.wall_of_cell[i] >= 0 ? Explained::kWallBand : Explained::kNothing;
}

// Step 1: returns on floor, ceiling and wall lines or in their bands (level frame).
void MarkBands(const SegmentationInput& in, const SegmentationConfig& c, SegmentationStats& stats,
               CellStates& st) {
    const std::size_t cells = in.cell_points_robot.size();
    st.level_points.assign(cells,
                           Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    st.parent.assign(cells, -1);
    st.wall_of_cell.assign(cells, -1);
    st.floor.assign(cells, 0);
    for (std::size_t i = 0; i < cells; ++i) {
        const Eigen::Vector3f& q = in.cell_points_robot[i];
        if (!q.allFinite()) continue;
        st.level_points[i] = in.T_level_robot * q.cast<double>();
        switch (Explain(in, c, i, st.level_points[i], st)) {
            case Explained::kSurface:
                ++stats.explained_by_surfaces;
                break;
            case Explained::kBelowFloor:
                ++stats.below_floor;
                break;
            case Explained::kFloorBand:
                ++stats.floor_band;
                break;
            case Explained::kCeilingBand:
                ++stats.ceiling_band;
                break;
            case Explained::kWallBand:
                ++stats.wall_band;
                break;
            case Explained::kNothing:
                st.parent[i] = static_cast<int>(i);
                ++stats.residual;
                break;
        }
    }
}

// Grows a region from its seeds over grid neighbours that are still unexplained and that
// `accept(from, to)` admits; returns how many cells joined.
template <typename Accept, typename Join>
int Grow(const SegmentationInput& in, std::vector<int> queue, CellStates& st, Accept accept,
         Join join) {
    const int slices = in.rays.Slices(), rays = in.rays.PointsPerSlice();
    int joined = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int cell = queue[head];
        for (const auto& o : kGrowOffsets) {
            const int ns = cell / rays + o[0], np = cell % rays + o[1];
            if (ns < 0 || ns >= slices || np < 0 || np >= rays) continue;
            const auto n = static_cast<std::size_t>(ns * rays + np);
            if (st.parent[n] < 0 || !accept(static_cast<std::size_t>(cell), n)) continue;
            st.parent[n] = -1;
            join(static_cast<std::size_t>(cell), n);
            ++joined;
            queue.push_back(static_cast<int>(n));
        }
    }
    return joined;
}

// Step 1b: walls seen at grazing incidence yield no slice lines, but their returns stay grid
// neighbours of the wall's lines: grow every wall over neighbouring returns in its band.
void GrowWalls(const SegmentationInput& in, const SegmentationConfig& c, SegmentationStats& stats,
               CellStates& st) {
    std::vector<int> seeds;
    for (std::size_t i = 0; i < st.wall_of_cell.size(); ++i) {
        if (st.wall_of_cell[i] >= 0) seeds.push_back(static_cast<int>(i));
    }
    const auto accept = [&](std::size_t from, std::size_t to) {
        const auto& wall =
            in.classification.groups[static_cast<std::size_t>(st.wall_of_cell[from])];
        return InWallBand(st.level_points[to], wall, c, false);
    };
    const auto join = [&](std::size_t from, std::size_t to) {
        st.wall_of_cell[to] = st.wall_of_cell[from];
    };
    const int joined = Grow(in, std::move(seeds), st, accept, join);
    stats.residual -= joined;
    stats.wall_band += joined;
}

// Step 1c: a real floor is not exactly the fitted plane (calibration, slight curvature), so
// far away its returns rise above the floor band. Grow the floor over grid neighbours while the
// slope between them stays below floor_max_slope_deg (range-image ground labelling in the
// spirit of Bogoslavskyi & Stachniss): the foot of an object rises steeply. The slope also
// holds from the floor-band return the region grew from: step by step, floor_step_m of noise
// each time would let the floor climb a vertical face whose rows lie less than that apart (a
// 0.2 m box seen by rays 60 deg to the side, where the slices rise 2 cm apart on its face).
void GrowFloor(const SegmentationInput& in, const SegmentationConfig& c, SegmentationStats& stats,
               CellStates& st) {
    std::vector<int> seeds;
    std::vector<int> seed_of(st.floor.size(), -1);
    for (std::size_t i = 0; i < st.floor.size(); ++i) {
        if (!st.floor[i]) continue;
        seeds.push_back(static_cast<int>(i));
        seed_of[i] = static_cast<int>(i);
    }
    const double slope = std::tan(geometry::DegToRad(c.floor_max_slope_deg));
    const auto flat_enough = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
        // Over a long run the allowance would let the floor jump onto a flat low top seen
        // past a depth jump (a 0.2 m box far away); a real floor rises little over any run.
        const double run = std::min((q - p).head<2>().norm(), c.floor_max_grow_run_m);
        return std::abs(q.z() - p.z()) <= c.floor_step_m + slope * run;
    };
    const auto accept = [&](std::size_t from, std::size_t to) {
        const Eigen::Vector3d& q = st.level_points[to];
        const Eigen::Vector3d& seed = st.level_points[static_cast<std::size_t>(seed_of[from])];
        return q.z() <= c.floor_max_grow_z_m && flat_enough(st.level_points[from], q) &&
               q.z() - seed.z() <= c.floor_step_m + slope * (q - seed).head<2>().norm();
    };
    const auto join = [&](std::size_t from, std::size_t to) {
        st.floor[to] = 1;
        seed_of[to] = seed_of[from];
    };
    const int joined = Grow(in, std::move(seeds), st, accept, join);
    stats.residual -= joined;
    stats.floor_band += joined;
}

}  // namespace

CellStates MarkExplained(const SegmentationInput& input, const SegmentationConfig& config,
                         SegmentationStats& stats) {
    CellStates states;
    MarkBands(input, config, stats, states);
    GrowWalls(input, config, stats, states);
    GrowFloor(input, config, stats, states);
    return states;
}

}  // namespace ariadne::scan_processing
