#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace ariadne::registration {

/// Integer voxel coordinates packed into 63 bits (21 signed bits per axis: +-1,048,575 voxels,
/// i.e. +-105 km at 0.1 m). UINT64_MAX is never produced and marks empty hash slots.
using VoxelKey = std::uint64_t;

/// The empty-slot marker of VoxelHashTable.
inline constexpr VoxelKey kEmptyVoxelKey = std::numeric_limits<VoxelKey>::max();

/// Packs integer voxel coordinates (each within +-2^20).
inline VoxelKey PackVoxel(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
    constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;
    return (static_cast<VoxelKey>(ix & kMask) << 42) | (static_cast<VoxelKey>(iy & kMask) << 21) |
           static_cast<VoxelKey>(iz & kMask);
}

/// Integer coordinate of the voxel holding coordinate x (metres) for voxel size `inv_size` = 1/v.
inline std::int64_t VoxelCoord(double x, double inv_size) {
    return static_cast<std::int64_t>(std::floor(x * inv_size));
}

/// Key of the voxel holding point p.
inline VoxelKey VoxelOf(const Eigen::Vector3d& p, double inv_size) {
    return PackVoxel(VoxelCoord(p.x(), inv_size), VoxelCoord(p.y(), inv_size),
                     VoxelCoord(p.z(), inv_size));
}

/// An open-addressing hash table from voxel keys to 32-bit values (indices into the owner's
/// arrays): linear probing, power-of-two capacity kept at most half full, Fibonacci hashing.
/// Insert and lookup are O(1) expected; growing rehashes once per doubling (amortised O(1)).
class VoxelHashTable {
  public:
    /// Value returned by Find for absent keys.
    static constexpr std::uint32_t kAbsent = std::numeric_limits<std::uint32_t>::max();

    explicit VoxelHashTable(std::size_t expected = 16) { Rehash(CapacityFor(expected)); }

    /// The value stored for `key`, or kAbsent.
    std::uint32_t Find(VoxelKey key) const {
        for (std::size_t i = Slot(key);; i = (i + 1) & mask_) {
            if (keys_[i] == key) return values_[i];
            if (keys_[i] == kEmptyVoxelKey) return kAbsent;
        }
    }

    /// Inserts key -> value unless the key is present; returns the stored value and whether it
    /// was inserted.
    std::pair<std::uint32_t, bool> Insert(VoxelKey key, std::uint32_t value) {
        if (2 * (size_ + 1) > keys_.size()) Rehash(2 * keys_.size());
        for (std::size_t i = Slot(key);; i = (i + 1) & mask_) {
            if (keys_[i] == key) return {values_[i], false};
            if (keys_[i] == kEmptyVoxelKey) {
                keys_[i] = key;
                values_[i] = value;
                ++size_;
                return {value, true};
            }
        }
    }

    /// Keys stored; clear() removes them all (capacity stays).
    std::size_t size() const { return size_; }
    void clear() {
        std::fill(keys_.begin(), keys_.end(), kEmptyVoxelKey);
        size_ = 0;
    }

  private:
    static std::size_t CapacityFor(std::size_t n) {
        std::size_t c = 16;
        while (c < 2 * n) c *= 2;
        return c;
    }
    std::size_t Slot(VoxelKey key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
    }
    void Rehash(std::size_t capacity) {
        std::vector<VoxelKey> old_keys(capacity, kEmptyVoxelKey);
        std::vector<std::uint32_t> old_values(capacity, 0);
        old_keys.swap(keys_);
        old_values.swap(values_);
        mask_ = capacity - 1;
        shift_ = 64;
        for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
        size_ = 0;
        for (std::size_t i = 0; i < old_keys.size(); ++i) {
            if (old_keys[i] != kEmptyVoxelKey) Insert(old_keys[i], old_values[i]);
        }
    }

    std::vector<VoxelKey> keys_;
    std::vector<std::uint32_t> values_;
    std::size_t mask_ = 0;
    int shift_ = 64;
    std::size_t size_ = 0;
};

}  // namespace ariadne::registration
