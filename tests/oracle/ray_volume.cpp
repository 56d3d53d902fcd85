#include "oracle/ray_volume.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace mv::oracle {

namespace {

enum class Kind { Murakami, Wyvill, Nishimura, Blender };

Kind kindOf(const std::string& name)
{
    if (name == "murakami")
        return Kind::Murakami;
    if (name == "wyvill")
        return Kind::Wyvill;
    if (name == "nishimura")
        return Kind::Nishimura;
    if (name == "blender")
        return Kind::Blender;
    throw std::invalid_argument("oracle: unknown kernel " + name);
}

// f and df/du at u = (d / R)^2, written out here from the formulas (paper Eqs. 2-4, Blender's (1 - u)^3).
struct Profile {
    double f = 0;
    double dfdu = 0;
};

Profile profile(Kind kind, double u)
{
    if (u >= 1)
        return {};
    switch (kind) {
    case Kind::Murakami: {
        const double a = 1 - u;
        return {a * a, -2 * a};
    }
    case Kind::Wyvill:
        return {((-4.0 / 9 * u + 17.0 / 9) * u - 22.0 / 9) * u + 1, (-4.0 / 3 * u + 34.0 / 9) * u - 22.0 / 9};
    case Kind::Nishimura: {
        if (u <= 1.0 / 9)
            return {1 - 3 * u, -3};
        const double s = std::sqrt(u), a = 1 - s;
        return {1.5 * a * a, -1.5 * a / s};
    }
    case Kind::Blender: {
        const double a = 1 - u;
        return {a * a * a, -3 * a * a};
    }
    }
    return {};
}

using Vec = std::array<double, 3>;

double dot(const Vec& a, const Vec& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool isCapsule(const OracleBall& b)
{
    return dot(b.halfAxis, b.halfAxis) > 0;
}

// Squared distance from p to the ball's skeleton (its centre, or its segment) and the derivative in z.
void skeletonDistance(const OracleBall& b, const Vec& p, double& d2, double& dd2dz)
{
    Vec q = b.center;
    if (isCapsule(b)) {
        const Vec v = {p[0] - b.center[0], p[1] - b.center[1], p[2] - b.center[2]};
        const double t = std::clamp(dot(v, b.halfAxis) / dot(b.halfAxis, b.halfAxis), -1.0, 1.0);
        for (int a = 0; a < 3; ++a)
            q[a] += t * b.halfAxis[a];
    }
    const Vec d = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
    d2 = dot(d, d);
    dd2dz = 2 * d[2]; // the gradient of the squared distance to a convex set is 2 (p - nearest point)
}

// Real roots of a2 w^2 + a1 w + a0 = 0, appended to out.
void quadraticRoots(double a2, double a1, double a0, std::vector<double>& out)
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

// The ray (x, y, .) and one ball: the z where its term changes formula (it enters or leaves the influence
// sphere, Nishimura's inner sphere, or a capsule's nearest point moves from an end onto the segment).
void zBreaks(const OracleBall& b, Kind kind, double x, double y, std::vector<double>& out)
{
    const double r2 = b.radius * b.radius;
    std::vector<double> levels = {r2};
    if (kind == Kind::Nishimura)
        levels.push_back(r2 / 9);
    // A sphere around point c: |p - c|^2 = (z - cz)^2 + rho^2.
    auto sphere = [&](const Vec& c, double zLo, double zHi) {
        const double rho2 = (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]);
        for (double level : levels)
            if (rho2 < level) {
                const double w = std::sqrt(level - rho2);
                for (double z : {c[2] - w, c[2] + w})
                    if (z > zLo && z < zHi)
                        out.push_back(z);
            }
    };
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (!isCapsule(b)) {
        sphere(b.center, -kInf, kInf);
        return;
    }
    const Vec& a = b.halfAxis;
    const double aa = dot(a, a);
    const double vx = x - b.center[0], vy = y - b.center[1];
    const double k = vx * a[0] + vy * a[1];
    // t(z) = (k + (z - cz) a_z) / |a|^2 runs linearly in z; it is -1 and +1 at these z.
    double zMinus = -kInf, zPlus = kInf; // the segment's middle piece lies between them
    if (a[2] != 0) {
        const double z1 = b.center[2] + (-aa - k) / a[2], z2 = b.center[2] + (aa - k) / a[2];
        zMinus = std::min(z1, z2);
        zPlus = std::max(z1, z2);
        out.push_back(z1);
        out.push_back(z2);
    } else if (std::fabs(k) >= aa) {
        // Horizontal axis and the ray beyond one end: the nearest point is that end for every z.
        const double s = k > 0 ? 1.0 : -1.0;
        sphere({b.center[0] + s * a[0], b.center[1] + s * a[1], b.center[2] + s * a[2]}, -kInf, kInf);
        return;
    }
    const Vec lowEnd = {b.center[0] - a[0], b.center[1] - a[1], b.center[2] - a[2]};
    const Vec highEnd = {b.center[0] + a[0], b.center[1] + a[1], b.center[2] + a[2]};
    if (a[2] != 0) {
        // Below zMinus the nearest point is the end that t = -1 or t = +1 reaches there.
        const bool lowIsMinus = a[2] > 0;
        sphere(lowIsMinus ? lowEnd : highEnd, -kInf, zMinus);
        sphere(lowIsMinus ? highEnd : lowEnd, zPlus, kInf);
    }
    // On the middle piece, d^2 = |v|^2 - (v . a)^2 / |a|^2 with w = z - cz.
    const double c2 = 1 - a[2] * a[2] / aa, c1 = -2 * k * a[2] / aa, c0 = vx * vx + vy * vy - k * k / aa;
    for (double level : levels) {
        std::vector<double> ws;
        quadraticRoots(c2, c1, c0 - level, ws);
        for (double w : ws) {
            const double z = b.center[2] + w;
            if (z > zMinus && z < zPlus)
                out.push_back(z);
        }
    }
}

// Where the ball's vertical shadow (the set of rays that meet its influence region) crosses the line x,
// as [lo, hi]; false when the line misses it. Also the y where the term's formula changes along the line
// in a way that is not smooth in y (a shadow's edge, Nishimura's inner shadow, a vertical switching plane).
bool lineShadow(const OracleBall& b, Kind kind, double x, double& lo, double& hi, std::vector<double>& breaks)
{
    const double r = b.radius;
    if (!isCapsule(b)) {
        const double dx = x - b.center[0];
        if (std::fabs(dx) >= r)
            return false;
        const double w = std::sqrt(r * r - dx * dx);
        lo = b.center[1] - w;
        hi = b.center[1] + w;
        breaks.push_back(lo);
        breaks.push_back(hi);
        if (kind == Kind::Nishimura && std::fabs(dx) < r / 3) {
            const double wi = std::sqrt(r * r / 9 - dx * dx);
            breaks.push_back(b.center[1] - wi);
            breaks.push_back(b.center[1] + wi);
        }
        return true;
    }
    // The shadow is the stadium of radius r around the projected segment; on a line it is an interval whose
    // ends lie on the circles around the projected ends or on the two offset lines.
    const Vec& a = b.halfAxis;
    const double px[2] = {b.center[0] - a[0], b.center[0] + a[0]}, py[2] = {b.center[1] - a[1], b.center[1] + a[1]};
    auto dist2 = [&](double yy, double rr) {
        const double ex = px[1] - px[0], ey = py[1] - py[0], len2 = ex * ex + ey * ey;
        double t = len2 > 0 ? ((x - px[0]) * ex + (yy - py[0]) * ey) / len2 : 0;
        t = std::clamp(t, 0.0, 1.0);
        const double dx = x - (px[0] + t * ex), dy = yy - (py[0] + t * ey);
        return dx * dx + dy * dy - rr;
    };
    auto interval = [&](double rr, double& ylo, double& yhi) {
        // dist2 is convex in y: find its minimum on the line, then the two crossings by bisection.
        double a0 = std::min(py[0], py[1]) - 2 * r, b0 = std::max(py[0], py[1]) + 2 * r;
        for (int it = 0; it < 200; ++it) {
            const double m1 = a0 + (b0 - a0) / 3, m2 = b0 - (b0 - a0) / 3;
            if (dist2(m1, rr) < dist2(m2, rr))
                b0 = m2;
            else
                a0 = m1;
        }
        const double ym = 0.5 * (a0 + b0);
        if (!(dist2(ym, rr) < 0))
            return false;
        auto crossing = [&](double inside, double outside) {
            for (int it = 0; it < 200; ++it) {
                const double m = 0.5 * (inside + outside);
                if (m == inside || m == outside)
                    break;
                (dist2(m, rr) < 0 ? inside : outside) = m;
            }
            return 0.5 * (inside + outside);
        };
        ylo = crossing(ym, std::min(py[0], py[1]) - 2 * r);
        yhi = crossing(ym, std::max(py[0], py[1]) + 2 * r);
        return true;
    };
    if (!interval(r * r, lo, hi))
        return false;
    breaks.push_back(lo);
    breaks.push_back(hi);
    double ilo = 0, ihi = 0;
    if (kind == Kind::Nishimura && interval(r * r / 9, ilo, ihi)) {
        breaks.push_back(ilo);
        breaks.push_back(ihi);
    }
    if (a[2] == 0 && a[1] != 0) {
        // Horizontal axis: the planes t = -1, +1 are vertical, and each ray lies on one side of them.
        const double aa = dot(a, a);
        for (double s : {-1.0, 1.0})
            breaks.push_back(b.center[1] + (s * aa - (x - b.center[0]) * a[0]) / a[1]);
    }
    return true;
}

// Sum over the ray's balls of q f and its z-derivative, minus T0.
struct RayField {
    const OracleScene& scene;
    Kind kind;
    double x, y;
    std::vector<const OracleBall*> balls;

