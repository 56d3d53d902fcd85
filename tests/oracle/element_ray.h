#pragma once
// One metaball element of the oracle (ray_volume.h) along a vertical ray, from Blender's densfunc written out
// with plain numbers; only ray_volume.cpp includes it. Every type is read in one form,
//   u(p) = sum_k w_k clamp_k(p'_k)^2,  p'_k = axis_k . (p - c),
// with clamp_k(t) = t - h_k above h_k, t + h_k below -h_k and 0 between (Blender's clamp; h_k = 0 leaves t
// as it is): a ball has h = 0, a capsule h = (sx, 0, 0), a plane (sx, sy, 0), a cube (sx, sy, sz), all with
// w_k = 1 / R^2; an ellipsoid has h = 0 and w_k = 1 / (R s_k)^2. Along a vertical ray p'_k is linear in z, so
// u is a convex quadratic between the z where some p'_k = +-h_k: its extremes and its level crossings are
// found piece by piece, exactly.
#include "oracle/ray_volume.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mv::oracle::detail {

using Vec = std::array<double, 3>;

inline double dot(const Vec& a, const Vec& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vec cross(const Vec& a, const Vec& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

struct Element {
    Vec center{};
    std::array<Vec, 3> axis{}; // the local axes R e_k, in world coordinates
    Vec half{};                // h_k
    Vec weight{};              // w_k
    double radius = 1;
    double density = 1;
    bool sphere = false; // h = 0 and equal weights: u = w |p - c|^2 whatever the axes
};

// The columns of the rotation matrix of the quaternion (w, x, y, z), normalised first.
inline std::array<Vec, 3> rotationAxes(const std::array<double, 4>& quaternion)
{
    const double n = std::sqrt(quaternion[0] * quaternion[0] + quaternion[1] * quaternion[1] +
                               quaternion[2] * quaternion[2] + quaternion[3] * quaternion[3]);
    if (!(n > 0) || !std::isfinite(n))
        throw std::invalid_argument("oracle: an element's rotation is not a quaternion");
    const double w = quaternion[0] / n, x = quaternion[1] / n, y = quaternion[2] / n, z = quaternion[3] / n;
    return {Vec{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)},
            Vec{2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)},
            Vec{2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)}};
}

// A right-handed frame whose first axis is the unit vector a: a world-axis capsule's local frame.
inline std::array<Vec, 3> frameAlong(const Vec& a)
{
    // Crossing with the world axis a is least aligned with keeps the second axis well conditioned.
    int least = 0;
    for (int k = 1; k < 3; ++k)
        if (std::fabs(a[k]) < std::fabs(a[least]))
            least = k;
    Vec e{};
    e[least] = 1;
    Vec b = cross(a, e);
    const double nb = std::sqrt(dot(b, b));
    for (double& c : b)
        c /= nb;
    return {a, b, cross(a, b)};
}

inline Element makeElement(const OracleBall& b)
{
    if (!(b.radius > 0))
        throw std::invalid_argument("oracle: an element's radius must be > 0");
    for (double s : b.size)
        if (!(s >= 0))
            throw std::invalid_argument("oracle: an element's size must be >= 0");
    Element e;
    e.center = b.center;
    e.radius = b.radius;
    e.density = b.density;
    const double w = 1 / (b.radius * b.radius);
    e.weight = {w, w, w};
    const double axisLength = std::sqrt(dot(b.halfAxis, b.halfAxis));
    const bool worldCapsule = axisLength > 0 && (b.type == ElementType::Ball || b.type == ElementType::Capsule);
    if (worldCapsule) {
        e.axis = frameAlong({b.halfAxis[0] / axisLength, b.halfAxis[1] / axisLength, b.halfAxis[2] / axisLength});
        e.half = {axisLength, 0, 0};
        return e;
    }
    e.axis = rotationAxes(b.rotation);
    switch (b.type) {
    case ElementType::Ball: e.sphere = true; break;
    case ElementType::Capsule: e.half = {b.size[0], 0, 0}; break;
    case ElementType::Plane: e.half = {b.size[0], b.size[1], 0}; break;
    case ElementType::Cube: e.half = b.size; break;
    case ElementType::Ellipsoid:
        for (int k = 0; k < 3; ++k) {
            if (!(b.size[k] > 0))
                throw std::invalid_argument("oracle: an ellipsoid's size must be > 0");
            e.weight[k] = w / (b.size[k] * b.size[k]);
        }
        break;
    }
    e.sphere = e.sphere || (e.half == Vec{} && e.weight[0] == e.weight[1] && e.weight[1] == e.weight[2]);
    return e;
}

// Half the width of the set {u < level} across the direction d (unit): the box's support plus the
// ellipsoid's, sqrt(level sum_k (axis_k . d)^2 / w_k). Exact, so it bounds the element's shadow.
inline double support(const Element& e, const Vec& d, double level)
{
    double box = 0, ellipsoid = 0;
    for (int k = 0; k < 3; ++k) {
        const double c = dot(e.axis[k], d);
        box += e.half[k] * std::fabs(c);
        ellipsoid += c * c / e.weight[k];
    }
    return box + std::sqrt(level * ellipsoid);
}

