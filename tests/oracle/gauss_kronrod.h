#pragma once
// The oracle's one-dimensional quadrature (ray_volume.h): adaptive Gauss-Kronrod 7-15 and the substitution
// that removes a silhouette's square root; only ray_volume.cpp includes it.
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

namespace mv::oracle::detail {

// Gauss-Kronrod 7-15 (QUADPACK's nodes and weights).
inline constexpr double kNodes[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                     0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                     0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                     0.207784955007898467600689403773245, 0.0};
inline constexpr double kKronrod[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                       0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                       0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                       0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr double kGauss[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                     0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Quadrature {
    double value = 0;
    double error = 0;
    double magnitude = 0; // the integral of |g|: what rounding in g's values is relative to
};

// A panel whose error is below this share of its magnitude is accepted whatever the tolerance: the ray
// lengths are exact only to rounding of the roots' z, and asking for less than their noise never ends.
inline constexpr double kNoiseFloor = 1e-12;

// One GK15 panel on [a, b] of g, whose 15 values come from values(a, b, out). The error estimate is the raw
// |K15 - G7|, the Gauss rule's error: conservative where the integrand has a kink (QUADPACK's scaled
// estimate assumes a smooth integrand and understates the error at the kinks where an influence sphere
// crosses the surface).
inline Quadrature panel(const std::function<void(const double* t, int n, double* out)>& values, double a, double b)
{
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    double t[15], g[15];
    for (int k = 0; k < 7; ++k) {
        t[2 * k] = c - h * kNodes[k];
        t[2 * k + 1] = c + h * kNodes[k];
    }
    t[14] = c;
    values(t, 15, g);
    double kronrod = kKronrod[7] * g[14], gauss = kGauss[3] * g[14], magnitude = kKronrod[7] * std::fabs(g[14]);
    for (int k = 0; k < 7; ++k) {
        kronrod += kKronrod[k] * (g[2 * k] + g[2 * k + 1]);
        magnitude += kKronrod[k] * (std::fabs(g[2 * k]) + std::fabs(g[2 * k + 1]));
        if (k % 2 == 1)
            gauss += kGauss[k / 2] * (g[2 * k] + g[2 * k + 1]);
    }
    return {kronrod * h, std::fabs((kronrod - gauss) * h), magnitude * std::fabs(h)};
}

// Adaptive GK15 on [a, b]: a panel is accepted when its error is within density * its length, or within
// the noise floor of its magnitude.
inline Quadrature adaptive(const std::function<void(const double* t, int n, double* out)>& values, double a, double b,
                           double density, int depth = 0)
{
    const Quadrature q = panel(values, a, b);
    if (q.error <= std::max(density * (b - a), kNoiseFloor * q.magnitude) || depth >= 48 || !(b > a))
        return q;
    const double m = 0.5 * (a + b);
    const Quadrature l = adaptive(values, a, m, density, depth + 1), r = adaptive(values, m, b, density, depth + 1);
    return {l.value + r.value, l.error + r.error, l.magnitude + r.magnitude};
}

// The total length of the union of the intervals [lo_k, hi_k]: the part of a line the tolerance is spread on.
inline double unionLength(std::vector<std::pair<double, double>> intervals)
{
    if (intervals.empty())
        return 0;
    std::sort(intervals.begin(), intervals.end());
    double total = 0, from = intervals[0].first, to = intervals[0].second;
    for (const auto& [lo, hi] : intervals) {
        if (lo > to) {
            total += to - from;
            from = lo;
        }
        to = std::max(to, hi);
    }
    return total + (to - from);
}

// Integral over [a, b] of a function whose behaviour is like sqrt(y - a) at a (when singularA) and like
// sqrt(b - y) at b (singularB), smooth otherwise: each singular end is removed by y = end +- t^2.
inline Quadrature integratePiece(const std::function<double(double)>& g, double a, double b, bool singularA,
                                 bool singularB, double density)
{
    auto plain = [&](double lo, double hi) {
        return adaptive(
            [&](const double* t, int n, double* out) {
                for (int k = 0; k < n; ++k)
                    out[k] = g(t[k]);
            },
            lo, hi, density);
    };
    // y = end + sign * t^2 on t in [0, sqrt(|m - end|)]: dy = 2 t dt.
    auto substituted = [&](double end, double sign, double m) {
        const double tMax = std::sqrt(std::fabs(m - end));
        const double scale = std::fabs(m - end) / std::max(tMax, 1e-300);
        return adaptive(
            [&](const double* t, int n, double* out) {
                for (int k = 0; k < n; ++k)
                    out[k] = g(end + sign * t[k] * t[k]) * 2 * t[k];
            },
            0, tMax, density * scale);
    };
    if (!singularA && !singularB)
        return plain(a, b);
    const double m = 0.5 * (a + b);
    const Quadrature l = singularA ? substituted(a, 1, m) : plain(a, m);
    const Quadrature r = singularB ? substituted(b, -1, m) : plain(m, b);
    return {l.value + r.value, l.error + r.error};
}

inline void sortUnique(std::vector<double>& v)
{
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

} // namespace mv::oracle::detail
