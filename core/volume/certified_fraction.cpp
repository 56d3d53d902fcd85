#include "volume/certified_fraction.h"

#include "volume/leaf_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mv {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// cubeHalfspaceFraction's own rounding is a few eps; this covers it many times over.
constexpr double kFractionRounding = 1e-12;
constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};

// (1/2) x^T [H] x over |x_a| <= half_a (entries xx, yy, zz, xy, xz, yz): a diagonal entry gives
// [min(0, lo), max(0, hi)] half_a^2 / 2, an off-diagonal pair 2 [H_ab] x_a x_b / 2 within
// +- max|H_ab| half_a half_b.
Range centredForm(const Range h[6], const Vec3& half)
{
    Range sum;
    for (int a = 0; a < 3; ++a) {
        const double s = 0.5 * half[a] * half[a];
        sum.lo += std::min(0.0, h[a].lo) * s;
        sum.hi += std::max(0.0, h[a].hi) * s;
    }
    for (int e = 0; e < 3; ++e) {
        const double s = half[kPairs[e][0]] * half[kPairs[e][1]];
        const double m = std::max(std::fabs(h[3 + e].lo), std::fabs(h[3 + e].hi));
        sum.lo -= m * s;
        sum.hi += m * s;
    }
    return sum;
}

// The sum over entries of |H_e| times the products of half the form multiplies it by: a bound on every
// form above over boxes inside [-half, half], which bounds their rounding.
double formSize(const double magnitude[6], const Vec3& half)
{
    double size = 0;
    for (int a = 0; a < 3; ++a)
        size += magnitude[a] * half[a] * half[a];
    for (int e = 0; e < 3; ++e)
        size += 2 * magnitude[3 + e] * half[kPairs[e][0]] * half[kPairs[e][1]];
    return size;
}

// What every box of a cell shares: the balls, and the rounding, bounded once for the whole cell.
struct CellModel {
    const Field& field;
    const uint32_t* ids;
    size_t count;
    Vec3 centre;
    double slack;
    BoxRefinement refinement;
    uint32_t* boxes;
};

// The box centre + e + [-half, half] widened by the rounding of its centre (reach), and F's value, gradient
// and Hessian enclosure there.
TermSums boxSums(const Field& field, const uint32_t* ids, size_t count, const Vec3& centre, const Vec3& e,
                 const Vec3& half, Vec3& reach)
{
    double p[3], lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        p[a] = centre[a] + e[a];
        reach[a] = half[a] + 4 * kEps * std::fabs(p[a]);
        lo[a] = p[a] - reach[a] * (1 + 2 * kEps);
        hi[a] = p[a] + reach[a] * (1 + 2 * kEps);
    }
    TermSums sums;
    field.kernel().termSums(p, lo, hi, field.arrays().view(), ids, count, sums, nullptr);
    return sums;
}

Range boxFraction(const CellModel& m, const Vec3& e, const Vec3& half, int level);

// The fraction of the box centre + e + [-half, half] where F > 0, from F's value and gradient at the box's
// centre and the enclosure of its Hessian over the box (sums, over the box widened to reach).
Range fractionFrom(const CellModel& m, const TermSums& sums, const Vec3& e, const Vec3& half, const Vec3& reach,
                   int level)
{
    ++*m.boxes;
    const double value = sums.value - m.field.threshold();
    const Vec3 gradient(sums.gradient[0], sums.gradient[1], sums.gradient[2]);
    const Range form = centredForm(sums.hessianRange, reach);
    const double low = value + form.lo - m.slack, high = value + form.hi + m.slack;
    const double spread = gradient.cwiseAbs().dot(reach) * (1 + 1e-12);
    if (low - spread > 0)
        return {1, 1};
    if (high + spread <= 0)
        return {0, 0};
    // Where the two plane cuts leave more of the cell undecided than the box's share, the eight half-size
    // sub-boxes (which tile it exactly: offsets and sizes are halvings) do better: the quadratic term
    // shrinks with the box.
    const Vec3 edge = 2 * reach;
    const double cutLo = planeCutFraction(low, gradient, edge), cutHi = planeCutFraction(high, gradient, edge);
    if (level < m.refinement.levels && !((cutHi - cutLo) * std::ldexp(1.0, -3 * level) <= m.refinement.width)) {
        const Vec3 quarter = 0.5 * half;
        double sumLo = 0, sumHi = 0;
        for (int o = 0; o < 8; ++o) {
            const Vec3 sign(o & 1 ? 1 : -1, o & 2 ? 1 : -1, o & 4 ? 1 : -1);
            const Range child = boxFraction(m, e + sign.cwiseProduct(quarter), quarter, level + 1);
            sumLo += child.lo;
            sumHi += child.hi;
        }
        return {std::max(0.0, sumLo / 8 - kFractionRounding), std::min(1.0, sumHi / 8 + kFractionRounding)};
    }
    return {std::max(0.0, cutLo - kFractionRounding), std::min(1.0, cutHi + kFractionRounding)};
}

Range boxFraction(const CellModel& m, const Vec3& e, const Vec3& half, int level)
{
    Vec3 reach;
    const TermSums sums = boxSums(m.field, m.ids, m.count, m.centre, e, half, reach);
    return fractionFrom(m, sums, e, half, reach, level);
}

} // namespace

Range certifiedFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count,
                        const RoundingBound& rounding, const BoxRefinement& refinement, uint32_t* boxes)
{
    uint32_t counted = 0;
    const Vec3 c = cell.center();
    // |x_a| up to the larger distance from the computed centre to the faces, rounded up.
    Vec3 half;
    for (int a = 0; a < 3; ++a)
        half[a] = std::max(c[a] - cell.lo[a], cell.hi[a] - c[a]) * (1 + 4 * kEps);
    // The cell's own box: its sums serve both its interval and the rounding bound. Rounding, bounded over
    // the whole cell: F and its gradient at a box's centre, the Hessian enclosure's sums ((n + 64) eps of their
    // terms, whose sizes over a box are at most those over the cell) and the forms' own arithmetic.
    Vec3 reach;
    const TermSums sums = boxSums(field, ids, count, c, Vec3::Zero(), half, reach);
    const double hessianSize = formSize(sums.magnitude, reach * (1 + 1e-10));
    const double slack = rounding.value(count) + rounding.gradient(count) * reach.sum() * (1 + 1e-10) +
                         (double(count) + 128) * kEps * hessianSize;
    const CellModel m{field, ids, count, c, slack, refinement, &counted};
    const Range r = fractionFrom(m, sums, Vec3::Zero(), half, reach, 0);
    if (boxes)
        *boxes += counted;
    return r;
}

} // namespace mv
