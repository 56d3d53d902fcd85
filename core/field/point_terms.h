#pragma once
#include "field/kernel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mv {

template <typename Derived>
class ProfileKernel;

// One point ball's share of the sums the subdivision asks for, in one place for the point kernel's loops
// (ProfileKernel) and the capsule loops (CapsuleSums), which then agree to the bit on point balls. Forced
// inline: these are the bodies of the hottest loops, and a call would keep the compiler from keeping the
// sums in registers across balls.
template <typename Derived>
struct PointTerms {
    // One ball's value, gradient and Hessian at p, with d = p - (its centre, or its skeleton's nearest point)
    // and u = |d|^2 / R^2, added to s. The Hessian of q f(|d| / R) is q / R^2 (g I + 2 / R^2 dg d d^T).
    [[gnu::always_inline]] static inline void addValue(TermSums& s, double q, double inv, const double d[3], double u)
    {
        s.value += q * Derived::f(u);
        const double w = q * Derived::g(u) * inv, v = 2 * q * Derived::dg(u) * inv * inv;
        for (int a = 0; a < 3; ++a) {
            s.gradient[a] += w * d[a];
            s.hessian[a] += w + v * d[a] * d[a];
        }
        s.hessian[3] += v * d[0] * d[1];
        s.hessian[4] += v * d[0] * d[2];
        s.hessian[5] += v * d[1] * d[2];
    }

    // addValue, and the enclosure of the ball's Hessian over a box where d_a lies in [dl[a], dh[a]]
    // (d_a^2 in [near2, far2]) and u in [uLo, uHi]: the same form with g and dg over their ranges. A capsule's
    // term beside its segment also has -g a a^T / |a|^2, which the caller adds. Returns g's range.
    [[gnu::always_inline]] static inline Range addTerm(TermSums& s, double eLo[6], double eHi[6], double q, double inv,
                                                       const double d[3], double u, double uLo, double uHi,
                                                       const double dl[3], const double dh[3], const double near2[3],
                                                       const double far2[3])
    {
        addValue(s, q, inv, d, u);
        Range g, dg;
        ProfileKernel<Derived>::factorRanges(uLo, uHi, g, dg);
        const double wr = q * inv, vr = 2 * q * inv * inv;
        const auto add = [&](int e, double termLo, double termHi) {
            eLo[e] += termLo;
            eHi[e] += termHi;
            s.magnitude[e] += std::max(std::fabs(termLo), std::fabs(termHi));
        };
        // vr dg times [p_lo, p_hi]: the hull of the four products.
        const auto scaled = [&](double pLo, double pHi, double& rLo, double& rHi) {
            const double p1 = dg.lo * pLo, p2 = dg.lo * pHi, p3 = dg.hi * pLo, p4 = dg.hi * pHi;
            rLo = vr * std::min(std::min(p1, p2), std::min(p3, p4));
            rHi = vr * std::max(std::max(p1, p2), std::max(p3, p4));
        };
        for (int a = 0; a < 3; ++a) {
            double sLo, sHi;
            scaled(near2[a], far2[a], sLo, sHi);
            add(a, wr * g.lo + sLo, wr * g.hi + sHi);
        }
        const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
        for (int e = 0; e < 3; ++e) {
            const int a = pairs[e][0], b = pairs[e][1];
            const double q1 = dl[a] * dl[b], q2 = dl[a] * dh[b], q3 = dh[a] * dl[b], q4 = dh[a] * dh[b];
            double sLo, sHi;
            scaled(std::min(std::min(q1, q2), std::min(q3, q4)), std::max(std::max(q1, q2), std::max(q3, q4)), sLo,
                   sHi);
            add(3 + e, sLo, sHi);
        }
        return g;
    }

    // A point ball's tight range on each of the eight octants of [lo, hi] split at mid, added to lb and ub, with
    // m counting the balls that meet each octant. Per half-axis the same arithmetic as pointNearFar, so an
    // octant's sums agree to the bit with tightSum's on that octant.
    [[gnu::always_inline]] static inline void addOctants(const double lo[3], const double mid[3], const double hi[3],
                                                         const double c[3], double q, double inv, double r2,
                                                         double lb[8], double ub[8], uint32_t m[8])
    {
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
        for (int o = 0; o < 8; ++o) {
            const int hx = o & 1, hy = (o >> 1) & 1, hz = o >> 2;
            const double nearSq = near[0][hx] + near[1][hy] + near[2][hz];
            if (!(nearSq < r2))
                continue;
            const double farSq = far[0][hx] + far[1][hy] + far[2][hz];
            lb[o] += q * Derived::f(farSq * inv);
            ub[o] += q * Derived::f(nearSq * inv);
            ++m[o];
        }
    }
};

} // namespace mv