// The largest |grad sqrt(u)|: the distance D / R moves by at most this per unit of p.
inline double distanceSlope(const Element& e)
{
    return std::sqrt(std::max({e.weight[0], e.weight[1], e.weight[2]}));
}

// The element's smallest length scale: R, or R times an ellipsoid's smallest stretch.
inline double featureSize(const Element& e)
{
    return 1 / distanceSlope(e);
}

// Real roots of a2 w^2 + a1 w + a0 = 0, appended to out.
inline void quadraticRoots(double a2, double a1, double a0, std::vector<double>& out)
{
    if (std::fabs(a2) < 1e-300) {
        if (std::fabs(a1) > 1e-300)
            out.push_back(-a0 / a1);
        return;
    }
    const double disc = a1 * a1 - 4 * a2 * a0;
    if (disc < 0)
        return;
    const double q = -0.5 * (a1 + std::copysign(std::sqrt(disc), a1));
    if (q != 0) {
        out.push_back(q / a2);
        out.push_back(a0 / q);
    } else {
        out.push_back(0);
    }
}

// The element along the ray (x, y, .): p'_k = alpha_k + beta_k (z - cz).
struct RayTerm {
    const Element* element = nullptr;
    double zc = 0;
    Vec alpha{}, beta{};
    std::array<double, 6> breaks{}; // the w = z - cz where some p'_k = +-h_k, sorted
    int breakCount = 0;

    double density() const { return element->density; }

    // u at z, and du/dz (continuous: the clamped coordinate is 0 where its formula changes).
    double u(double z, double* dudz = nullptr) const
    {
        const double w = z - zc;
        double sum = 0, slope = 0;
        for (int k = 0; k < 3; ++k) {
            const double t = alpha[k] + beta[k] * w, h = element->half[k];
            const double d = t > h ? t - h : t < -h ? t + h : 0;
            sum += element->weight[k] * d * d;
            slope += 2 * element->weight[k] * d * beta[k];
        }
        if (dudz)
            *dudz = slope;
        return sum;
    }

    // The length over which u changes by order one along the ray: 1 / sqrt(u's z^2 coefficient unclamped).
    double zScale() const
    {
        double a = 0;
        for (int k = 0; k < 3; ++k)
            a += element->weight[k] * beta[k] * beta[k];
        return 1 / std::sqrt(a);
    }

    // Calls piece(lo, hi, a2, a1, a0) for each piece of [wa, wb] between breaks, with u = a2 w^2 + a1 w + a0
    // on it (w = z - cz); the ends may be infinite.
    template <typename Piece>
    void forEachPiece(double wa, double wb, const Piece& piece) const
    {
        double lo = wa;
        for (int i = 0; i <= breakCount; ++i) {
            const double hi = i < breakCount ? std::min(breaks[size_t(i)], wb) : wb;
            if (hi <= lo)
                continue;
            // A point inside the piece tells which side of +-h_k each coordinate is on all along it.
            double mid = 0.5 * (lo + hi);
            if (std::isinf(lo) && std::isinf(hi))
                mid = 0;
            else if (std::isinf(lo))
                mid = hi - std::max(1.0, std::fabs(hi));
            else if (std::isinf(hi))
                mid = lo + std::max(1.0, std::fabs(lo));
            double a2 = 0, a1 = 0, a0 = 0;
            for (int k = 0; k < 3; ++k) {
                const double h = element->half[k], t = alpha[k] + beta[k] * mid;
                double g = alpha[k];
                if (h > 0) {
                    if (t > h)
                        g -= h;
                    else if (t < -h)
                        g += h;
                    else
                        continue;
                }
                const double wk = element->weight[k];
                a2 += wk * beta[k] * beta[k];
                a1 += 2 * wk * g * beta[k];
                a0 += wk * g * g;
            }
            piece(lo, hi, a2, a1, a0);
            lo = std::max(lo, hi);
            if (lo >= wb)
                break;
        }
    }

    // The smallest u on [za, zb] (either may be infinite): u is convex, its minimum on a piece at the
    // parabola's vertex or an end.
    double minU(double za, double zb) const
    {
        double best = std::numeric_limits<double>::infinity();
        if (std::isfinite(za))
            best = std::min(best, u(za));
        if (std::isfinite(zb))
            best = std::min(best, u(zb));
        forEachPiece(za - zc, zb - zc, [&](double lo, double hi, double a2, double a1, double a0) {
            if (a2 > 0)
                best = std::min(best, u(zc + std::clamp(-a1 / (2 * a2), lo, hi)));
            else
                best = std::min(best, a0); // no coordinate varies along the piece: u is constant on it
        });
        return best;
    }

    // The z where u = level, appended to out.
    void crossings(double level, std::vector<double>& out) const
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        std::vector<double> ws;
        forEachPiece(-kInf, kInf, [&](double lo, double hi, double a2, double a1, double a0) {
            ws.clear();
            quadraticRoots(a2, a1, a0 - level, ws);
            // Rounding may put a crossing at a break just outside both of its pieces; a crossing a little
            // outside only widens the interval the term is looked at on.
            const double slack =
                1e-12 * (zScale() + (std::isfinite(lo) ? std::fabs(lo) : 0) + (std::isfinite(hi) ? std::fabs(hi) : 0));
            for (double w : ws)
                if (w >= lo - slack && w <= hi + slack)
                    out.push_back(zc + w);
        });
    }
};

