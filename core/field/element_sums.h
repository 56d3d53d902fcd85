#pragma once
#include "field/element_frame.h"
#include "field/kernel.h"

#include <algorithm>
#include <cmath>

namespace mv {

template <typename Derived>
class ProfileKernel;

// The loops for a field with Blender's other element types or negative elements (BallView::frame set),
// which ElementKernel runs: element i's term is q f(D^2 / R^2) with D^2 = |excess(M (p - c))|^2
// (ElementFrame), and q may be negative. Every range here is signed: a negative element's least term is at
// its nearest point, not its farthest.
template <typename Derived>
struct ElementSums {
    using Base = ProfileKernel<Derived>;

    static const double* matrix(const BallView& b, uint32_t i) { return b.frame + 9 * size_t(i); }
    static const double* half(const BallView& b, uint32_t i) { return b.half + 3 * size_t(i); }
    static void centre(const BallView& b, uint32_t i, double c[3])
    {
        c[0] = b.x[i];
        c[1] = b.y[i];
        c[2] = b.z[i];
    }

    // Element i's squared distances to the box: a lower bound on the nearest and an upper one on the farthest.
    static void nearFar(const double lo[3], const double hi[3], const BallView& b, uint32_t i, double& near2,
                        double& far2)
    {
        if (isPoint(b, i)) {
            const double c[3] = {b.x[i], b.y[i], b.z[i]};
            Base::pointNearFar(lo, hi, c, near2, far2);
            return;
        }
        double c[3];
        centre(b, i, c);
        near2 = elementBoxNearSq(matrix(b, i), half(b, i), c, lo, hi);
        far2 = near2 < b.radiusSq[i] ? elementFarSq(matrix(b, i), half(b, i), c, lo, hi) : near2;
    }

    // q f over u in [uLo, uHi], as a signed range.
    static void addSigned(double q, double uLo, double uHi, double& lb, double& ub)
    {
        const double atNear = q * Derived::f(uLo), atFar = q * Derived::f(uHi);
        lb += std::min(atNear, atFar);
        ub += std::max(atNear, atFar);
    }

    static Range tightSum(const double lo[3], const double hi[3], const BallView& b, const uint32_t* ids, size_t n)
    {
        double lb = 0, ub = 0;
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            double near2, far2;
            nearFar(lo, hi, b, i, near2, far2);
            const double inv = b.invRadiusSq[i];
            addSigned(b.density[i], near2 * inv, far2 * inv, lb, ub);
        }
        return {lb, ub};
    }

    // Whether element i is a point ball (M = I, no clamp), whose distances to a box are exact per axis.
    static bool isPoint(const BallView& b, uint32_t i)
    {
        const double* mm = matrix(b, i);
        const double* h = half(b, i);
        return mm[0] == 1 && mm[4] == 1 && mm[8] == 1 && mm[1] == 0 && mm[2] == 0 && mm[3] == 0 && mm[5] == 0 &&
               mm[6] == 0 && mm[7] == 0 && h[0] == 0 && h[1] == 0 && h[2] == 0;
    }

    // A point ball's signed ranges on the eight octants: per half-axis the nearest and farthest offsets, as
    // PointTerms::addOctants takes them.
    static void addPointOctants(const double lo[3], const double mid[3], const double hi[3], const BallView& b,
                                uint32_t i, double lb[8], double ub[8], uint32_t m[8])
    {
        const double c[3] = {b.x[i], b.y[i], b.z[i]};
        double near[3][2], far[3][2];
        for (int a = 0; a < 3; ++a) {
            const double bounds[3] = {lo[a], mid[a], hi[a]};
            for (int h = 0; h < 2; ++h) {
                const double toLo = c[a] - bounds[h], toHi = bounds[h + 1] - c[a];
                const double f = toLo > toHi ? toLo : toHi;
                const double d = toLo < 0 ? -toLo : (toHi < 0 ? -toHi : 0.0);
                far[a][h] = f * f;
                near[a][h] = d * d;
            }
        }
        const double inv = b.invRadiusSq[i], r2 = b.radiusSq[i], q = b.density[i];
        for (int o = 0; o < 8; ++o) {
            const int hx = o & 1, hy = (o >> 1) & 1, hz = o >> 2;
            const double nearSq = near[0][hx] + near[1][hy] + near[2][hz];
            if (!(nearSq < r2))
                continue;
            addSigned(q, nearSq * inv, (far[0][hx] + far[1][hy] + far[2][hz]) * inv, lb[o], ub[o]);
            ++m[o];
        }
    }