    double value(double z, double* slope = nullptr) const
    {
        double sum = -scene.threshold, ds = 0;
        for (const OracleBall* b : balls) {
            double d2 = 0, dd2 = 0;
            skeletonDistance(*b, {x, y, z}, d2, dd2);
            const double inv = 1 / (b->radius * b->radius);
            const Profile p = profile(kind, d2 * inv);
            sum += b->density * p.f;
            ds += b->density * p.dfdu * dd2 * inv;
        }
        if (slope)
            *slope = ds;
        return sum;
    }
};

// A root of g in [a, b] where g(a) and g(b) differ in sign (Illinois, then bisection if it stalls).
template <typename G>
double bracketedRoot(const G& g, double a, double b, double ga, double gb)
{
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        const double width = b - a;
        if (!(width > 4 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(a), std::fabs(b))))
            break;
        double m = (a * gb - b * ga) / (gb - ga);
        if (!(m > a && m < b) || it % 8 == 7)
            m = 0.5 * (a + b); // a bisection now and then bounds the iterations whatever the shape
        const double gm = g(m);
        if (gm == 0)
            return m;
        if ((gm > 0) == (ga > 0)) {
            a = m;
            ga = gm;
            if (side == -1)
                gb *= 0.5;
            side = -1;
        } else {
            b = m;
            gb = gm;
            if (side == 1)
                ga *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (a + b);
}

// The length of {F > 0} and the number of sign changes on [z0, z1], from samples `step` apart: a sign change
// between samples is one root; an extremum between them (a sign change of F', which is continuous for these
// C1 kernels) at which F crosses 0 is a pair.
void sampledPiece(const RayField& field, double z0, double z1, double step, RayLength& out)
{
    const int n = std::clamp(int(std::ceil((z1 - z0) / step)), 2, 4096);
    double za = z0, sa = 0;
    double fa = field.value(za, &sa);
    for (int k = 1; k <= n; ++k) {
        const double zb = k == n ? z1 : z0 + (z1 - z0) * k / n;
        double sb = 0;
        const double fb = field.value(zb, &sb);
        const bool pa = fa > 0, pb = fb > 0;
        auto f = [&](double z) { return field.value(z); };
        if (pa != pb) {
            const double r = bracketedRoot(f, za, zb, fa, fb);
            out.length += pa ? r - za : zb - r;
            out.roots += 1;
        } else if ((sa > 0) != (sb > 0) && sa != 0 && sb != 0) {
            auto slope = [&](double z) {
                double s = 0;
                field.value(z, &s);
                return s;
            };
            const double zc = bracketedRoot(slope, za, zb, sa, sb);
            const double fc = field.value(zc);
            if ((fc > 0) != pa) {
                const double r1 = bracketedRoot(f, za, zc, fa, fc), r2 = bracketedRoot(f, zc, zb, fc, fb);
                out.length += pa ? (r1 - za) + (zb - r2) : r2 - r1;
                out.roots += 2;
            } else if (pa) {
                out.length += zb - za;
            }
        } else if (pa) {
            out.length += zb - za;
        }
        za = zb;
        fa = fb;
        sa = sb;
    }
}

// Squared distance from the vertical segment (x, y, [a, b]) to a capsule's segment: the smallest squared
// distance from the ball's skeleton to any point of the ray piece (Ericson, Real-Time Collision Detection 5.1.9).
double segmentSegmentDistance2(const Vec& p0, const Vec& p1, const Vec& q0, const Vec& q1)
{
    const Vec d1 = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, d2 = {q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]};
    const Vec r = {p0[0] - q0[0], p0[1] - q0[1], p0[2] - q0[2]};
    const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
    double s = 0, t = 0;
    if (a <= 1e-300 && e <= 1e-300) {
        s = t = 0;
    } else if (a <= 1e-300) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = dot(d1, r);
        if (e <= 1e-300) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double bb = dot(d1, d2), denom = a * e - bb * bb;
            s = denom > 0 ? std::clamp((bb * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (bb * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((bb - c) / a, 0.0, 1.0);
            }
        }
    }
    double d2sum = 0;
    for (int k = 0; k < 3; ++k) {
        const double w = (p0[k] + s * d1[k]) - (q0[k] + t * d2[k]);
        d2sum += w * w;
    }
    return d2sum;
}

