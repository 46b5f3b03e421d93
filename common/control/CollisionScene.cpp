#include "control/CollisionScene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ariadne::control {
namespace {

struct Frame {  // a footprint prepared for the tests
    Eigen::Vector2d center, axis_x, axis_y, half;
};

Frame MakeFrame(const geometry::OrientedBox& b) {
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    return {b.center_xy, {c, s}, {-s, c}, b.half_extent};
}

void Bounds(const Frame& f, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
    const Eigen::Vector2d r(
        f.half.x() * std::abs(f.axis_x.x()) + f.half.y() * std::abs(f.axis_y.x()),
        f.half.x() * std::abs(f.axis_x.y()) + f.half.y() * std::abs(f.axis_y.y()));
    *lo = f.center - r;
    *hi = f.center + r;
}

double Radius(const Eigen::Vector2d& ax, const Eigen::Vector2d& ay, const Eigen::Vector2d& half,
              const Eigen::Vector2d& axis) {
    return half.x() * std::abs(ax.dot(axis)) + half.y() * std::abs(ay.dot(axis));
}

// Separating axis test of two rectangles; touching counts as overlap.
template <typename A, typename B>
bool Overlap(const A& a, const B& b) {
    const Eigen::Vector2d d = b.center - a.center;
    for (const Eigen::Vector2d& axis : {a.axis_x, a.axis_y, b.axis_x, b.axis_y}) {
        if (std::abs(d.dot(axis)) >
            Radius(a.axis_x, a.axis_y, a.half, axis) + Radius(b.axis_x, b.axis_y, b.half, axis)) {
            return false;
        }
    }
    return true;
}

// Segment p0-p1 against the rectangle [-half, half] (its own frame): slab clipping, exact,
// boundary included.
bool SegmentTouchesRect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                        const Eigen::Vector2d& half) {
    double t0 = 0.0, t1 = 1.0;
    const Eigen::Vector2d d = p1 - p0;
    for (int k = 0; k < 2; ++k) {
        if (d[k] == 0.0) {
            if (std::abs(p0[k]) > half[k]) return false;
            continue;
        }
        double ta = (-half[k] - p0[k]) / d[k], tb = (half[k] - p0[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

bool SegmentTouchesFrame(const Frame& f, const geometry::LabeledSegment& s) {
    const auto local = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d d = p - f.center;
        return Eigen::Vector2d(d.dot(f.axis_x), d.dot(f.axis_y));
    };
    return SegmentTouchesRect(local(s.a), local(s.b), f.half);
}

}  // namespace

std::vector<std::string> Validate(const SceneConfig& config) {
    std::vector<std::string> errors;
    if (!(config.cell_size_m > 0.0)) errors.push_back("scene.cell_size_m must be > 0");
    if (!(config.robot_height_m > 0.0)) errors.push_back("scene.robot_height_m must be > 0");
    if (config.max_cells < 1) errors.push_back("scene.max_cells must be >= 1");

    return errors;
}

CollisionScene::CollisionScene(const std::vector<geometry::OrientedBox>& boxes,
                               std::optional<geometry::LabeledPolygon> free_space,
                               std::vector<geometry::LabeledSegment> extra_edges,
                               const SceneConfig& config)
    : free_space_(std::move(free_space)) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const geometry::OrientedBox& b = boxes[i];
        // Only what reaches into the robot's height band (0, h) can touch it.
        if (!(b.z_min_m < config.robot_height_m && b.z_max_m > 0.0)) continue;
        const Frame f = MakeFrame(b);
        boxes_.push_back({f.center, f.axis_x, f.axis_y, f.half, i});
    }
    if (free_space_) edges_ = geometry::Edges(*free_space_);
    edges_.insert(edges_.end(), extra_edges.begin(), extra_edges.end());
    BuildGrid(config);
}

