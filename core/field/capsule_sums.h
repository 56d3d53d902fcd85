#pragma once
#include "field/kernel.h"
#include "field/point_terms.h"
#include "field/segment_distance.h"

#include <algorithm>
#include <cmath>

namespace mv {

template <typename Derived>
class ProfileKernel;

// The loops for a field with capsules (BallView::ax non-null), which CapsuleKernel runs: a ball's term is
// q f(D / R), D the distance to its segment c + t a, t in [-1, 1]. A point ball in such a field
// (1 / |a|^2 = 0) gets t = 0 and the point ball's own arithmetic, so its term is the same to the bit.
template <typename Derived>
struct CapsuleSums {
    using Base = ProfileKernel<Derived>;

    static void skeleton(const BallView& b, uint32_t i, double c[3], double a[3])
    {
        c[0] = b.x[i];
        c[1] = b.y[i];
        c[2] = b.z[i];
        a[0] = b.ax[i];
        a[1] = b.ay[i];
        a[2] = b.az[i];
    }

    // Ball i's squared distances to the box: a lower bound on the nearest and an upper one on the farthest.
    static void nearFar(const double lo[3], const double hi[3], const BallView& b, uint32_t i, double& near2,
                        double& far2)
    {
        double c[3], a[3];
        skeleton(b, i, c, a);
        if (b.invAxisSq[i] == 0) {
            Base::pointNearFar(lo, hi, c, near2, far2);
            return;
        }
        near2 = boxSegmentMinSq(lo, hi, c, a);
        far2 = boxSegmentMaxSq(lo, hi, c, a, b.invAxisSq[i]);
    }

    static Range tightSum(const double lo[3], const double hi[3], const BallView& b, const uint32_t* ids, size_t n)
    {
        double lb = 0, ub = 0;
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            double near2, far2;
            nearFar(lo, hi, b, i, near2, far2);
            const double q = b.density[i], inv = b.invRadiusSq[i];
            lb += q * Derived::f(far2 * inv);
            ub += q * Derived::f(near2 * inv);
        }
        return {lb, ub};
    }

