#include "volume/certified_fraction.h"

#include "volume/leaf_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mv {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// cubeHalfspaceFraction's own rounding is a few eps; this covers it many times over.
constexpr double kFractionRounding = 1e-12;

} // namespace

Range certifiedFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count, double value,
                        const Vec3& gradient, const RoundingBound& rounding)
{
    const double lo[3] = {cell.lo.x(), cell.lo.y(), cell.lo.z()};
    const double hi[3] = {cell.hi.x(), cell.hi.y(), cell.hi.z()};
    Range h[6];
    double magnitude[6];
    field.kernel().hessianEnclosure(lo, hi, field.arrays().view(), ids, count, h, magnitude);
    // |x_a| up to the larger distance from the computed centre to the faces, rounded up.
    const Vec3 c = cell.center();
    Vec3 half;
    for (int a = 0; a < 3; ++a)
        half[a] = std::max(c[a] - cell.lo[a], cell.hi[a] - c[a]) * (1 + 4 * kEps);
    // (1/2) x^T [H] x over |x_a| <= half_a: a diagonal entry gives [min(0, lo), max(0, hi)] half_a^2 / 2,
    // an off-diagonal pair 2 [H_ab] x_a x_b / 2 within +- max|H_ab| half_a half_b.
    double rLo = 0, rHi = 0, size = 0;
    for (int a = 0; a < 3; ++a) {
        const double s = 0.5 * half[a] * half[a];
        rLo += std::min(0.0, h[a].lo) * s;
        rHi += std::max(0.0, h[a].hi) * s;
        size += magnitude[a] * s;
    }
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (int e = 0; e < 3; ++e) {
        const double s = half[pairs[e][0]] * half[pairs[e][1]];
        const double m = std::max(std::fabs(h[3 + e].lo), std::fabs(h[3 + e].hi));
        rLo -= m * s;
        rHi += m * s;
        size += magnitude[3 + e] * s;
    }
    // The enclosure's sums round too: (n + 64) eps of the sum of the terms' sizes bounds them.
    const double hessianRounding = (double(count) + 64) * kEps * size;
    const double slack = rounding.value(count) + rounding.gradient(count) * half.sum() + hessianRounding;
    const Vec3 edge = cell.size();
    const double low = planeCutFraction(value + rLo - slack, gradient, edge);
    const double high = planeCutFraction(value + rHi + slack, gradient, edge);
    return {std::max(0.0, low - kFractionRounding), std::min(1.0, high + kFractionRounding)};
}

} // namespace mv