// Compressed rows: items of cell c are ids[start[c] .. start[c + 1]). cells_of(i, add) calls
// add(c) for every cell c that item i is in; run twice (count, then fill).
template <typename CellsOf>
void FillRows(std::size_t cells, std::size_t count, const CellsOf& cells_of,
              std::vector<std::uint32_t>* start, std::vector<std::uint32_t>* ids) {
    start->assign(cells + 1, 0);
    for (std::size_t i = 0; i < count; ++i) cells_of(i, [&](std::size_t c) { ++(*start)[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c) (*start)[c + 1] += (*start)[c];
    ids->resize((*start)[cells]);
    std::vector<std::uint32_t> cursor(start->begin(), start->end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
        cells_of(i, [&](std::size_t c) { (*ids)[cursor[c]++] = static_cast<std::uint32_t>(i); });
    }
}

void CollisionScene::BuildGrid(const SceneConfig& config) {
    if (boxes_.empty() && edges_.empty()) return;
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> box_bounds;
    for (const Box& b : boxes_) {
        Eigen::Vector2d blo, bhi;
        Bounds({b.center, b.axis_x, b.axis_y, b.half}, &blo, &bhi);
        box_bounds.emplace_back(blo, bhi);
        lo = lo.cwiseMin(blo);
        hi = hi.cwiseMax(bhi);
    }
    for (const auto& e : edges_) {
        lo = lo.cwiseMin(e.a.cwiseMin(e.b));
        hi = hi.cwiseMax(e.a.cwiseMax(e.b));
    }
    SizeGrid(lo, hi, config);
    const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    FillRows(
        cells, boxes_.size(),
        [&](std::size_t i, auto&& add) {
            int x0, y0, x1, y1;
            if (!CellRange(box_bounds[i].first, box_bounds[i].second, &x0, &y0, &x1, &y1)) return;
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) add(static_cast<std::size_t>(y * nx_ + x));
        },
        &box_start_, &box_ids_);
    const Eigen::Vector2d half = Eigen::Vector2d::Constant(0.5 * cell_m_ * (1.0 + 1e-9));
    FillRows(
        cells, edges_.size(),
        [&](std::size_t i, auto&& add) {
            const auto& e = edges_[i];
            int x0, y0, x1, y1;
            if (!CellRange(e.a.cwiseMin(e.b), e.a.cwiseMax(e.b), &x0, &y0, &x1, &y1)) return;
            for (int y = y0; y <= y1; ++y) {
                for (int x = x0; x <= x1; ++x) {
                    // Only the cells the segment crosses (a long diagonal wall is not its box).
                    const Eigen::Vector2d c = origin_ + cell_m_ * Eigen::Vector2d(x + 0.5, y + 0.5);
                    if (SegmentTouchesRect(e.a - c, e.b - c, half))
                        add(static_cast<std::size_t>(y * nx_ + x));
                }
            }
        },
        &edge_start_, &edge_ids_);
}

void CollisionScene::SizeGrid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                              const SceneConfig& config) {
    cell_m_ = config.cell_size_m;
    const Eigen::Vector2d extent = hi - lo;
    while ((std::floor(extent.x() / cell_m_) + 1) * (std::floor(extent.y() / cell_m_) + 1) >
           static_cast<double>(config.max_cells)) {
        cell_m_ *= 2.0;
    }
    origin_ = lo;
    nx_ = static_cast<int>(std::floor(extent.x() / cell_m_)) + 1;
    ny_ = static_cast<int>(std::floor(extent.y() / cell_m_)) + 1;
}

bool CollisionScene::CellRange(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int* x0,
                               int* y0, int* x1, int* y1) const {
    if (nx_ == 0) return false;
    const Eigen::Vector2d a = (lo - origin_) / cell_m_, b = (hi - origin_) / cell_m_;
    if (b.x() < 0.0 || b.y() < 0.0 || a.x() >= nx_ || a.y() >= ny_) return false;
    *x0 = std::max(0, static_cast<int>(std::floor(a.x())));
    *y0 = std::max(0, static_cast<int>(std::floor(a.y())));
    *x1 = std::min(nx_ - 1, static_cast<int>(std::floor(b.x())));
    *y1 = std::min(ny_ - 1, static_cast<int>(std::floor(b.y())));
    return true;
}

