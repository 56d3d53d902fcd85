#include "graph/overlap_search.h"

#include "field/segment_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace mv {

bool influenceOverlaps(const Ball& a, const Ball& b)
{
    if (a.isNegative() || b.isNegative())
        return false; // a negative element joins no liquid (carving.h)
    if (a.shape != Shape::Ball || b.shape != Shape::Ball) {
        // Blender's other types: the spheres about the centres that hold the regions.
        const double reach = a.reach() + b.reach();
        return (a.center - b.center).squaredNorm() < reach * reach;
    }
    const double reach = a.radius + b.radius;
    const double d2 = !a.isCapsule() && !b.isCapsule()
                          ? (a.center - b.center).squaredNorm()
                          : segmentSegmentSq(a.center.data(), a.axis.data(), b.center.data(), b.axis.data());
    return d2 < reach * reach;
}

namespace {

// Below this many balls a set is searched pair by pair.
constexpr size_t kPairwise = 32;

// Balls by the bin of their centre (a counting sort, one entry per ball).
class CentreGrid {
public:
    CentreGrid(const std::vector<Ball>& balls, const std::vector<uint32_t>& members, double bin)
    {
        Vec3 lo = balls[members.front()].center, hi = lo;
        for (uint32_t i : members) {
            lo = lo.cwiseMin(balls[i].center);
            hi = hi.cwiseMax(balls[i].center);
        }
        origin_ = lo;
        const Vec3 extent = hi - lo;
        // No more bins than a few per ball: a tiny reach in a wide scene would make most of them empty.
        const double most = 4.0 * double(members.size()) + 64.0;
        bin_ = std::max({bin, extent.maxCoeff() / 1e6, std::numeric_limits<double>::min()});
        const auto bins = [&] {
            double n = 1;
            for (int a = 0; a < 3; ++a)
                n *= std::floor(extent[a] / bin_) + 1;
            return n;
        };
        while (bins() > most)
            bin_ *= 1.5;
        for (int a = 0; a < 3; ++a)
            dims_[a] = int(std::floor(extent[a] / bin_)) + 1;
        start_.assign(size_t(dims_[0]) * size_t(dims_[1]) * size_t(dims_[2]) + 1, 0);
        std::vector<size_t> binOfMember(members.size());
        for (size_t m = 0; m < members.size(); ++m) {
            const Vec3& c = balls[members[m]].center;
            binOfMember[m] = index(cell(c.x(), 0), cell(c.y(), 1), cell(c.z(), 2));
            ++start_[binOfMember[m] + 1];
        }
        for (size_t b = 1; b < start_.size(); ++b)
            start_[b] += start_[b - 1];
        ids_.resize(members.size());
        std::vector<size_t> next(start_.begin(), start_.end() - 1);
        for (size_t m = 0; m < members.size(); ++m)
            ids_[next[binOfMember[m]]++] = members[m];
    }

    // fn(j) for every member whose centre's bin meets the cube c +- reach; stops when fn returns false.
    template <typename Fn>
    bool forEachNear(const Vec3& c, double reach, Fn&& fn) const
    {
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = cell(c[a] - reach, a);
            hi[a] = cell(c[a] + reach, a);
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i) {
                    const size_t b = index(i, j, k);
                    for (size_t e = start_[b]; e < start_[b + 1]; ++e)
                        if (!fn(ids_[e]))
                            return false;
                }
        return true;
    }

private:
    int cell(double x, int axis) const
    {
        const double t = std::floor((x - origin_[axis]) / bin_);
        if (!(t >= 0))
            return 0;
        return t >= dims_[axis] ? dims_[axis] - 1 : int(t);
    }
    size_t index(int i, int j, int k) const
    {
        return (size_t(k) * size_t(dims_[1]) + size_t(j)) * size_t(dims_[0]) + size_t(i);
    }

    Vec3 origin_ = Vec3::Zero();
    double bin_ = 1;
    int dims_[3] = {1, 1, 1};
    std::vector<size_t> start_; // members of bin b: ids_[start_[b] .. start_[b + 1])
    std::vector<uint32_t> ids_;
};

class Search {
public:
    Search(const std::vector<Ball>& balls, const std::function<bool(uint32_t, uint32_t)>& fn) : balls_(balls), fn_(fn)
    {
        reach_.reserve(balls.size());
        for (const Ball& b : balls)
            reach_.push_back(b.reach());
    }

    bool among(const std::vector<uint32_t>& ids) const
    {
        if (ids.size() <= kPairwise)
            return pairwise(ids);
        std::vector<double> reaches;
        reaches.reserve(ids.size());
        for (uint32_t i : ids)
            reaches.push_back(reach_[i]);
        std::nth_element(reaches.begin(), reaches.begin() + reaches.size() / 2, reaches.end());
        const double small = 2 * reaches[reaches.size() / 2];
        std::vector<uint32_t> gridded, large;
        double griddedReach = 0;
        for (uint32_t i : ids) {
            (reach_[i] <= small ? gridded : large).push_back(i);
            if (reach_[i] <= small)
                griddedReach = std::max(griddedReach, reach_[i]);
        }
        // A ball overlaps a gridded one only if their centres are closer than its reach plus griddedReach.
        const CentreGrid grid(balls_, gridded, 2 * griddedReach);
        const auto near = [&](uint32_t i, auto&& fn) {
            return grid.forEachNear(balls_[i].center, reach_[i] + griddedReach, fn);
        };
        for (uint32_t i : gridded)
            if (!near(i, [&](uint32_t j) { return j <= i || test(i, j); }))
                return false;
        for (uint32_t i : large)
            if (!near(i, [&](uint32_t j) { return test(i, j); }))
                return false;
        // At most half the balls reach past twice the median: the recursion ends.
        return among(large);
    }

private:
    bool test(uint32_t i, uint32_t j) const
    {
        if (!influenceOverlaps(balls_[i], balls_[j]))
            return true;
        return i < j ? fn_(i, j) : fn_(j, i);
    }

    bool pairwise(const std::vector<uint32_t>& ids) const
    {
        for (size_t a = 0; a < ids.size(); ++a)
            for (size_t b = a + 1; b < ids.size(); ++b)
                if (!test(ids[a], ids[b]))
                    return false;
        return true;
    }

    const std::vector<Ball>& balls_;
    const std::function<bool(uint32_t, uint32_t)>& fn_;
    std::vector<double> reach_;
};

} // namespace

bool forEachOverlap(const std::vector<Ball>& balls, const std::function<bool(uint32_t, uint32_t)>& fn)
{
    std::vector<uint32_t> all(balls.size());
    std::iota(all.begin(), all.end(), 0u);
    return Search(balls, fn).among(all);
}

} // namespace mv
