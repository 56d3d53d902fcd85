#pragma once
#include <algorithm>
#include <cmath>

namespace mv {

// An element of any of Blender's types in the one form its loops read: with l = M (p - c) the point in the
// element's frame (M the transposed rotation, its rows divided by an ellipsoid's stretch) and each local
// coordinate clamped to its half size h_k (Blender's densfunc: x - h if x > h, x + h if x < -h, else 0),
// D^2 = |excess(l)|^2. A ball has M = I and h = 0, a capsule h = (|a|, 0, 0) in a frame whose x is its axis.
struct ElementFrame {
    double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}; // row-major
    double half[3] = {};
};

struct Ball;
// The element's frame: M and h of its type (a capsule's frame turns x onto its axis).
ElementFrame elementFrame(const Ball& ball);

// What a local coordinate leaves outside its clamp [-h, h]: monotone in x, 0 inside.
inline double clampExcess(double x, double h)
{
    return x > h ? x - h : (x < -h ? x + h : 0.0);
}

// The local point l = M d for d = p - c.
inline void toLocal(const double* m, const double d[3], double l[3])
{
    for (int k = 0; k < 3; ++k)
        l[k] = m[3 * k] * d[0] + m[3 * k + 1] * d[1] + m[3 * k + 2] * d[2];
}

// D^2 at d = p - c, with the excess e (the local offset from the skeleton's nearest point).
inline double elementOffset(const double* m, const double* half, const double d[3], double e[3])
{
    double l[3];
    toLocal(m, d, l);
    for (int k = 0; k < 3; ++k)
        e[k] = clampExcess(l[k], half[k]);
    return e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
}

// The ranges [lLo, lHi] of each local coordinate over the box [lo, hi]: exact, since l is linear, but for
// rounding, which the 2^-40 pad covers.
inline void localRanges(const double* m, const double c[3], const double lo[3], const double hi[3], double lLo[3],
                        double lHi[3])
{
    double mid[3], w[3];
    for (int j = 0; j < 3; ++j) {
        mid[j] = 0.5 * (lo[j] + hi[j]) - c[j];
        w[j] = 0.5 * (hi[j] - lo[j]);
    }
    for (int k = 0; k < 3; ++k) {
        const double* row = m + 3 * k;
        const double centre = row[0] * mid[0] + row[1] * mid[1] + row[2] * mid[2];
        const double spread = std::fabs(row[0]) * w[0] + std::fabs(row[1]) * w[1] + std::fabs(row[2]) * w[2];
        const double size = std::fabs(row[0] * mid[0]) + std::fabs(row[1] * mid[1]) + std::fabs(row[2] * mid[2]);
        const double pad = 0x1p-40 * (size + spread);
        lLo[k] = centre - spread - pad;
        lHi[k] = centre + spread + pad;
    }
}

// A lower bound on D^2 over the box: each local coordinate's least excess on its own range, which the
// joint least D^2 cannot be below.
inline double elementNearSq(const double lLo[3], const double lHi[3], const double* half)
{
    double sq = 0;
    for (int k = 0; k < 3; ++k) {
        const double a = clampExcess(lLo[k], half[k]), b = clampExcess(lHi[k], half[k]);
        const double near = a > 0 ? a : (b < 0 ? -b : 0.0);
        sq += near * near;
    }
    return sq;
}

// A second lower bound on D^2 over the box, from the distance dist from the box to the centre:
// |excess(l)| >= |l| - |h| and |l| = |M d| >= sigma |d|, sigma the least row norm of M (M is a diagonal times a
// rotation). It keeps an element whose sphere about its centre misses the box from counting as meeting it,
// where the bound axis by axis in its frame is loose.
inline double elementSphereNearSq(const double* m, const double* half, double dist)
{
    double sigmaSq = INFINITY;
    for (int k = 0; k < 3; ++k)
        sigmaSq = std::min(sigmaSq, m[3 * k] * m[3 * k] + m[3 * k + 1] * m[3 * k + 1] + m[3 * k + 2] * m[3 * k + 2]);
    const double gap = std::sqrt(sigmaSq) * dist - std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
    return gap > 0 ? gap * gap * (1 - 0x1p-40) : 0.0;
}

// The lower bound on D^2 over the box [lo, hi] that every test of an element against a box takes: the
// larger of the two above.
inline double elementBoxNearSq(const double* m, const double* half, const double c[3], const double lo[3],
                               const double hi[3])
{
    double lLo[3], lHi[3], dist = 0;
    localRanges(m, c, lo, hi, lLo, lHi);
    for (int a = 0; a < 3; ++a) {
        const double out = c[a] < lo[a] ? lo[a] - c[a] : (c[a] > hi[a] ? c[a] - hi[a] : 0.0);
        dist += out * out;
    }
    return std::max(elementNearSq(lLo, lHi, half), elementSphereNearSq(m, half, std::sqrt(dist)));
}

// An upper bound on D^2 over the box [lo, hi]: D^2 is convex (a squared distance to a convex set, under a
// linear map), so its largest value is at a corner; padded by 2^-40 for the corners' roundings.
inline double elementFarSq(const double* m, const double* half, const double c[3], const double lo[3],
                           const double hi[3])
{
    double best = 0, scale = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const double d[3] = {(corner & 1 ? hi[0] : lo[0]) - c[0], (corner & 2 ? hi[1] : lo[1]) - c[1],
                             (corner & 4 ? hi[2] : lo[2]) - c[2]};
        double e[3];
        best = std::max(best, elementOffset(m, half, d, e));
        scale = std::max({scale, std::fabs(d[0]), std::fabs(d[1]), std::fabs(d[2])});
    }
    double norm = 0;
    for (int k = 0; k < 9; ++k)
        norm = std::max(norm, std::fabs(m[k]));
    const double s = 3 * norm * scale;
    return best + 0x1p-40 * (best + s * std::sqrt(best) + s * s * 0x1p-12);
}

} // namespace mv
