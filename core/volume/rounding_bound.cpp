#include "volume/rounding_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mv {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

} // namespace

double RoundingBound::value(size_t n) const
{
    const double balls = double(n);
    // Each term q f(u) is within 40 eps of q f of its computed u (|f| <= 1, |f_u| <= 4, u to 6 eps); summing
    // n of them adds n eps of their total; a centre moved by `position` moves u by at most 4 position / R
    // and f by 4 times that.
    return balls * maxDensity * ((balls + 40) * kEps + 16 * position / minRadius) + 2 * kEps * threshold;
}

double RoundingBound::gradient(size_t n) const
{
    const double balls = double(n);
    // Each term q g(u) d / R^2 is at most 8 q / R in size.
    return balls * maxDensity / minRadius * (balls + 40) * 8 * kEps;
}

RoundingBound roundingBound(const std::vector<Ball>& scene, const std::vector<Ball>& local, const LatticeBasis& basis,
                            double threshold)
{
    RoundingBound r;
    r.threshold = threshold;
    r.minRadius = std::numeric_limits<double>::infinity();
    double reach = basis.rootLo.cwiseAbs().maxCoeff() + basis.rootEdge;
    for (size_t i = 0; i < scene.size(); ++i) {
        r.maxDensity = std::max(r.maxDensity, std::fabs(scene[i].density));
        r.minRadius = std::min(r.minRadius, scene[i].radius);
        // A capsule's segment ends are as far out as its centre plus its half-axis (0 for a point ball).
        // Another element type's region lies within its reach of its centre.
        const double axis = scene[i].shape != Shape::Ball ? scene[i].reach() : scene[i].axis.cwiseAbs().maxCoeff();
        reach = std::max(reach, (scene[i].center - basis.anchor).cwiseAbs().maxCoeff() + axis);
        reach = std::max(reach, local[i].center.cwiseAbs().maxCoeff() + axis);
    }
    // p - anchor, the rotation (three products and two sums per coordinate) and - rootLo: under 8 roundings
    // of numbers no larger than the reach, in each of three coordinates.
    r.position = 8 * std::sqrt(3.0) * kEps * reach;
    return r;
}

} // namespace mv
