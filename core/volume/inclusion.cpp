#include "volume/inclusion.h"

#include <boost/numeric/interval.hpp>

#include <algorithm>
#include <limits>

namespace mv {

namespace {

using Interval = boost::numeric::interval<double>;

Range tightInclusion(const Field& field, const Box& box, const uint32_t* ids, size_t count)
{
    const BallArrays& a = field.arrays();
    const Kernel& kernel = field.kernel();
    // Chunks of per-ball u = r^2 / R^2 at the box's farthest and nearest points, then one batched kernel
    // call each: f decreases with r, so a ball's range over the box is [f(u_far), f(u_near)].
    constexpr size_t kChunk = 64;
    double cx[kChunk], cy[kChunk], cz[kChunk], inv[kChunk], q[kChunk], uFar[kChunk], uNear[kChunk];
    const double lox = box.lo.x(), loy = box.lo.y(), loz = box.lo.z();
    const double hix = box.hi.x(), hiy = box.hi.y(), hiz = box.hi.z();
    double lb = 0, ub = 0;
    for (size_t start = 0; start < count; start += kChunk) {
        const size_t n = std::min(kChunk, count - start);
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[start + k];
            cx[k] = a.x[i];
            cy[k] = a.y[i];
            cz[k] = a.z[i];
            inv[k] = a.invRadiusSq[i];
            q[k] = a.density[i];
        }
        // Branch-free so that it vectorizes: the farthest point of an axis is the farther end, the nearest
        // is 0 inside the slab.
        for (size_t k = 0; k < n; ++k) {
            const double fx = std::max(hix - cx[k], cx[k] - lox), nx = std::max(0.0, std::max(lox - cx[k], cx[k] - hix));
            const double fy = std::max(hiy - cy[k], cy[k] - loy), ny = std::max(0.0, std::max(loy - cy[k], cy[k] - hiy));
            const double fz = std::max(hiz - cz[k], cz[k] - loz), nz = std::max(0.0, std::max(loz - cz[k], cz[k] - hiz));
            uFar[k] = (fx * fx + fy * fy + fz * fz) * inv[k];
            uNear[k] = (nx * nx + ny * ny + nz * nz) * inv[k];
        }
        lb += kernel.weightedSumSq(uFar, q, n);
        ub += kernel.weightedSumSq(uNear, q, n);
    }
    return {lb - field.threshold(), ub - field.threshold()};
}

Range intervalInclusion(const Field& field, const Box& box, const uint32_t* ids, size_t count)
{
    const BallArrays& a = field.arrays();
    const Kernel& kernel = field.kernel();
    const Interval X(box.lo.x(), box.hi.x()), Y(box.lo.y(), box.hi.y()), Z(box.lo.z(), box.hi.z());
    Interval sum(0.0);
    for (size_t k = 0; k < count; ++k) {
        const uint32_t i = ids[k];
        // Natural extension: (X - x_i) * (X - x_i), not a square, as Eqs. (6)-(8) would evaluate it.
        const Interval dx = X - a.x[i], dy = Y - a.y[i], dz = Z - a.z[i];
        const Interval u = (dx * dx + dy * dy + dz * dz) * a.invRadiusSq[i];
        // The formula holds up to u = 1 only; beyond, f is 0, so cut there and widen to take 0 in. The lower
        // end is left as the arithmetic gives it (it may be below 0), as a natural extension would.
        const double uLo = u.lower();
        Range f{0, 0};
        if (uLo < 1) {
            f = kernel.naturalRangeSq(uLo, std::min(1.0, u.upper()));
            if (u.upper() >= 1)
                f.lo = std::min(f.lo, 0.0);
        }
        sum += Interval(std::min(f.lo, f.hi), std::max(f.lo, f.hi)) * a.density[i];
    }
    return {sum.lower() - field.threshold(), sum.upper() - field.threshold()};
}

} // namespace

SquaredDistanceRange squaredDistanceRange(const Box& box, double cx, double cy, double cz)
{
    SquaredDistanceRange r;
    const double c[3] = {cx, cy, cz};
    for (int axis = 0; axis < 3; ++axis) {
        const double lo = box.lo[axis], hi = box.hi[axis], x = c[axis];
        const double far = x < 0.5 * (lo + hi) ? hi - x : lo - x;
        r.max += far * far;
        const double near = x < lo ? lo - x : (x > hi ? x - hi : 0.0);
        r.min += near * near;
    }
    return r;
}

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

CellState classify(const Range& enclosure)
{
    if (enclosure.lo > 0)
        return CellState::Inside;
    if (enclosure.hi <= 0)
        return CellState::Outside;
    return CellState::Undetermined;
}

const char* toString(Criterion c)
{
    switch (c) {
    case Criterion::Tight: return "tight";
    case Criterion::Range: return "range";
    case Criterion::Interval: return "interval";
    }
    return "tight";
}

const char* toString(CellState s)
{
    switch (s) {
    case CellState::Outside: return "outside";
    case CellState::Inside: return "inside";
    case CellState::Undetermined: return "undetermined";
    }
    return "undetermined";
}

} // namespace mv
