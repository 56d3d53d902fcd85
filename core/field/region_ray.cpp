#include "field/region_ray.h"

#include "field/element_frame.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mv {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// The least root >= lo of a t^2 + b t + c = 0 (a >= 0) where the quadratic goes down through 0, or kNever:
// a convex piece that starts at or above R^2 enters the region at its first root.
double firstFall(double a, double b, double c, double lo, double hi, double slack)
{
    if (a <= 0)
        return kNever; // no coordinate moves on this piece: D^2 is constant there, and not below R^2 at its start
    const double disc = b * b - 4 * a * c;
    if (disc <= 0)
        return kNever; // the piece's vertex does not reach below R^2 (a tangent ray only grazes the region)
    // The smaller root, without the cancellation of -b against the square root when b < 0.
    const double root = std::sqrt(disc);
    const double t = b > 0 ? (-b - root) / (2 * a) : 2 * c / (root - b);
    // Roundings may put the crossing a hair before a breakpoint that the previous piece saw just after.
    return t >= lo - slack && t <= hi ? std::max(t, lo) : kNever;
}

} // namespace

double rayEntersRegion(const Vec3& origin, const Vec3& dir, const Ball& ball)
{
    const ElementFrame f = elementFrame(ball);
    const Vec3 d0 = origin - ball.center;
    double l0[3], v[3];
    toLocal(f.m, d0.data(), l0);
    toLocal(f.m, dir.data(), v);
    const double r2 = ball.radius * ball.radius;
    double e[3];
    if (elementOffset(f.m, f.half, d0.data(), e) < r2)
        return 0.0;
    // Where a local coordinate crosses +-h_k the excess of that coordinate changes its formula: the pieces'
    // ends. At most six, so a fixed array sorted in place.
    std::array<double, 8> ends{};
    size_t n = 0;
    ends[n++] = 0.0;
    for (int k = 0; k < 3; ++k) {
        if (v[k] == 0)
            continue;
        const int sides = f.half[k] > 0 ? 2 : 1; // +-0 is one breakpoint
        for (int s = 0; s < sides; ++s)
            if (const double t = ((s == 0 ? f.half[k] : -f.half[k]) - l0[k]) / v[k]; t > 0)
                ends[n++] = t;
    }
    // An insertion sort of at most seven: std::sort on a prefix of a std::array trips GCC 12's -Warray-bounds.
    for (size_t a = 2; a < n; ++a)
        for (size_t b = a; b > 1 && ends[b] < ends[b - 1]; --b)
            std::swap(ends[b], ends[b - 1]);
    ends[n++] = kNever;
    const double scale = d0.norm() + std::sqrt(f.half[0] * f.half[0] + f.half[1] * f.half[1] + f.half[2] * f.half[2]);
    for (size_t i = 0; i + 1 < n; ++i) {
        const double lo = ends[i], hi = ends[i + 1];
        // Which side of its clamp each coordinate is on, read at the piece's middle; the excess is then
        // l_k - h_k, l_k + h_k or 0 on the whole piece.
        const double mid = hi == kNever ? lo + 1 + lo : 0.5 * (lo + hi);
        double a = 0, b = 0, c = -r2;
        for (int k = 0; k < 3; ++k) {
            const double at = l0[k] + mid * v[k];
            if (at > f.half[k] || at < -f.half[k]) {
                const double offset = l0[k] - (at > 0 ? f.half[k] : -f.half[k]);
                a += v[k] * v[k];
                b += 2 * offset * v[k];
                c += offset * offset;
            }
        }
        if (const double t = firstFall(a, b, c, lo, hi, 1e-12 * (scale + lo)); t != kNever)
            return t;
    }
    return kNever;
}

} // namespace mv
