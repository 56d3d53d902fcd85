#include "volume/certified_fraction.h"

#include "volume/leaf_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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

// The box centre + e + [-half, half], widened by the rounding of its centre: p, the reach from p, and the
// corners the enclosures are taken over.
struct BoxFrame {
    double p[3], lo[3], hi[3];
    Vec3 reach;
};

BoxFrame frameOf(const Vec3& centre, const Vec3& e, const Vec3& half)
{
    BoxFrame f;
    for (int a = 0; a < 3; ++a) {
        f.p[a] = centre[a] + e[a];
        f.reach[a] = half[a] + 4 * kEps * std::fabs(f.p[a]);
        f.lo[a] = f.p[a] - f.reach[a] * (1 + 2 * kEps);
        f.hi[a] = f.p[a] + f.reach[a] * (1 + 2 * kEps);
    }
    return f;
}

// F's value, gradient and Hessian enclosure over the box, from every ball's terms.
TermSums ownSums(const CellModel& m, const BoxFrame& f)
{
    TermSums sums;
    m.field.kernel().termSums(f.p, f.lo, f.hi, m.field.arrays().view(), m.ids, m.count, sums);
    return sums;
}

// A sub-box's model. Where no ball's f'' jumps on the outer box (TermSums::kinks), the outer enclosure is
// narrow and holds on the sub-box too, and F's value and gradient at the sub-box's centre complete the model
// at a fraction of the cost. Where some ball's does, the sub-box encloses every term over itself: most of it
// is clear of the jump.
TermSums subBoxSums(const CellModel& m, const BoxFrame& f, const TermSums& outer)
{
    if (outer.kinks > 0)
        return ownSums(m, f);
    TermSums sums = outer;
    sums.value = m.field.kernel().sampleSum(f.p, m.field.arrays().view(), m.ids, m.count, sums.gradient);
    return sums;
}

// A sub-box (offset from its box's centre, half-size) on one side of both of its box's planes lies wholly in or
// out of {F > 0}: the box's model holds on all of it, so it needs no model of its own.
std::optional<Range> decidedByPlanes(double low, double high, const Vec3& gradient, const Vec3& offset,
                                     const Vec3& half)
{
    const double shift = gradient.dot(offset), spread = gradient.cwiseAbs().dot(half);
    const double rounding =
        8 * kEps * (std::fabs(low) + std::fabs(high) + gradient.cwiseAbs().dot(offset.cwiseAbs()) + spread);
    if (low + shift - spread * (1 + 1e-12) - rounding > 0)
        return Range{1, 1};
    if (high + shift + spread * (1 + 1e-12) + rounding <= 0)
        return Range{0, 0};
    return std::nullopt;
}

Range subBoxFraction(const CellModel& m, const Vec3& e, const Vec3& half, int level, const TermSums& outer);

// The fraction of the box centre + e + [-half, half] where F > 0, from F's value and gradient at the box's
// centre and the enclosure of its Hessian over the box (widened to reach).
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
    const Range cut = planeCutRange(low, high, gradient, 2 * reach);
    if (level < m.refinement.levels && !((cut.hi - cut.lo) * std::ldexp(1.0, -3 * level) <= m.refinement.width)) {
        const Vec3 quarter = 0.5 * half, quarterReach = 0.5 * reach;
        double sumLo = 0, sumHi = 0;
        for (int o = 0; o < 8; ++o) {
            const Vec3 sign(o & 1 ? 1 : -1, o & 2 ? 1 : -1, o & 4 ? 1 : -1);
            const std::optional<Range> decided =
                decidedByPlanes(low, high, gradient, sign.cwiseProduct(quarterReach), quarterReach);
            const Range child =
                decided ? *decided : subBoxFraction(m, e + sign.cwiseProduct(quarter), quarter, level + 1, sums);
            sumLo += child.lo;
            sumHi += child.hi;
        }
        return {std::max(0.0, sumLo / 8 - kFractionRounding), std::min(1.0, sumHi / 8 + kFractionRounding)};
    }
    return {std::max(0.0, cut.lo - kFractionRounding), std::min(1.0, cut.hi + kFractionRounding)};
}

Range subBoxFraction(const CellModel& m, const Vec3& e, const Vec3& half, int level, const TermSums& outer)
{
    const BoxFrame f = frameOf(m.centre, e, half);
    return fractionFrom(m, subBoxSums(m, f, outer), e, half, f.reach, level);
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
    CellModel m{field, ids, count, c, 0, refinement, &counted};
    // The cell's own box: its sums serve both its interval and the rounding bound. Rounding, bounded over
    // the whole cell: F and its gradient at a box's centre, the Hessian enclosure's sums ((n + 64) eps of their
    // terms, whose sizes over a box are at most those over the cell) and the forms' own arithmetic.
    const BoxFrame f = frameOf(c, Vec3::Zero(), half);
    const TermSums sums = ownSums(m, f);
    const double hessianSize = formSize(sums.magnitude, f.reach * (1 + 1e-10));
    m.slack = rounding.value(count) + rounding.gradient(count) * f.reach.sum() * (1 + 1e-10) +
              (double(count) + 128) * kEps * hessianSize;
    const Range r = fractionFrom(m, sums, Vec3::Zero(), half, f.reach, 0);
    if (boxes)
        *boxes += counted;
    return r;
}

} // namespace mv
