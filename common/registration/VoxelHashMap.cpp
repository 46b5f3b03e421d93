#include "registration/VoxelHashMap.hpp"

#include <cmath>
#include <limits>

namespace ariadne::registration {

std::vector<std::string> Validate(const VoxelMapConfig& config) {
    std::vector<std::string> errors;
    if (!(config.voxel_size_m > 0.0)) errors.push_back("map.voxel_size_m must be > 0");
    if (config.levels < 1 || config.levels > 6) errors.push_back("map.levels must be in 1..6");
    if (config.max_points_per_voxel < 1 || config.max_points_per_voxel > 32) {
        errors.push_back("map.max_points_per_voxel must be in 1..32");
    }
    if (!(config.spacing_fraction >= 0.0 && config.spacing_fraction < 1.0)) {
        errors.push_back("map.spacing_fraction must be in [0, 1)");
    }
    return errors;
}

VoxelHashMap::VoxelHashMap(const VoxelMapConfig& config)
    : config_(config),
      capacity_(static_cast<std::size_t>(std::max(1, config.max_points_per_voxel))) {
    std::size_t capacity = capacity_;
    double edge = config.voxel_size_m;
    for (int l = 0; l < std::max(1, config.levels); ++l, edge *= 2.0) {
        Level level;
        level.edge_m = edge;
        level.inv_edge = 1.0 / edge;
        const double spacing = config.spacing_fraction * edge;
        level.min_spacing2 = static_cast<float>(spacing * spacing);
        level.capacity = capacity;
        capacity = std::min<std::size_t>(32, 2 * capacity);  // coarser voxels hold more
        levels_.push_back(std::move(level));
    }
}

bool VoxelHashMap::LevelAccepts(const Level& level, const Eigen::Vector3d& p) const {
    const std::uint32_t v = level.table.Find(VoxelOf(p, level.inv_edge));
    if (v == VoxelHashTable::kAbsent) return true;
    const std::size_t count = level.counts[v];
    if (count >= level.capacity) return false;
    const Eigen::Vector3f pf = p.cast<float>();
    const MapPoint* slot = &level.slots[v * level.capacity];
    for (std::size_t i = 0; i < count; ++i) {
        if ((slot[i].p - pf).squaredNorm() < level.min_spacing2) return false;
    }
    return true;
}

void VoxelHashMap::Insert(Level& level, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    const auto [v, inserted] = level.table.Insert(VoxelOf(p, level.inv_edge),
                                                  static_cast<std::uint32_t>(level.counts.size()));
    if (inserted) {
        level.counts.push_back(0);
        level.slots.resize(level.slots.size() + level.capacity);
    }
    level.slots[v * level.capacity + level.counts[v]] = {p.cast<float>(), n.cast<float>()};
    ++level.counts[v];
    ++level.num_points;
}

bool VoxelHashMap::WouldAccept(const Eigen::Vector3d& p) const {
    for (const Level& level : levels_) {
        if (LevelAccepts(level, p)) return true;
    }
    return false;
}

std::size_t VoxelHashMap::AddPoints(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<Eigen::Vector3d>& normals) {
    return AddPoints(points, [&normals](std::size_t i) {
        return i < normals.size() ? normals[i] : Eigen::Vector3d::Zero();
    });
}

std::size_t VoxelHashMap::AddPoints(const std::vector<Eigen::Vector3d>& points,
                                    const std::function<Eigen::Vector3d(std::size_t)>& normal_of) {
    std::size_t added = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        bool have_normal = false;
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        for (std::size_t l = 0; l < levels_.size(); ++l) {
            if (!LevelAccepts(levels_[l], points[i])) continue;
            if (!have_normal) {  // computed once, and only for points some level keeps
                n = normal_of(i);
                have_normal = true;
            }
            Insert(levels_[l], points[i], n);
            added += l == 0 ? 1 : 0;
        }
    }
    return added;
}

const VoxelHashMap::Level& VoxelHashMap::LevelFor(double max_distance_m) const {
    for (const Level& level : levels_) {
        if (max_distance_m <= level.edge_m + 1e-12) return level;
    }
    return levels_.back();
}

