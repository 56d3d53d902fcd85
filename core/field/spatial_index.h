#pragma once
#include "field/box.h"

#include <cstdint>
#include <vector>

namespace mv {

// A uniform grid over the influence spheres' bounds: each bin lists the balls whose influence sphere's
// bounding box meets it, so a point or a small box costs O(balls nearby), not O(all balls).
class SpatialIndex {
public:
    SpatialIndex() = default;
    explicit SpatialIndex(const std::vector<Ball>& balls);

    // Balls whose influence sphere may contain p (a superset; the caller tests the distance).
    const std::vector<uint32_t>& candidatesAt(const Vec3& p) const;

    // Calls fn(j) once for every ball whose influence-sphere box meets the given box. Not thread safe:
    // it marks balls in a shared array to report each once.
    template <typename Fn>
    void forEachInBox(const Box& box, Fn&& fn) const;

private:
    int binOf(double x, int axis) const;
    // The bins are stored x fastest; indices are non-negative once binOf clamped them.
    size_t binIndex(int i, int j, int k) const
    {
        return (size_t(k) * size_t(dims_[1]) + size_t(j)) * size_t(dims_[0]) + size_t(i);
    }

    Vec3 origin_ = Vec3::Zero();
    double binSize_ = 1;
    int dims_[3] = {0, 0, 0};
    std::vector<std::vector<uint32_t>> binLists_; // ball ids per bin, x fastest
    mutable std::vector<uint32_t> stamp_;         // per-ball marks for de-duplication (single-threaded use)
    mutable uint32_t epoch_ = 0;
    std::vector<uint32_t> empty_;
};

template <typename Fn>
void SpatialIndex::forEachInBox(const Box& box, Fn&& fn) const
{
    if (binLists_.empty())
        return;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        lo[a] = binOf(box.lo[a], a);
        hi[a] = binOf(box.hi[a], a);
    }
    if (++epoch_ == 0) {
        std::fill(stamp_.begin(), stamp_.end(), 0u);
        epoch_ = 1;
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i)
                for (uint32_t b : binLists_[binIndex(i, j, k)])
                    if (stamp_[b] != epoch_) {
                        stamp_[b] = epoch_;
                        fn(b);
                    }
}

} // namespace mv