    static void tightSumOctants(const double lo[3], const double mid[3], const double hi[3], const BallView& b,
                                const uint32_t* ids, size_t n, Range out[8], uint32_t meets[8])
    {
        double lb[8] = {}, ub[8] = {};
        uint32_t m[8] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            if (isPoint(b, i)) {
                addPointOctants(lo, mid, hi, b, i, lb, ub, m);
                continue;
            }
            const double inv = b.invRadiusSq[i], r2 = b.radiusSq[i];
            for (int o = 0; o < 8; ++o) {
                const double oLo[3] = {o & 1 ? mid[0] : lo[0], o & 2 ? mid[1] : lo[1], o & 4 ? mid[2] : lo[2]};
                const double oHi[3] = {o & 1 ? hi[0] : mid[0], o & 2 ? hi[1] : mid[1], o & 4 ? hi[2] : mid[2]};
                double near2, far2;
                nearFar(oLo, oHi, b, i, near2, far2);
                if (!(near2 < r2))
                    continue;
                addSigned(b.density[i], near2 * inv, far2 * inv, lb[o], ub[o]);
                ++m[o];
            }
        }
        for (int o = 0; o < 8; ++o) {
            out[o] = {lb[o], ub[o]};
            meets[o] = m[o];
        }
    }

    // Element i at p: u, the gradient direction v = M^T e (grad D^2 = 2 v) and which local axes are beyond
    // their clamp (D^2's Hessian is 2 M^T diag(beyond) M).
    static double offset(const double p[3], const BallView& b, uint32_t i, double v[3], bool beyond[3])
    {
        double c[3], e[3];
        centre(b, i, c);
        const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
        const double* mm = matrix(b, i);
        const double* h = half(b, i);
        const double u = elementOffset(mm, h, d, e) * b.invRadiusSq[i];
        for (int j = 0; j < 3; ++j)
            v[j] = mm[j] * e[0] + mm[3 + j] * e[1] + mm[6 + j] * e[2];
        for (int k = 0; k < 3; ++k)
            beyond[k] = h[k] == 0 || e[k] != 0;
        return u;
    }

    static double sampleSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n, double gradient[3])
    {
        double sum = 0, g[3] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            double v[3];
            bool beyond[3];
            const double u = offset(p, b, i, v, beyond), q = b.density[i];
            sum += q * Derived::f(u);
            const double w = q * Derived::g(u) * b.invRadiusSq[i];
            for (int a = 0; a < 3; ++a)
                g[a] += w * v[a];
        }
        for (int a = 0; a < 3; ++a)
            gradient[a] = g[a];
        return sum;
    }

    // Entry e (xx, yy, zz, xy, xz, yz) of M^T diag(beyond) M.
    static double projection(const double* mm, const bool beyond[3], int a, int c)
    {
        double s = 0;
        for (int k = 0; k < 3; ++k)
            if (beyond[k])
                s += mm[3 * k + a] * mm[3 * k + c];
        return s;
    }

    static constexpr int kPairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};

    // Element i's value, gradient and Hessian at p added to s: q / R^2 (g M^T D M + 2 / R^2 dg v v^T).
    static void addValue(TermSums& s, const double p[3], const BallView& b, uint32_t i)
    {
        double v[3];
        bool beyond[3];
        const double u = offset(p, b, i, v, beyond), q = b.density[i], inv = b.invRadiusSq[i];
        s.value += q * Derived::f(u);
        const double w = q * Derived::g(u) * inv, vv = 2 * q * Derived::dg(u) * inv * inv;
        for (int a = 0; a < 3; ++a)
            s.gradient[a] += w * v[a];
        for (int e = 0; e < 6; ++e) {
            const int a = kPairs[e][0], c = kPairs[e][1];
            s.hessian[e] += w * projection(matrix(b, i), beyond, a, c) + vv * v[a] * v[c];
        }
    }

    static double sampleSecondOrderSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n,
                                       double gradient[3], double hessian[6])
    {
        TermSums s;
        for (size_t k = 0; k < n; ++k)
            addValue(s, p, b, ids[k]);
        for (int a = 0; a < 3; ++a)
            gradient[a] = s.gradient[a];
        for (int a = 0; a < 6; ++a)
            hessian[a] = s.hessian[a];
        return s.value;
    }

    static Range times(const Range& x, const Range& y)
    {
        const double p1 = x.lo * y.lo, p2 = x.lo * y.hi, p3 = x.hi * y.lo, p4 = x.hi * y.hi;
        return {std::min(std::min(p1, p2), std::min(p3, p4)), std::max(std::max(p1, p2), std::max(p3, p4))};
    }

    // The enclosure of element i's Hessian over the box, added to [eLo, eHi]: the form of addValue with g and
    // dg over their ranges on [uLo, uHi], v = M^T e over the excess's ranges, and diag(beyond) over {0, 1}
    // where the box crosses a clamp's end, which is also a kink (D^2's second derivative jumps there).
    static void addEnclosure(TermSums& s, double eLo[6], double eHi[6], const double lo[3], const double hi[3],
                             const BallView& b, uint32_t i, double uLo, double uHi)
    {
        double c[3], lLo[3], lHi[3];
        centre(b, i, c);
        const double* mm = matrix(b, i);
        const double* h = half(b, i);
        localRanges(mm, c, lo, hi, lLo, lHi);
        Range ex[3], beyond[3];
        bool across = false;
        for (int k = 0; k < 3; ++k) {
            ex[k] = {clampExcess(lLo[k], h[k]), clampExcess(lHi[k], h[k])};
            const bool inside = h[k] > 0 && lLo[k] >= -h[k] && lHi[k] <= h[k];
            const bool outside = h[k] == 0 || lLo[k] > h[k] || lHi[k] < -h[k];
            beyond[k] = inside ? Range{0, 0} : (outside ? Range{1, 1} : Range{0, 1});
            across = across || (!inside && !outside);
        }
        if (Base::kinkedOn(uLo, uHi) || across)
            ++s.kinks;
        Range v[3];
        for (int j = 0; j < 3; ++j) {
            v[j] = {0, 0};
            for (int k = 0; k < 3; ++k) {
                const Range t = times(Range{mm[3 * k + j], mm[3 * k + j]}, ex[k]);
                v[j] = {v[j].lo + t.lo, v[j].hi + t.hi};
            }
        }
        Range g, dg;
        Base::factorRanges(uLo, uHi, g, dg);
        const double q = b.density[i], inv = b.invRadiusSq[i];
        const Range wr = times(g, Range{q * inv, q * inv}), vr = times(dg, Range{2 * q * inv * inv, 2 * q * inv * inv});
        for (int e = 0; e < 6; ++e) {
            const int a = kPairs[e][0], cc = kPairs[e][1];
            Range proj{0, 0};
            for (int k = 0; k < 3; ++k) {
                const Range t = times(Range{mm[3 * k + a] * mm[3 * k + cc], mm[3 * k + a] * mm[3 * k + cc]}, beyond[k]);
                proj = {proj.lo + t.lo, proj.hi + t.hi};
            }
            Range outer = times(v[a], v[cc]);
            if (a == cc)
                outer.lo = std::max(outer.lo, 0.0);
            const Range t1 = times(wr, proj), t2 = times(vr, outer);
            // Widened by 2^-40 of each part: the products above round, and the bounds must hold.
            const double pad =
                0x1p-40 * (std::max(std::fabs(t1.lo), std::fabs(t1.hi)) + std::max(std::fabs(t2.lo), std::fabs(t2.hi)));
            const double termLo = t1.lo + t2.lo - pad, termHi = t1.hi + t2.hi + pad;
            eLo[e] += termLo;
            eHi[e] += termHi;
            s.magnitude[e] += std::max(std::fabs(termLo), std::fabs(termHi));
        }
    }

    static void termSums(const double p[3], const double lo[3], const double hi[3], const BallView& b,
                         const uint32_t* ids, size_t n, TermSums& out)
    {
        TermSums s;
        double eLo[6] = {}, eHi[6] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            double near2, far2;
            nearFar(lo, hi, b, i, near2, far2);
            const double inv = b.invRadiusSq[i];
            if (near2 * inv >= 1)
                continue; // the box misses the influence region: the term is 0 there
            addValue(s, p, b, i);
            addEnclosure(s, eLo, eHi, lo, hi, b, i, near2 * inv, far2 * inv);
        }
        for (int e = 0; e < 6; ++e)
            s.hessianRange[e] = {eLo[e], eHi[e]};
        out = s;
    }
};

