#pragma once
#include <algorithm>
#include <cmath>
#include <utility>

namespace mv {

// Distances between a capsule's skeleton, the segment c + t a for t in [-1, 1] (a the half-axis), and a point,
// a box or another segment. The point and box forms are inline: the field's inner loops call them per ball.

// The t in [-1, 1] of the segment's point nearest to c + d, with invAxisSq = 1 / |a|^2 (0 for a point ball,
// which gives t = 0). Unclamped, the same t is also returned in raw: |raw| < 1 puts c + d beside the
// segment (its Hessian has the cylinder's form), else beyond an end (the sphere's).
inline double segmentParameter(const double d[3], const double a[3], double invAxisSq, double& raw)
{
    raw = (d[0] * a[0] + d[1] * a[1] + d[2] * a[2]) * invAxisSq;
    return raw < -1 ? -1.0 : (raw > 1 ? 1.0 : raw);
}

// The offset e = d - t a from the segment's nearest point to c + d; returns |e|^2.
inline double segmentOffset(const double d[3], const double a[3], double invAxisSq, double e[3])
{
    double raw;
    const double t = segmentParameter(d, a, invAxisSq, raw);
    for (int k = 0; k < 3; ++k)
        e[k] = d[k] - t * a[k];
    return e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
}

// |p - segment|^2 for p = c + d.
inline double pointSegmentSq(const double d[3], const double a[3], double invAxisSq)
{
    double e[3];
    return segmentOffset(d, a, invAxisSq, e);
}

namespace detail {

// Squared distance from the segment's point at t to the box [lo, hi].
inline double boxPointSq(const double lo[3], const double hi[3], const double c[3], const double a[3], double t)
{
    double sq = 0;
    for (int k = 0; k < 3; ++k) {
        const double x = c[k] + t * a[k];
        const double out = x < lo[k] ? lo[k] - x : (x > hi[k] ? x - hi[k] : 0.0);
        sq += out * out;
    }
    return sq;
}

// A relative 2^-40 of the distance times the coordinates' size: far more than the few roundings of a
// computed nearest or farthest point, which may sit a few ulps off the exact one.
inline double roundingMargin(double sq, double scale)
{
    return 0x1p-40 * (sq + scale * std::sqrt(sq));
}

inline double coordinateScale(const double lo[3], const double hi[3], const double c[3], const double a[3])
{
    double s = 0;
    for (int k = 0; k < 3; ++k)
        s = std::max({s, std::fabs(lo[k]), std::fabs(hi[k]), std::fabs(c[k]) + std::fabs(a[k])});
    return s;
}

} // namespace detail

// A lower bound, within a relative 2^-40, on the least squared distance between the box [lo, hi] and the
// segment. phi(t) = dist^2(c + t a, box) is convex and piecewise quadratic in t, with breaks where the segment
// crosses a face plane: the minimum is at an end, a break, or a piece's vertex clamped to the piece. phi is
// evaluated directly at each candidate, so a piece misjudged by rounding only adds a candidate.
inline double boxSegmentMinSq(const double lo[3], const double hi[3], const double c[3], const double a[3])
{
    double t[8];
    int n = 0;
    t[n++] = -1;
    for (int k = 0; k < 3; ++k)
        if (a[k] != 0)
            for (double plane : {lo[k], hi[k]})
                if (const double b = (plane - c[k]) / a[k]; b > -1 && b < 1)
                    t[n++] = b;
    t[n++] = 1;
    for (int i = 2; i + 1 < n; ++i) // at most six breaks: an insertion sort
        for (int j = i; j > 1 && t[j] < t[j - 1]; --j)
            std::swap(t[j], t[j - 1]);
    double best = detail::boxPointSq(lo, hi, c, a, 1.0);
    for (int i = 0; i + 1 < n && best > 0; ++i) {
        best = std::min(best, detail::boxPointSq(lo, hi, c, a, t[i]));
        // The quadratic of the piece: the axes outside their slab at its middle.
        const double mid = 0.5 * (t[i] + t[i + 1]);
        double num = 0, den = 0;
        for (int k = 0; k < 3; ++k) {
            const double x = c[k] + mid * a[k];
            if (x < lo[k] || x > hi[k]) {
                num += a[k] * (c[k] - (x < lo[k] ? lo[k] : hi[k]));
                den += a[k] * a[k];
            }
        }
        if (den > 0)
            best = std::min(best, detail::boxPointSq(lo, hi, c, a, std::clamp(-num / den, t[i], t[i + 1])));
    }
    return std::max(0.0, best - detail::roundingMargin(best, detail::coordinateScale(lo, hi, c, a)));
}

// An upper bound, within a relative 2^-40, on the largest squared distance from a point of the box [lo, hi]
// to the segment: the distance to a convex set is convex, so its maximum over the box is at a corner.
inline double boxSegmentMaxSq(const double lo[3], const double hi[3], const double c[3], const double a[3],
                              double invAxisSq)
{
    double best = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const double d[3] = {(corner & 1 ? hi[0] : lo[0]) - c[0], (corner & 2 ? hi[1] : lo[1]) - c[1],
                             (corner & 4 ? hi[2] : lo[2]) - c[2]};
        best = std::max(best, pointSegmentSq(d, a, invAxisSq));
    }
    return best + detail::roundingMargin(best, detail::coordinateScale(lo, hi, c, a));
}

// The range of the unclamped segment parameter (segmentParameter's raw) over the box: a linear function,
// so its ends are exact up to rounding, widened by 2^-40 of the terms.
inline void parameterRange(const double lo[3], const double hi[3], const double c[3], const double a[3],
                           double invAxisSq, double& tLo, double& tHi)
{
    double sLo = 0, sHi = 0, size = 0;
    for (int k = 0; k < 3; ++k) {
        const double p = (lo[k] - c[k]) * a[k], q = (hi[k] - c[k]) * a[k];
        sLo += std::min(p, q);
        sHi += std::max(p, q);
        size += std::max(std::fabs(p), std::fabs(q));
    }
    const double pad = 0x1p-40 * size;
    tLo = (sLo - pad) * invAxisSq;
    tHi = (sHi + pad) * invAxisSq;
}

// The least distance, squared, between the segments c1 + s a1 and c2 + t a2 (s, t in [-1, 1]; a zero
// half-axis is a point): the clamped closest-points routine (Ericson, Real-Time Collision Detection, 5.1.9).
double segmentSegmentSq(const double c1[3], const double a1[3], const double c2[3], const double a2[3]);

} // namespace mv
