#include "field/spatial_index.h"

#include <cmath>

namespace mv {

Box influenceBounds(const std::vector<Ball>& balls)
{
    if (balls.empty())
        return Box{Vec3::Ones(), Vec3::Zero()};
    Box box{balls[0].center, balls[0].center};
    for (const Ball& b : balls) {
        const Box own = influenceBox(b);
        box.lo = box.lo.cwiseMin(own.lo);
        box.hi = box.hi.cwiseMax(own.hi);
    }
    return box;
}

SpatialIndex::SpatialIndex(const std::vector<Ball>& balls)
{
    if (balls.empty())
        return;
    const Box bounds = influenceBounds(balls);
    double meanDiameter = 0;
    for (const Ball& b : balls)
        meanDiameter += 2 * b.radius;
    meanDiameter /= double(balls.size());
    // Bins about a ball across; coarsen when that would make far more bins than balls.
    binSize_ = meanDiameter;
    const double maxBins = 64.0 * double(balls.size()) + 64.0;
    const Vec3 extent = bounds.size();
    while ((std::floor(extent.x() / binSize_) + 1) * (std::floor(extent.y() / binSize_) + 1) *
               (std::floor(extent.z() / binSize_) + 1) >
           maxBins)
        binSize_ *= 1.5;
    origin_ = bounds.lo;
    for (int a = 0; a < 3; ++a)
        dims_[a] = int(std::floor(extent[a] / binSize_)) + 1;
    binLists_.assign(size_t(dims_[0]) * dims_[1] * dims_[2], {});
    for (uint32_t id = 0; id < balls.size(); ++id) {
        // A capsule is listed in every bin its region's box meets: the segment's box grown by R.
        const Box own = influenceBox(balls[id]);
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = binOf(own.lo[a], a);
            hi[a] = binOf(own.hi[a], a);
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i)
                    binLists_[binIndex(i, j, k)].push_back(id);
    }
    stamp_.assign(balls.size(), 0u);
}

int SpatialIndex::binOf(double x, int axis) const
{
    const double t = std::floor((x - origin_[axis]) / binSize_);
    if (!(t >= 0))
        return 0;
    return t >= dims_[axis] ? dims_[axis] - 1 : int(t);
}

const std::vector<uint32_t>& SpatialIndex::candidatesAt(const Vec3& p) const
{
    if (binLists_.empty())
        return empty_;
    for (int a = 0; a < 3; ++a) {
        const double t = (p[a] - origin_[a]) / binSize_;
        if (!(t >= 0) || t >= dims_[a] + 1e-9)
            return empty_;
    }
    return binLists_[binIndex(binOf(p.x(), 0), binOf(p.y(), 1), binOf(p.z(), 2))];
}

} // namespace mv