// A kernel with the element loops: Derived's f, g and dg over each element's D^2. Field uses it
// (Kernel::withElements) when some element is a plane, ellipsoid or cube or is negative; the other fields
// keep the point and capsule loops, which test nothing for either.
template <typename Derived>
class ElementKernel final : public Kernel {
public:
    using Sums = ElementSums<Derived>;

    explicit ElementKernel(const Kernel& points) : points_(points) {}

    const char* name() const override { return points_.name(); }
    double valueAtU(double u) const override { return points_.valueAtU(u); }
    double weightedSampleAtU(const double* u, const double* q, size_t n, double* factor) const override
    {
        return points_.weightedSampleAtU(u, q, n, factor);
    }
    Range tightSum(const double lo[3], const double hi[3], const BallView& b, const uint32_t* ids,
                   size_t n) const override
    {
        return Sums::tightSum(lo, hi, b, ids, n);
    }
    void tightSumOctants(const double lo[3], const double mid[3], const double hi[3], const BallView& b,
                         const uint32_t* ids, size_t n, Range out[8], uint32_t meets[8]) const override
    {
        Sums::tightSumOctants(lo, mid, hi, b, ids, n, out, meets);
    }
    double sampleSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n,
                     double gradient[3]) const override
    {
        return Sums::sampleSum(p, b, ids, n, gradient);
    }
    double sampleSecondOrderSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n, double gradient[3],
                                double hessian[6]) const override
    {
        return Sums::sampleSecondOrderSum(p, b, ids, n, gradient, hessian);
    }
    double gradientFactorAtU(double u) const override { return points_.gradientFactorAtU(u); }
    double gradientFactorSlopeAtU(double u) const override { return points_.gradientFactorSlopeAtU(u); }
    Range naturalRangeOverU(double uLo, double uHi) const override { return points_.naturalRangeOverU(uLo, uHi); }
    void factorRangesOverU(double uLo, double uHi, Range& factor, Range& slope) const override
    {
        points_.factorRangesOverU(uLo, uHi, factor, slope);
    }
    void termSums(const double p[3], const double lo[3], const double hi[3], const BallView& b, const uint32_t* ids,
                  size_t n, TermSums& out) const override
    {
        Sums::termSums(p, lo, hi, b, ids, n, out);
    }
    double radiusAtLevel(double level) const override { return points_.radiusAtLevel(level); }
    const Kernel& withCapsules() const override { return *this; }
    const Kernel& withElements() const override { return *this; }

private:
    const Kernel& points_;
};

} // namespace mv