// A ray's ball with the z-interval where the ray lies in its influence region.
struct RayBall {
    const OracleBall* ball;
    double zLo, zHi;
};

std::vector<const OracleBall*> activePointers(const std::vector<RayBall>& balls)
{
    std::vector<const OracleBall*> out;
    for (const RayBall& rb : balls)
        out.push_back(rb.ball);
    return out;
}

// Bounds of F over the ray piece [a, b]: each term's range from the smallest and largest distance to the
// ball's skeleton there (f decreases; the squared distance along a line is convex, so its largest value is at
// an end).
void pieceBounds(const RayField& field, const std::vector<RayBall>& balls, double a, double b, double& lo, double& hi)
{
    lo = hi = -field.scene.threshold;
    for (const RayBall& rb : balls) {
        const OracleBall& o = *rb.ball;
        double dA = 0, dB = 0, unused = 0;
        skeletonDistance(o, {field.x, field.y, a}, dA, unused);
        skeletonDistance(o, {field.x, field.y, b}, dB, unused);
        double dMin = 0;
        if (isCapsule(o)) {
            const Vec q0 = {o.center[0] - o.halfAxis[0], o.center[1] - o.halfAxis[1], o.center[2] - o.halfAxis[2]};
            const Vec q1 = {o.center[0] + o.halfAxis[0], o.center[1] + o.halfAxis[1], o.center[2] + o.halfAxis[2]};
            dMin = segmentSegmentDistance2({field.x, field.y, a}, {field.x, field.y, b}, q0, q1);
        } else {
            const double rho2 =
                (field.x - o.center[0]) * (field.x - o.center[0]) + (field.y - o.center[1]) * (field.y - o.center[1]);
            const double dz = std::max(0.0, std::max(a - o.center[2], o.center[2] - b));
            dMin = rho2 + dz * dz;
        }
        const double inv = 1 / (o.radius * o.radius);
        lo += o.density * profile(field.kind, std::max(dA, dB) * inv).f;
        hi += o.density * profile(field.kind, dMin * inv).f;
    }
}