const VoxelHashMap::MapPoint* VoxelHashMap::Nearest(const Level& level, const Eigen::Vector3d& q,
                                                    double max_distance_m,
                                                    const Eigen::Vector3f* n_q, float min_cos_angle,
                                                    float& d2) const {
    const Eigen::Vector3f qf = q.cast<float>();
    // Every voxel the ball of radius d around q touches: [floor((q - d)/e), floor((q + d)/e)].
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        lo[a] = VoxelCoord(q(a) - max_distance_m, level.inv_edge);
        hi[a] = VoxelCoord(q(a) + max_distance_m, level.inv_edge);
    }
    float best = static_cast<float>(max_distance_m * max_distance_m);
    const MapPoint* best_point = nullptr;
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
            for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
                const std::uint32_t v = level.table.Find(PackVoxel(x, y, z));
                if (v == VoxelHashTable::kAbsent) continue;
                const MapPoint* slot = &level.slots[v * level.capacity];
                for (std::size_t i = 0, count = level.counts[v]; i < count; ++i) {
                    const float d = (slot[i].p - qf).squaredNorm();
                    if (d >= best) continue;
                    // Facing rule (Faces()): a known map normal must agree with the query's.
                    if (n_q != nullptr && slot[i].n.squaredNorm() > 0.5f &&
                        n_q->dot(slot[i].n) < min_cos_angle) {
                        continue;
                    }
                    best = d;
                    best_point = &slot[i];
                }
            }
        }
    }
    d2 = best;
    return best_point;
}

void VoxelHashMap::Find(const std::vector<Eigen::Vector3d>& queries,
                        const std::vector<Eigen::Vector3d>* normals, double max_distance_m,
                        double min_cos_angle, std::vector<Correspondence>& out) const {
    out.clear();
    const Level& level = LevelFor(max_distance_m);
    const float min_cos = static_cast<float>(min_cos_angle);
    for (std::size_t qi = 0; qi < queries.size(); ++qi) {
        Eigen::Vector3f n_q = Eigen::Vector3f::Zero();
        if (normals != nullptr) n_q = (*normals)[qi].cast<float>();
        const bool facing = n_q.squaredNorm() > 0.5f;  // unknown query normal: any point
        float d2 = 0.0f;
        const MapPoint* best =
            Nearest(level, queries[qi], max_distance_m, facing ? &n_q : nullptr, min_cos, d2);
        if (best == nullptr) continue;
        Correspondence c;
        c.source_index = static_cast<std::uint32_t>(qi);
        c.target_point = best->p.cast<double>();
        c.target_normal = best->n.cast<double>();
        c.distance2 = static_cast<double>(d2);
        out.push_back(c);
    }
}

void VoxelHashMap::FindCorrespondences(const std::vector<Eigen::Vector3d>& queries,
                                       double max_distance_m, std::vector<Correspondence>& out,
                                       const std::vector<Correspondence>* /*previous*/) const {
    Find(queries, nullptr, max_distance_m, -1.0, out);
}

void VoxelHashMap::FindFacingCorrespondences(const std::vector<Eigen::Vector3d>& queries,
                                             const std::vector<Eigen::Vector3d>& normals,
                                             double max_distance_m, double min_cos_angle,
                                             std::vector<Correspondence>& out,
                                             const std::vector<Correspondence>* /*previous*/) const {
    Find(queries, &normals, max_distance_m, min_cos_angle, out);
}

template <typename Field>
std::vector<Eigen::Vector3d> VoxelHashMap::Collect(int level, Field field) const {
    if (level < 0 || level >= static_cast<int>(levels_.size())) return {};
    const Level& l = levels_[static_cast<std::size_t>(level)];
    std::vector<Eigen::Vector3d> out;
    out.reserve(l.num_points);
    for (std::size_t v = 0; v < l.counts.size(); ++v) {
        for (std::size_t i = 0; i < l.counts[v]; ++i)
            out.push_back(field(l.slots[v * l.capacity + i]).template cast<double>());
    }
    return out;
}

std::vector<Eigen::Vector3d> VoxelHashMap::Points(int level) const {
    return Collect(level, [](const auto& slot) { return slot.p; });
}

std::vector<Eigen::Vector3d> VoxelHashMap::Normals(int level) const {
    return Collect(level, [](const auto& slot) { return slot.n; });
}

std::size_t VoxelHashMap::NumVoxels(int level) const {
    if (level < 0 || level >= static_cast<int>(levels_.size())) return 0;
    return levels_[static_cast<std::size_t>(level)].counts.size();
}

void VoxelHashMap::Clear() {
    for (Level& level : levels_) {
        level.table.clear();
        level.counts.clear();
        level.slots.clear();
        level.num_points = 0;
    }
}

}  // namespace ariadne::registration