inline RayTerm rayTerm(const Element& e, double x, double y)
{
    RayTerm t;
    t.element = &e;
    t.zc = e.center[2];
    const double dx = x - e.center[0], dy = y - e.center[1];
    for (int k = 0; k < 3; ++k) {
        t.alpha[k] = e.axis[k][0] * dx + e.axis[k][1] * dy;
        t.beta[k] = e.axis[k][2];
        const double h = e.half[k];
        if (h > 0 && t.beta[k] != 0)
            for (double s : {-h, h})
                t.breaks[size_t(t.breakCount++)] = (s - t.alpha[k]) / t.beta[k];
    }
    // An insertion sort of at most six: std::sort on a prefix of a std::array trips GCC 12's -Warray-bounds.
    for (int a = 1; a < t.breakCount; ++a)
        for (int b = a; b > 0 && t.breaks[size_t(b)] < t.breaks[size_t(b - 1)]; --b)
            std::swap(t.breaks[size_t(b)], t.breaks[size_t(b - 1)]);
    return t;
}

// Where the rays along the line x that meet {u < level} begin and end, as [lo, hi]; false when none do. The
// smallest u along a ray is convex in y (u is jointly convex, and a partial minimum of a convex function is
// convex), so its minimum on the line and then its two level crossings are found by search and bisection;
// the ends returned are the outer ones of the last bracket.
inline bool elementShadow(const Element& e, double level, double x, double& lo, double& hi)
{
    const double dx = x - e.center[0];
    if (e.sphere) {
        const double rr = level / e.weight[0] - dx * dx;
        if (!(rr > 0))
            return false;
        const double w = std::sqrt(rr);
        lo = e.center[1] - w;
        hi = e.center[1] + w;
        return true;
    }
    if (std::fabs(dx) >= support(e, {1, 0, 0}, level))
        return false;
    const double reach = support(e, {0, 1, 0}, level);
    const double outLo = e.center[1] - 1.01 * reach, outHi = e.center[1] + 1.01 * reach;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    auto m = [&](double y) { return rayTerm(e, x, y).minU(-kInf, kInf) - level; };
    double a = outLo, b = outHi;
    for (int it = 0; it < 100; ++it) {
        const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
        if (m(m1) < m(m2))
            b = m2;
        else
            a = m1;
    }
    const double ym = 0.5 * (a + b);
    if (!(m(ym) < 0))
        return false;
    auto crossing = [&](double inside, double outside) {
        for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (inside + outside);
            if (mid == inside || mid == outside)
                break;
            (m(mid) < 0 ? inside : outside) = mid;
        }
        return outside;
    };
    lo = crossing(ym, outLo);
    hi = crossing(ym, outHi);
    return true;
}

// A clamped coordinate whose switching planes p'_k = +-h_k are vertical: every ray lies on one side of
// them, and the ray length is only C1 where a line of rays crosses one. Appends the y of those crossings on
// the line x within [lo, hi] (a plane that is also parallel to the lines is an x-break, xSwitches).
inline void ySwitches(const Element& e, double x, double lo, double hi, std::vector<double>& out)
{
    for (int k = 0; k < 3; ++k) {
        const Vec& a = e.axis[k];
        if (!(e.half[k] > 0) || std::fabs(a[2]) > 1e-9 || std::fabs(a[1]) <= 1e-9)
            continue;
        for (double s : {-e.half[k], e.half[k]}) {
            const double y = e.center[1] + (s - a[0] * (x - e.center[0])) / a[1];
            if (y > lo && y < hi)
                out.push_back(y);
        }
    }
}

// The x of the switching planes that are vertical and parallel to the lines of rays (their normal is x).
inline void xSwitches(const Element& e, std::vector<double>& out)
{
    for (int k = 0; k < 3; ++k) {
        const Vec& a = e.axis[k];
        if (e.half[k] > 0 && std::fabs(a[2]) <= 1e-9 && std::fabs(a[1]) <= 1e-9)
            for (double s : {-e.half[k], e.half[k]})
                out.push_back(e.center[0] + s / a[0]);
    }
}

// The volume of {u < 1}: the box grown by R (Steiner's formula), or the ellipsoid. The scale of the
// tolerance of the oracle's first pass.
inline double influenceVolume(const Element& e)
{
    constexpr double pi = 3.14159265358979323846;
    const double r = e.radius, a = 2 * e.half[0], b = 2 * e.half[1], c = 2 * e.half[2];
    const double grown = a * b * c + 2 * (a * b + b * c + c * a) * r + pi * (a + b + c) * r * r;
    return grown + 4.0 / 3.0 * pi / std::sqrt(e.weight[0] * e.weight[1] * e.weight[2]);
}

} // namespace mv::oracle::detail