template <typename Visit>
void CollisionScene::ForEachHit(const geometry::OrientedBox& footprint, Visit&& visit) const {
    const Frame f = MakeFrame(footprint);
    Eigen::Vector2d lo, hi;
    Bounds(f, &lo, &hi);
    int x0, y0, x1, y1;
    if (!CellRange(lo, hi, &x0, &y0, &x1, &y1)) return;
    // An item in several cells may be visited more than once; cheaper than deduplicating.
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const std::size_t c = static_cast<std::size_t>(y * nx_ + x);
            for (std::uint32_t k = box_start_[c]; k < box_start_[c + 1]; ++k) {
                const Box& b = boxes_[box_ids_[k]];
                if (Overlap(f, b) && !visit(SceneHit{HitKind::kBox, b.source})) return;
            }
            for (std::uint32_t k = edge_start_[c]; k < edge_start_[c + 1]; ++k) {
                if (SegmentTouchesFrame(f, edges_[edge_ids_[k]]) &&
                    !visit(SceneHit{HitKind::kEdge, edge_ids_[k]})) {
                    return;
                }
            }
        }
    }
}

SceneHit CollisionScene::Check(const geometry::OrientedBox& footprint) const {
    SceneHit first;
    ForEachHit(footprint, [&](const SceneHit& hit) {
        first = hit;
        return false;
    });
    return first;
}

std::vector<SceneHit> CollisionScene::CheckAll(const geometry::OrientedBox& footprint) const {
    std::vector<SceneHit> hits;
    ForEachHit(footprint, [&](const SceneHit& hit) {
        hits.push_back(hit);
        return true;
    });
    const auto order = [](const SceneHit& a, const SceneHit& b) {
        return std::pair(a.kind != HitKind::kBox, a.index) <
               std::pair(b.kind != HitKind::kBox, b.index);
    };
    std::sort(hits.begin(), hits.end(), order);
    hits.erase(std::unique(hits.begin(), hits.end(),
                           [](const SceneHit& a, const SceneHit& b) {
                               return a.kind == b.kind && a.index == b.index;
                           }),
               hits.end());
    return hits;
}

double CollisionScene::Penetration(const geometry::OrientedBox& footprint,
                                   const SceneHit& hit) const {
    const Frame f = MakeFrame(footprint);
    Frame other;
    if (hit.kind == HitKind::kBox) {
        const auto it = std::find_if(boxes_.begin(), boxes_.end(),
                                     [&](const Box& b) { return b.source == hit.index; });
        if (it == boxes_.end()) return 0.0;
        other = {it->center, it->axis_x, it->axis_y, it->half};
    } else if (hit.kind == HitKind::kEdge && hit.index < edges_.size()) {
        // A segment is a rectangle of zero width along its direction.
        const geometry::LabeledSegment& e = edges_[hit.index];
        const Eigen::Vector2d d = e.b - e.a;
        const double length = d.norm();
        const Eigen::Vector2d ax = length > 0.0 ? Eigen::Vector2d(d / length)
                                                : Eigen::Vector2d::UnitX();
        other = {0.5 * (e.a + e.b), ax, {-ax.y(), ax.x()}, {0.5 * length, 0.0}};
    } else {
        return 0.0;
    }
    // Separating axis theorem: the overlap along the axis where it is least is the depth.
    double depth = std::numeric_limits<double>::infinity();
    const Eigen::Vector2d d = other.center - f.center;
    for (const Eigen::Vector2d& axis : {f.axis_x, f.axis_y, other.axis_x, other.axis_y}) {
        const double overlap = Radius(f.axis_x, f.axis_y, f.half, axis) +
                               Radius(other.axis_x, other.axis_y, other.half, axis) -
                               std::abs(d.dot(axis));
        depth = std::min(depth, overlap);
    }
    return std::max(0.0, depth);
}

bool CollisionScene::InsideFreeSpace(const Eigen::Vector2d& p_map) const {
    return !free_space_ || geometry::PointInPolygon(*free_space_, p_map);
}

}  // namespace ariadne::control
