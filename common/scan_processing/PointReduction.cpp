#include "scan_processing/PointReduction.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace ariadne::scan_processing {
namespace {

// Voxel coordinates packed into 63 bits (21 per axis: +-1M voxels, +-50 km at 5 cm).
std::uint64_t VoxelKey(const Eigen::Vector3d& p, double inv_size) {
    constexpr std::int64_t kOffset = 1 << 20;
    constexpr std::int64_t kMax = (1 << 21) - 1;
    const auto axis = [&](double v) {
        const auto i = static_cast<std::int64_t>(std::floor(v * inv_size)) + kOffset;
        return static_cast<std::uint64_t>(std::clamp<std::int64_t>(i, 0, kMax));
    };
    return (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
}

std::uint64_t Mix(std::uint64_t k) {  // splitmix64 finaliser
    k ^= k >> 30;
    k *= 0xbf58476d1ce4e5b9ULL;
    k ^= k >> 27;
    k *= 0x94d049bb133111ebULL;
    return k ^ (k >> 31);
}

// Open-addressing map from voxel key to voxel index, kept below 70 % load so that it stays
// small (cache-resident) for the few thousand voxels of a scan.
class VoxelTable {
  public:
    explicit VoxelTable(std::size_t expected) : mask_(std::bit_ceil(2 * expected + 16) - 1) {
        entries_.assign(mask_ + 1, Entry{});
    }
    // Index of the voxel with this key; `next` if the key is new (then it is stored as such).
    std::uint32_t FindOrInsert(std::uint64_t key, std::uint32_t next) {
        if (10 * (size_ + 1) > 7 * (mask_ + 1)) Grow();
        std::size_t h = Mix(key) & mask_;
        while (entries_[h].voxel != kEmpty && entries_[h].key != key) h = (h + 1) & mask_;
        if (entries_[h].voxel == kEmpty) {
            entries_[h] = {key, next};
            ++size_;
        }
        return entries_[h].voxel;
    }

  private:
    static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
    struct Entry {
        std::uint64_t key = 0;
        std::uint32_t voxel = kEmpty;
    };
    void Grow() {
        std::vector<Entry> old = std::move(entries_);
        mask_ = 2 * (mask_ + 1) - 1;
        entries_.assign(mask_ + 1, Entry{});
        for (const Entry& e : old) {
            if (e.voxel == kEmpty) continue;
            std::size_t h = Mix(e.key) & mask_;
            while (entries_[h].voxel != kEmpty) h = (h + 1) & mask_;
            entries_[h] = e;
        }
    }
    std::size_t mask_;
    std::size_t size_ = 0;
    std::vector<Entry> entries_;
};

template <typename Point>
ReducedCloud Reduce(const std::vector<Point>& points, double voxel_size_m) {
    ReducedCloud out;
    out.voxel_size_m = std::max(0.0, voxel_size_m);
    const auto keep = [&](const Eigen::Vector3d& p, std::size_t i, std::size_t voxel) {
        if (voxel == out.points.size()) {
            out.points.push_back(p);
            out.counts.push_back(1);
            out.sources.push_back(static_cast<std::uint32_t>(i));
        } else {
            out.points[voxel] += p;
            ++out.counts[voxel];
        }
    };
    if (voxel_size_m <= 0.0) {
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (points[i].allFinite())
                keep(points[i].template cast<double>(), i, out.points.size());
        }
        return out;
    }
    const double inv = 1.0 / voxel_size_m;
    VoxelTable table(points.size() / 2);  // typical scans: one voxel per two returns at 5 cm
    out.points.reserve(points.size() / 2);
    out.counts.reserve(points.size() / 2);
    out.sources.reserve(points.size() / 2);
    std::uint64_t last_key = ~0ULL;  // neighbouring returns of a scan mostly share a voxel
    std::size_t last_voxel = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!points[i].allFinite()) continue;
        const Eigen::Vector3d p = points[i].template cast<double>();
        const std::uint64_t key = VoxelKey(p, inv);
        if (key != last_key) {
            last_voxel = table.FindOrInsert(key, static_cast<std::uint32_t>(out.points.size()));
            last_key = key;
        }
        keep(p, i, last_voxel);
    }
    for (std::size_t v = 0; v < out.points.size(); ++v)
        out.points[v] /= static_cast<double>(out.counts[v]);
    return out;
}

}  // namespace

ReducedCloud VoxelReduce(const std::vector<Eigen::Vector3f>& points, double voxel_size_m) {
    return Reduce(points, voxel_size_m);
}

ReducedCloud VoxelReduce(const std::vector<Eigen::Vector3d>& points, double voxel_size_m) {
    return Reduce(points, voxel_size_m);
}

ReducedCloud VoxelReduce(const geometry::PointCloud& cloud, double voxel_size_m) {
    return Reduce(cloud.points, voxel_size_m);
}

geometry::PointCloud ToPointCloud(const ReducedCloud& reduced) {
    geometry::PointCloud cloud;
    cloud.points = reduced.points;
    return cloud;
}

}  // namespace ariadne::scan_processing
