#pragma once
#include "field/capsule_sums.h"
#include "field/element_sums.h"
#include "field/kernel.h"
#include "field/point_terms.h"

#include <algorithm>
#include <cmath>

namespace mv {

// Gives a kernel its virtual and batched members from inline static functions of u = s^2: f(u) = f(s),
// g(u) = f'(s) / s and dg(u) = d g / du (all 0 for u >= 1), so the compiler can inline and vectorize the
// loops. kJoins lists the u in (0, 1) where the formula changes; between joins (and 1) g and dg must be
// monotone, which makes their exact range over an interval a matter of its ends (kernel_test checks it
// for every kernel). A new kernel derives from ProfileKernel<NewKernel>.
template <typename Derived>
class ProfileKernel : public Kernel {
public:
    static double slope(double u) { return Derived::dg(u); }
    // Ranges of g and dg over [uLo, uHi], uLo < 1: the ends, and both sides of every join and of 1 in it.
    static void factorRanges(double uLo, double uHi, Range& factor, Range& slopeRange)
    {
        factor = {Derived::g(uLo), Derived::g(uLo)};
        slopeRange = {Derived::dg(uLo), Derived::dg(uLo)};
        const auto take = [&](double u) {
            const double g = Derived::g(u), d = Derived::dg(u);
            factor = {std::min(factor.lo, g), std::max(factor.hi, g)};
            slopeRange = {std::min(slopeRange.lo, d), std::max(slopeRange.hi, d)};
        };
        constexpr double kBelowOne = 1 - 0x1p-53;
        take(uHi < 1 ? uHi : kBelowOne);
        // A join at an end, or within rounding of it, counts as inside: the second derivative jumps there, and a
        // u rounded up onto the join must still see the side it came from.
        for (double join : Derived::kJoins)
            if (join >= uLo * (1 - 0x1p-40) && join <= uHi * (1 + 0x1p-40)) {
                take(std::nextafter(join, 0.0));
                take(join);
                take(std::nextafter(join, 1.0));
            }
        if (uHi >= 1)
            take(1.0); // outside the influence sphere both are 0
    }
    void factorRangesOverU(double uLo, double uHi, Range& factor, Range& slopeRange) const final
    {
        if (uLo >= 1) {
            factor = slopeRange = {0, 0};
            return;
        }
        factorRanges(uLo, uHi, factor, slopeRange);
    }
    // Whether [uLo, uHi] holds 1 or a join, within rounding: there the term's Hessian jumps.
    static bool kinkedOn(double uLo, double uHi)
    {
        if (uHi >= 1 - 0x1p-40)
            return true;
        for (double join : Derived::kJoins)
            if (join >= uLo * (1 - 0x1p-40) && join <= uHi * (1 + 0x1p-40))
                return true;
        return false;
    }
    void termSums(const double p[3], const double lo[3], const double hi[3], const BallView& b, const uint32_t* ids,
                  size_t n, TermSums& out) const final
    {
        // Each ball's term through PointTerms::addTerm, which the capsule loops share (capsule_sums_test
        // checks that the two agree to the bit on point balls).
        TermSums s;
        double eLo[6] = {}, eHi[6] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            const double c[3] = {b.x[i], b.y[i], b.z[i]};
            double dl[3], dh[3], near2[3], far2[3], uLo = 0, uHi = 0;
            for (int a = 0; a < 3; ++a) {
                dl[a] = lo[a] - c[a];
                dh[a] = hi[a] - c[a];
                const double near = dl[a] > 0 ? dl[a] : (dh[a] < 0 ? -dh[a] : 0.0);
                near2[a] = near * near;
                far2[a] = std::max(dl[a] * dl[a], dh[a] * dh[a]);
                uLo += near2[a];
                uHi += far2[a];
            }
            const double inv = b.invRadiusSq[i];
            uLo *= inv;
            uHi *= inv;
            if (uLo >= 1)
                continue; // the box misses the influence sphere: the term is 0 there
            if (kinkedOn(uLo, uHi))
                ++s.kinks;
            const double q = b.density[i];
            const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
            const double u = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * inv;
            PointTerms<Derived>::addTerm(s, eLo, eHi, q, inv, d, u, uLo, uHi, dl, dh, near2, far2);
        }
        for (int e = 0; e < 6; ++e)
            s.hessianRange[e] = {eLo[e], eHi[e]};
        out = s;
    }
    // The same kernel with the capsule loops (capsule_sums.h): a field with capsules uses it in place of this
    // one, so that these loops, the point balls' own, carry no test for capsules.
    const Kernel& withCapsules() const final
    {
        static const CapsuleKernel<Derived> kernel(*this);
        return kernel;
    }
    const Kernel& withElements() const final
    {
        static const ElementKernel<Derived> kernel(*this);
        return kernel;
    }
    double valueAtU(double u) const final { return Derived::f(u); }
    double gradientFactorAtU(double u) const final { return Derived::g(u); }
    double gradientFactorSlopeAtU(double u) const final { return slope(u); }
    double weightedSampleAtU(const double* u, const double* q, size_t n, double* factor) const final
    {
        double sum = 0;
        for (size_t k = 0; k < n; ++k) {
            sum += q[k] * Derived::f(u[k]);
            factor[k] = q[k] * Derived::g(u[k]);
        }
        return sum;
    }
    // A point ball's squared distances to the box [lo, hi]: farthest (far2) and nearest (near2, 0 inside).
    static void pointNearFar(const double lo[3], const double hi[3], const double c[3], double& near2, double& far2)
    {
        far2 = near2 = 0;
        for (int a = 0; a < 3; ++a) {
            // Per axis as the printed code: the farther end, and 0 inside the slab.
            const double toLo = c[a] - lo[a], toHi = hi[a] - c[a];
            const double far = toLo > toHi ? toLo : toHi;
            const double near = toLo < 0 ? -toLo : (toHi < 0 ? -toHi : 0.0);
            far2 += far * far;
            near2 += near * near;
        }
    }
    Range tightSum(const double lo[3], const double hi[3], const BallView& b, const uint32_t* ids, size_t n) const final
    {
        double lb = 0, ub = 0;
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            const double c[3] = {b.x[i], b.y[i], b.z[i]};
            double far2, near2;
            pointNearFar(lo, hi, c, near2, far2);
            const double q = b.density[i], inv = b.invRadiusSq[i];
            lb += q * Derived::f(far2 * inv);
            ub += q * Derived::f(near2 * inv);
        }
        return {lb, ub};
    }
    void tightSumOctants(const double lo[3], const double mid[3], const double hi[3], const BallView& b,
                         const uint32_t* ids, size_t n, Range out[8], uint32_t meets[8]) const final
    {
        double lb[8] = {}, ub[8] = {};
        uint32_t m[8] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            const double c[3] = {b.x[i], b.y[i], b.z[i]};
            PointTerms<Derived>::addOctants(lo, mid, hi, c, b.density[i], b.invRadiusSq[i], b.radiusSq[i], lb, ub, m);
        }
        for (int o = 0; o < 8; ++o) {
            out[o] = {lb[o], ub[o]};
            meets[o] = m[o];
        }
    }
    double sampleSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n,
                     double gradient[3]) const final
    {
        double sum = 0, gx = 0, gy = 0, gz = 0;
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            const double dx = p[0] - b.x[i], dy = p[1] - b.y[i], dz = p[2] - b.z[i];
            const double inv = b.invRadiusSq[i], q = b.density[i];
            const double u = (dx * dx + dy * dy + dz * dz) * inv;
            sum += q * Derived::f(u);
            const double w = q * Derived::g(u) * inv;
            gx += w * dx;
            gy += w * dy;
            gz += w * dz;
        }
        gradient[0] = gx;
        gradient[1] = gy;
        gradient[2] = gz;
        return sum;
    }
    double sampleSecondOrderSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n, double gradient[3],
                                double hessian[6]) const final
    {
        double sum = 0, g[3] = {}, h[6] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            const double d[3] = {p[0] - b.x[i], p[1] - b.y[i], p[2] - b.z[i]};
            const double inv = b.invRadiusSq[i], q = b.density[i];
            const double u = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * inv;
            sum += q * Derived::f(u);
            const double w = q * Derived::g(u) * inv;
            const double v = 2 * q * slope(u) * inv * inv;
            for (int a = 0; a < 3; ++a) {
                g[a] += w * d[a];
                h[a] += w + v * d[a] * d[a];
            }
            h[3] += v * d[0] * d[1];
            h[4] += v * d[0] * d[2];
            h[5] += v * d[1] * d[2];
        }
        for (int a = 0; a < 3; ++a)
            gradient[a] = g[a];
        for (int a = 0; a < 6; ++a)
            hessian[a] = h[a];
        return sum;
    }
};

} // namespace mv