    static void tightSumOctants(const double lo[3], const double mid[3], const double hi[3], const BallView& b,
                                const uint32_t* ids, size_t n, Range out[8], uint32_t meets[8])
    {
        double lb[8] = {}, ub[8] = {};
        uint32_t m[8] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            double c[3], a[3];
            skeleton(b, i, c, a);
            const double q = b.density[i], inv = b.invRadiusSq[i], r2 = b.radiusSq[i];
            if (b.invAxisSq[i] == 0) {
                PointTerms<Derived>::addOctants(lo, mid, hi, c, q, inv, r2, lb, ub, m);
                continue;
            }
            // The parent's balls were culled by a sphere about the centre: most long capsules miss it.
            if (!(boxSegmentMinSq(lo, hi, c, a) < r2))
                continue;
            for (int o = 0; o < 8; ++o) {
                const double oLo[3] = {o & 1 ? mid[0] : lo[0], o & 2 ? mid[1] : lo[1], o & 4 ? mid[2] : lo[2]};
                const double oHi[3] = {o & 1 ? hi[0] : mid[0], o & 2 ? hi[1] : mid[1], o & 4 ? hi[2] : mid[2]};
                const double nearSq = boxSegmentMinSq(oLo, oHi, c, a);
                if (!(nearSq < r2))
                    continue;
                lb[o] += q * Derived::f(boxSegmentMaxSq(oLo, oHi, c, a, b.invAxisSq[i]) * inv);
                ub[o] += q * Derived::f(nearSq * inv);
                ++m[o];
            }
        }
        for (int o = 0; o < 8; ++o) {
            out[o] = {lb[o], ub[o]};
            meets[o] = m[o];
        }
    }

    // Ball i's offset e from its skeleton's nearest point to p, u = |e|^2 / R^2, and whether p is beside the
    // segment (where the Hessian has the cylinder's form).
    static double offset(const double p[3], const BallView& b, uint32_t i, double e[3], bool& beside)
    {
        double c[3], a[3];
        skeleton(b, i, c, a);
        const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
        double raw;
        const double t = segmentParameter(d, a, b.invAxisSq[i], raw);
        for (int k = 0; k < 3; ++k)
            e[k] = d[k] - t * a[k];
        beside = b.invAxisSq[i] > 0 && raw > -1 && raw < 1;
        return (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) * b.invRadiusSq[i];
    }

    static double sampleSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n, double gradient[3])
    {
        double sum = 0, g[3] = {};
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            double e[3];
            bool beside;
            const double u = offset(p, b, i, e, beside), q = b.density[i];
            sum += q * Derived::f(u);
            // grad D^2 = 2 e on both sides of an end plane: D^2 is C^1.
            const double w = q * Derived::g(u) * b.invRadiusSq[i];
            for (int a = 0; a < 3; ++a)
                g[a] += w * e[a];
        }
        for (int a = 0; a < 3; ++a)
            gradient[a] = g[a];
        return sum;
    }

    // Beside the segment, D^2 = |P (p - c)|^2 with P = I - a a^T / |a|^2, so the term's Hessian has g P in
    // place of g I: the sphere's form plus -g a a^T / |a|^2, scaled by q / R^2. Adds that part at p.
    static void addProjection(double h[6], double w, const BallView& b, uint32_t i)
    {
        const double a[3] = {b.ax[i], b.ay[i], b.az[i]}, s = w * b.invAxisSq[i];
        h[0] -= s * a[0] * a[0];
        h[1] -= s * a[1] * a[1];
        h[2] -= s * a[2] * a[2];
        h[3] -= s * a[0] * a[1];
        h[4] -= s * a[0] * a[2];
        h[5] -= s * a[1] * a[2];
    }

    static double sampleSecondOrderSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n,
                                       double gradient[3], double hessian[6])
    {
        TermSums s;
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            double e[3];
            bool beside;
            const double u = offset(p, b, i, e, beside), q = b.density[i], inv = b.invRadiusSq[i];
            PointTerms<Derived>::addValue(s, q, inv, e, u);
            if (beside)
                addProjection(s.hessian, q * Derived::g(u) * inv, b, i);
        }
        for (int a = 0; a < 3; ++a)
            gradient[a] = s.gradient[a];
        for (int a = 0; a < 6; ++a)
            hessian[a] = s.hessian[a];
        return s.value;
    }

    // Where the box lies along the segment: beside it throughout (cylinder form), beyond one end throughout
    // (sphere form), or across an end plane, where D^2's second derivative jumps and the enclosure takes both.
    enum class Side { Beside, Beyond, Across };

    // A capsule's offset ranges over the box: e = (p - c) - t a with t in the clamped parameter range, cut
    // to |e_k| <= sqrt(far2); and which side of the end planes the box is on.
    static Side offsetRanges(const double lo[3], const double hi[3], const BallView& b, uint32_t i, double far2,
                             double dl[3], double dh[3])
    {
        double c[3], a[3], tLo, tHi;
        skeleton(b, i, c, a);
        parameterRange(lo, hi, c, a, b.invAxisSq[i], tLo, tHi);
        const Side side = tLo > -1 && tHi < 1 ? Side::Beside : (tHi <= -1 || tLo >= 1 ? Side::Beyond : Side::Across);
        const double sLo = std::clamp(tLo, -1.0, 1.0), sHi = std::clamp(tHi, -1.0, 1.0);
        const double reach = std::sqrt(far2);
        for (int k = 0; k < 3; ++k) {
            const double m1 = sLo * a[k], m2 = sHi * a[k];
            dl[k] = std::max(-reach, (lo[k] - c[k]) - std::max(m1, m2));
            dh[k] = std::min(reach, (hi[k] - c[k]) - std::min(m1, m2));
        }
        return side;
    }

    // The enclosure of -g a a^T / |a|^2 q / R^2 over the box: g in its range times the entry, or times the
    // hull of the entry and 0 across an end plane.
    static void addProjectionEnclosure(TermSums& s, double eLo[6], double eHi[6], double wr, const Range& g,
                                       const BallView& b, uint32_t i, Side side)
    {
        const double a[3] = {b.ax[i], b.ay[i], b.az[i]}, ia = b.invAxisSq[i];
        const double entry[6] = {-a[0] * a[0] * ia, -a[1] * a[1] * ia, -a[2] * a[2] * ia,
                                 -a[0] * a[1] * ia, -a[0] * a[2] * ia, -a[1] * a[2] * ia};
        for (int e = 0; e < 6; ++e) {
            const double mLo = side == Side::Across ? std::min(0.0, entry[e]) : entry[e];
            const double mHi = side == Side::Across ? std::max(0.0, entry[e]) : entry[e];
            const double p1 = g.lo * mLo, p2 = g.lo * mHi, p3 = g.hi * mLo, p4 = g.hi * mHi;
            const double termLo = wr * std::min(std::min(p1, p2), std::min(p3, p4));
            const double termHi = wr * std::max(std::max(p1, p2), std::max(p3, p4));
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
            const double inv = b.invRadiusSq[i], q = b.density[i];
            double near2, far2;
            nearFar(lo, hi, b, i, near2, far2);
            const double uLo = near2 * inv, uHi = far2 * inv;
            if (uLo >= 1)
                continue; // the box misses the influence region: the term is 0 there
            double dl[3], dh[3];
            Side side = Side::Beyond;
            if (b.invAxisSq[i] > 0) {
                side = offsetRanges(lo, hi, b, i, far2, dl, dh);
            } else {
                const double c[3] = {b.x[i], b.y[i], b.z[i]};
                for (int a = 0; a < 3; ++a) {
                    dl[a] = lo[a] - c[a];
                    dh[a] = hi[a] - c[a];
                }
            }
            // f'' jumps on the box (u = 1 or a join), or D^2's second derivative at an end plane: either way the
            // certified bounds re-enclose this term on sub-boxes (TermSums::kinks).
            if (Base::kinkedOn(uLo, uHi) || side == Side::Across)
                ++s.kinks;
            double e[3];
            bool beside;
            const double u = offset(p, b, i, e, beside);
            double near2a[3], far2a[3];
            for (int a = 0; a < 3; ++a) {
                const double nearA = dl[a] > 0 ? dl[a] : (dh[a] < 0 ? -dh[a] : 0.0);
                near2a[a] = nearA * nearA;
                far2a[a] = std::max(dl[a] * dl[a], dh[a] * dh[a]);
            }
            const Range g = PointTerms<Derived>::addTerm(s, eLo, eHi, q, inv, e, u, uLo, uHi, dl, dh, near2a, far2a);
            if (beside)
                addProjection(s.hessian, q * Derived::g(u) * inv, b, i);
            if (side != Side::Beyond)
                addProjectionEnclosure(s, eLo, eHi, q * inv, g, b, i, side);
        }
        for (int e = 0; e < 6; ++e)
            s.hessianRange[e] = {eLo[e], eHi[e]};
        out = s;
    }
};

// A kernel with the capsule loops: Derived's f, g and dg over the distance to each ball's segment. Field
// uses it (Kernel::withCapsules) when some ball has an axis; point-only fields keep ProfileKernel's own loops,
// which test nothing for capsules. Everything that is a function of u alone is the point kernel's.
template <typename Derived>
class CapsuleKernel final : public Kernel {
public:
    using Sums = CapsuleSums<Derived>;

    explicit CapsuleKernel(const Kernel& points) : points_(points) {}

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
    const Kernel& withElements() const override { return points_.withElements(); }

private:
    const Kernel& points_;
};

} // namespace mv
