#include "volume/inclusion.h"

#include <boost/numeric/interval.hpp>

#include <algorithm>
#include <limits>

namespace mv {

namespace {

using Interval = boost::numeric::interval<double>;

Range tightInclusion(const Field& field, const Box& box, const uint32_t* ids, size_t count)
{
    // f decreases with r: a ball's range over the box is [f(r_max), f(r_min)] (Sect. 3.2, Eqs. 10-11).
    const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()};
    const double hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
    const Range sum = field.kernel().tightSum(lo, hi, field.arrays().view(), ids, count);
    return {sum.lo - field.threshold(), sum.hi - field.threshold()};
}

// u = D^2 / R^2 over the box. A point ball's is the natural extension (X - x_i) * (X - x_i), not a square,
// as Eqs. (6)-(8) would evaluate it; the paper has no capsules, whose D^2 is taken from the segment's least
// and greatest distances to the box.
Interval squaredUnits(const Box& box, const BallArrays& a, uint32_t i, const Interval& X, const Interval& Y,
                      const Interval& Z)
{
    if (a.elements) {
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const double c[3] = {a.x[i], a.y[i], a.z[i]};
        const double* m = a.frame.data() + 9 * size_t(i);
        const double* h = a.half.data() + 3 * size_t(i);
        return Interval(elementBoxNearSq(m, h, c, lo, hi), elementFarSq(m, h, c, lo, hi)) * a.invRadiusSq[i];
    }
    if (a.capsules && a.invAxisSq[i] > 0) {
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const double c[3] = {a.x[i], a.y[i], a.z[i]}, ax[3] = {a.ax[i], a.ay[i], a.az[i]};
        return Interval(boxSegmentMinSq(lo, hi, c, ax), boxSegmentMaxSq(lo, hi, c, ax, a.invAxisSq[i])) *
               a.invRadiusSq[i];
    }
    const Interval dx = X - a.x[i], dy = Y - a.y[i], dz = Z - a.z[i];
    return (dx * dx + dy * dy + dz * dz) * a.invRadiusSq[i];
}

Range intervalInclusion(const Field& field, const Box& box, const uint32_t* ids, size_t count)
{
    const BallArrays& a = field.arrays();
    const Kernel& kernel = field.kernel();
    const Interval X(box.lo.x(), box.hi.x()), Y(box.lo.y(), box.hi.y()), Z(box.lo.z(), box.hi.z());
    Interval sum(0.0);
    for (size_t k = 0; k < count; ++k) {
        const uint32_t i = ids[k];
        const Interval u = squaredUnits(box, a, i, X, Y, Z);
        // The formula holds up to u = 1 only; beyond, f is 0, so cut there and widen to take 0 in. The lower
        // end is left as the arithmetic gives it (it may be below 0), as a natural extension would.
        const double uLo = u.lower();
        Range f{0, 0};
        if (uLo < 1) {
            f = kernel.naturalRangeOverU(uLo, std::min(1.0, u.upper()));
            if (u.upper() >= 1)
                f.lo = std::min(f.lo, 0.0);
        }
        sum += Interval(std::min(f.lo, f.hi), std::max(f.lo, f.hi)) * a.density[i]; // signed: boost flips it
    }
    return {sum.lower() - field.threshold(), sum.upper() - field.threshold()};
}

} // namespace

Range inclusion(const Field& field, const Box& box, const uint32_t* ids, size_t count, Criterion criterion)
{
    if (count == 0)
        return {-field.threshold(), -field.threshold()};
    switch (criterion) {
    case Criterion::Tight: return tightInclusion(field, box, ids, count);
    case Criterion::Interval: return intervalInclusion(field, box, ids, count);
    case Criterion::Range: break;
    }
    return {-field.threshold(), std::numeric_limits<double>::infinity()};
}

CellState classify(const Range& enclosure, double slack)
{
    if (enclosure.lo > slack)
        return CellState::Inside;
    if (enclosure.hi <= -slack)
        return CellState::Outside;
    return CellState::Undetermined;
}

} // namespace mv