// Splits [a, b] until F is certainly positive or certainly not there, or the piece is short enough to sample.
void adaptivePiece(const RayField& field, const std::vector<RayBall>& balls, double a, double b, RayLength& out,
                   int depth = 0)
{
    std::vector<RayBall> active;
    double step = std::numeric_limits<double>::infinity();
    for (const RayBall& rb : balls)
        if (rb.zHi > a && rb.zLo < b) {
            active.push_back(rb);
            step = std::min(step, rb.ball->radius / 16);
        }
    if (active.empty())
        return;
    double lo = 0, hi = 0;
    pieceBounds(field, active, a, b, lo, hi);
    // Margins for rounding: the bounds are sums of a few dozen terms of size q.
    const double margin = 1e-12 * (1 + field.scene.threshold);
    const bool last = hi < -margin || lo > margin || b - a <= 4 * step || depth >= 60;
    if (last)
        out.maxBound = std::max(out.maxBound, hi); // the pieces that end the recursion cover the ray
    if (hi < -margin)
        return;
    if (lo > margin) {
        out.length += b - a;
        return;
    }
    if (b - a <= 4 * step || depth >= 60) {
        const RayField local{field.scene, field.kind, field.x, field.y, activePointers(active)};
        sampledPiece(local, a, b, step, out);
        return;
    }
    const double m = 0.5 * (a + b);
    adaptivePiece(field, active, a, m, out, depth + 1);
    adaptivePiece(field, active, m, b, out, depth + 1);
}

RayLength castRay(const OracleScene& scene, Kind kind, double x, double y, const std::vector<const OracleBall*>& balls)
{
    RayLength out;
    out.maxBound = -scene.threshold; // where no ball reaches, F = -T0
    if (balls.empty())
        return out;
    std::vector<RayBall> rayBalls;
    double zLo = std::numeric_limits<double>::infinity(), zHi = -zLo;
    std::vector<double> crossings;
    for (const OracleBall* b : balls) {
        crossings.clear();
        zBreaks(*b, kind, x, y, crossings);
        if (crossings.empty())
            continue;
        // The influence region's ends along the ray are the outermost crossings (the distance is convex).
        const auto [lo, hi] = std::minmax_element(crossings.begin(), crossings.end());
        rayBalls.push_back({b, *lo, *hi});
        zLo = std::min(zLo, *lo);
        zHi = std::max(zHi, *hi);
    }
    if (rayBalls.empty())
        return out;
    const RayField field{scene, kind, x, y, balls};
    adaptivePiece(field, rayBalls, zLo, zHi, out);
    return out;
}

// Gauss-Kronrod 7-15 (QUADPACK's nodes and weights).
constexpr double kNodes[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                              0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                              0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                              0.207784955007898467600689403773245, 0.0};
constexpr double kKronrod[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kGauss[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                              0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Quadrature {
    double value = 0;
    double error = 0;
    double magnitude = 0; // the integral of |g|: what rounding in g's values is relative to
};

// A panel whose error is below this share of its magnitude is accepted whatever the tolerance: the ray
// lengths are exact only to rounding of the roots' z, and asking for less than their noise never ends.
constexpr double kNoiseFloor = 1e-12;

// One GK15 panel on [a, b] of g, whose 15 values come from values(a, b, out). The error estimate is the raw
// |K15 - G7|, the Gauss rule's error: conservative where the integrand has a kink (QUADPACK's scaled
// estimate assumes a smooth integrand and understates the error at the kinks where an influence sphere
// crosses the surface).
Quadrature panel(const std::function<void(const double* t, int n, double* out)>& values, double a, double b)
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
Quadrature adaptive(const std::function<void(const double* t, int n, double* out)>& values, double a, double b,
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
double unionLength(std::vector<std::pair<double, double>> intervals)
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
Quadrature integratePiece(const std::function<double(double)>& g, double a, double b, bool singularA, bool singularB,
                          double density)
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

void sortUnique(std::vector<double>& v)
{
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

// The largest |df/ds| of the kernel, sampled finely and rounded up: F changes by at most q K / R per unit of
// distance for each ball.
double kernelSlopeBound(Kind kind)
{
    double k = 0;
    for (int i = 1; i < 100000; ++i) {
        const double s = i / 100000.0;
        k = std::max(k, std::fabs(profile(kind, s * s).dfdu * 2 * s));
    }
    return 1.05 * k;
}

class Integrator {
public:
    Integrator(const OracleScene& scene) : scene_(scene), kind_(kindOf(scene.kernel)), slope_(kernelSlopeBound(kind_))
    {
    }

    // Integral over y of the ray length along the line x, to absolute error about tolerance.
    Quadrature line(double x, double tolerance)
    {
        std::vector<const OracleBall*> onLine;
        std::vector<double> lo, hi, breaks;
        double smallest = INFINITY;
        for (const OracleBall& b : scene_.balls) {
            double l = 0, h = 0;
            if (lineShadow(b, kind_, x, l, h, breaks)) {
                onLine.push_back(&b);
                lo.push_back(l);
                hi.push_back(h);
                smallest = std::min(smallest, b.radius);
            }
        }
        if (onLine.empty())
            return {};
        sortUnique(breaks);
        std::vector<std::pair<double, double>> shadows;
        for (size_t k = 0; k < lo.size(); ++k)
            shadows.emplace_back(lo[k], hi[k]);
        const double density = tolerance / std::max(unionLength(shadows), 1e-300);
        std::vector<const OracleBall*> scratch;
        auto ray = [&](double y) {
            scratch.clear();
            for (size_t k = 0; k < onLine.size(); ++k)
                if (y > lo[k] && y < hi[k])
                    scratch.push_back(onLine[k]);
            rays_.fetch_add(1, std::memory_order_relaxed);
            return castRay(scene_, kind_, x, y, scratch);
        };
        Quadrature total;
        for (size_t k = 0; k + 1 < breaks.size(); ++k) {
            const double a = breaks[k], b = breaks[k + 1];
            if (!(b > a))
                continue;
            // F's Lipschitz constant in y along this piece, from the balls whose shadow reaches it.
            double lipschitz = 0;
            for (size_t j = 0; j < onLine.size(); ++j)
                if (hi[j] > a && lo[j] < b)
                    lipschitz += onLine[j]->density * slope_ / onLine[j]->radius;
            for (const auto& [s0, s1, singular0, singular1] : smoothSpans(ray, a, b, smallest, lipschitz)) {
                const Quadrature q =
                    integratePiece([&](double y) { return ray(y).length; }, s0, s1, singular0, singular1, density);
                total.value += q.value;
                total.error += q.error;
            }
        }
        return total;
    }

    Quadrature volume(double tolerance)
    {
        std::vector<double> breaks;
        std::vector<std::pair<double, double>> reaches;
        for (const OracleBall& b : scene_.balls) {
            const double reach = b.radius + std::fabs(b.halfAxis[0]);
            breaks.push_back(b.center[0] - reach);
            breaks.push_back(b.center[0] + reach);
            reaches.emplace_back(b.center[0] - reach, b.center[0] + reach);
            if (kind_ == Kind::Nishimura && !isCapsule(b)) {
                breaks.push_back(b.center[0] - b.radius / 3);
                breaks.push_back(b.center[0] + b.radius / 3);
            }
        }
        if (breaks.empty())
            return {};
        sortUnique(breaks);
        const double span = unionLength(reaches);
        // The lines are asked for twenty times the accuracy the integral over x needs per unit of x, so that
        // their own errors cannot look like a wrong panel to it.
        const double lineTolerance = 0.05 * tolerance / span;
        const double density = 0.8 * tolerance / span;
        Quadrature total;
        auto lines = [&](const double* t, int n, double* out) {
            std::vector<Quadrature> q(static_cast<size_t>(n));
            tbb::parallel_for(0, n, [&](int k) { q[size_t(k)] = line(t[k], lineTolerance); });
            for (int k = 0; k < n; ++k) {
                out[k] = q[size_t(k)].value;
                lineError_ += q[size_t(k)].error;
            }
        };
        for (size_t k = 0; k + 1 < breaks.size(); ++k) {
            const Quadrature q = adaptive(lines, breaks[k], breaks[k + 1], density);
            total.value += q.value;
            total.error += q.error;
        }
        return total;
    }

    uint64_t rays() const { return rays_.load(); }

private:
    struct Span {
        double a, b;
        bool singularA, singularB;
    };

    // Splits [a, b] at the silhouettes, where the ray's root count changes, found by bisection on the count
    // between probes. Between two probes that see no root a sliver of liquid can hide only if F's bound along
    // the rays, moved by the Lipschitz constant, reaches 0 somewhere between them: then the gap is probed
    // again, down to gaps a thousandth of the smallest radius wide. A sliver narrower than that lies where the
    // line passes within (1e-3 R)^2 / R of a component's extreme, and all of them together hold under
    // (1e-3 R)^4 / R of volume: far below any tolerance the oracle is asked for.
    template <typename Ray>
    std::vector<Span> smoothSpans(const Ray& ray, double a, double b, double smallestRadius, double lipschitz) const
    {
        // Probes a quarter of the smallest radius apart, at least four.
        const int probes = std::clamp(int(std::ceil((b - a) / (0.25 * smallestRadius))), 4, 64);
        std::vector<double> at(size_t(probes) + 1);
        std::vector<RayLength> seen(size_t(probes) + 1);
        for (int k = 0; k <= probes; ++k) {
            // Just inside the ends: on a shadow's edge the ray is tangent to an influence sphere.
            const double t = (k == 0 ? 1e-9 : k == probes ? 1 - 1e-9 : double(k) / probes);
            at[size_t(k)] = a + (b - a) * t;
            seen[size_t(k)] = ray(at[size_t(k)]);
        }
        const double resolution = 1e-15 * std::max({std::fabs(a), std::fabs(b), b - a});
        const double narrowest = 1e-3 * smallestRadius;
        std::vector<double> silhouettes;
        std::function<void(double, const RayLength&, double, const RayLength&)> scan =
            [&](double lo, const RayLength& rLo, double hi, const RayLength& rHi) {
                const double m = 0.5 * (lo + hi);
                if (rLo.roots != rHi.roots) {
                    if (m <= lo || m >= hi || hi - lo <= resolution) {
                        silhouettes.push_back(m);
                        return;
                    }
                } else if (rLo.roots != 0 || hi - lo <= narrowest ||
                           rLo.maxBound + rHi.maxBound + lipschitz * (hi - lo) < 0) {
                    return;
                }
                const RayLength rm = ray(m);
                scan(lo, rLo, m, rm);
                scan(m, rm, hi, rHi);
            };
        for (int k = 0; k < probes; ++k)
            scan(at[size_t(k)], seen[size_t(k)], at[size_t(k + 1)], seen[size_t(k + 1)]);
        std::vector<Span> spans;
        double from = a;
        bool singularFrom = false;
        for (double s : silhouettes) {
            if (s > from)
                spans.push_back({from, s, singularFrom, true});
            from = s;
            singularFrom = true;
        }
        if (b > from)
            spans.push_back({from, b, singularFrom, false});
        return spans;
    }

    const OracleScene& scene_;
    Kind kind_;
    double slope_;
    std::atomic<uint64_t> rays_{0};
    double lineError_ = 0;
};

} // namespace

RayLength rayLength(const OracleScene& scene, double x, double y)
{
    const Kind kind = kindOf(scene.kernel);
    std::vector<const OracleBall*> balls;
    std::vector<double> unused;
    for (const OracleBall& b : scene.balls) {
        double lo = 0, hi = 0;
        if (lineShadow(b, kind, x, lo, hi, unused) && y > lo && y < hi)
            balls.push_back(&b);
    }
    return castRay(scene, kind, x, y, balls);
}

OracleResult rayVolume(const OracleScene& scene, double relTolerance)
{
    OracleResult out;
    if (scene.balls.empty())
        return out;
    // A first pass to an absolute tolerance from the balls' own volumes sets the scale of the second.
    double scale = 0;
    for (const OracleBall& b : scene.balls)
        scale += 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius;
    Integrator coarse(scene);
    Quadrature q = coarse.volume(1e-3 * scale);
    out.rays += coarse.rays();
    for (int pass = 0; pass < 4 && q.value < 1e-2 * scale; ++pass) {
        // A small liquid next to the balls' volumes: tighten until it is resolved relative to itself.
        scale *= 1e-3;
        Integrator again(scene);
        q = again.volume(1e-3 * scale);
        out.rays += again.rays();
    }
    if (q.value > 0) {
        Integrator fine(scene);
        q = fine.volume(relTolerance * q.value);
        out.rays += fine.rays();
    }
    out.volume = q.value;
    out.errorEstimate = q.error;
    return out;
}

} // namespace mv::oracle
