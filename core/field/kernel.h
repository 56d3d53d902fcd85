#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace mv {

// Closed interval [lo, hi].
struct Range {
    double lo = 0;
    double hi = 0;
};

// The balls as the inner loops read them: one array per quantity, indexed by ball id.
struct BallView {
    const double* x;
    const double* y;
    const double* z;
    const double* invRadiusSq; // 1 / R^2
    const double* density;     // q
    const double* radiusSq;    // R^2
};

// A metaball density function f(s), s = r / R (paper Sect. 2, Fig. 1): f(0) = 1, f(1) = 0,
// f'(0) = f'(1) = 0, decreasing on [0, 1] and 0 for s >= 1. The hot paths take u = s^2, which
// saves a square root per ball. Adding a kernel is one file with a subclass, listed in kernel_registry.cpp.
class Kernel {
public:
    virtual ~Kernel() = default;
    virtual const char* name() const = 0;

    // f at u = s^2; 0 for u >= 1.
    virtual double valueSq(double u) const = 0;
    // sum_k q[k] f(u[k]): the subdivision's inner loop, one virtual call per cell instead of one per ball.
    virtual double weightedSumSq(const double* u, const double* q, size_t n) const = 0;
    // The same sum, and factor[k] = q[k] * gradientFactorSq(u[k]) for the gradient.
    virtual double weightedSampleSq(const double* u, const double* q, size_t n, double* factor) const = 0;
    // Sect. 3.2 over the box [lo, hi] for the balls ids[0..n): sum of q f at each ball's farthest point (lb)
    // and nearest point (ub). One virtual call per cell, with f inlined in the loop over balls.
    virtual Range tightSum(const double lo[3], const double hi[3], const BallView& balls, const uint32_t* ids,
                           size_t n) const = 0;
    // tightSum for the eight octants of the box [lo, hi] split at mid, in one pass over the balls: octant o
    // (x half o & 1, y half (o >> 1) & 1, z half o >> 2) gets out[o] and meets[o], the number of balls whose
    // influence sphere meets it; the others are skipped, exactly as culling would drop them.
    virtual void tightSumOctants(const double lo[3], const double mid[3], const double hi[3], const BallView& balls,
                                 const uint32_t* ids, size_t n, Range out[8], uint32_t meets[8]) const = 0;
    // sum q f and its gradient at p over the balls ids[0..n).
    virtual double sampleSum(const double p[3], const BallView& balls, const uint32_t* ids, size_t n,
                             double gradient[3]) const = 0;
    // sampleSum with the Hessian too, as xx, yy, zz, xy, xz, yz: the quadratic leaf rule's model of F.
    virtual double sampleSecondOrderSum(const double p[3], const BallView& balls, const uint32_t* ids, size_t n,
                                        double gradient[3], double hessian[6]) const = 0;
    // f'(s) / s at u = s^2 (finite at 0 for a C1 kernel with f'(0) = 0); 0 for u >= 1.
    // The gradient of q f(|p - c| / R) is q * gradientFactorSq(u) * (p - c) / R^2.
    virtual double gradientFactorSq(double u) const = 0;
    // d/du of gradientFactorSq. With d = p - c, the Hessian of q f(|d| / R) is
    // q / R^2 * (gradientFactorSq(u) I + 2 / R^2 * gradientFactorSlopeSq(u) d d^T).
    virtual double gradientFactorSlopeSq(double u) const = 0;
    // The natural interval extension of the formula (Sect. 3.1) over u in [uLo, uHi]: valid, often loose.
    virtual Range naturalRangeSq(double uLo, double uHi) const = 0;

    double value(double s) const { return s >= 1 ? 0.0 : valueSq(s * s); }
    double derivative(double s) const { return s >= 1 ? 0.0 : gradientFactorSq(s * s) * s; }
    // Exact range of f over s in [sMin, sMax], from monotonicity (Sect. 3.2): two evaluations.
    Range range(double sMin, double sMax) const { return {value(sMax), value(sMin)}; }
    // s0 in [0, 1] with f(s0) = level, for 0 < level < 1; the radius of one ball alone is s0 R
    // at level = T0 / q. The default bisects; kernels with a closed form override it.
    virtual double radiusAtLevel(double level) const;
};

// Gives a kernel its virtual and batched members from two inline static functions, f(u) = f(s) and
// g(u) = f'(s) / s at u = s^2 (both 0 for u >= 1), so the compiler can inline and vectorize the loops.
// A third, dg(u) = d g / du, is optional: without it the slope is a central difference of g.
// A new kernel derives from KernelWith<NewKernel>.
template <typename Derived>
class KernelWith : public Kernel {
public:
    static double slope(double u)
    {
        if constexpr (requires { Derived::dg(u); }) {
            return Derived::dg(u);
        } else {
            constexpr double kStep = 1e-5;
            if (u >= 1)
                return 0;
            const double lo = u > kStep ? u - kStep : 0.0;
            return (Derived::g(u + kStep) - Derived::g(lo)) / (u + kStep - lo);
        }
    }
    double valueSq(double u) const final { return Derived::f(u); }
    double gradientFactorSq(double u) const final { return Derived::g(u); }
    double gradientFactorSlopeSq(double u) const final { return slope(u); }
    double weightedSumSq(const double* u, const double* q, size_t n) const final
    {
        double sum = 0;
        for (size_t k = 0; k < n; ++k)
            sum += q[k] * Derived::f(u[k]);
        return sum;
    }
    double weightedSampleSq(const double* u, const double* q, size_t n, double* factor) const final
    {
        double sum = 0;
        for (size_t k = 0; k < n; ++k) {
            sum += q[k] * Derived::f(u[k]);
            factor[k] = q[k] * Derived::g(u[k]);
        }
        return sum;
    }
    Range tightSum(const double lo[3], const double hi[3], const BallView& b, const uint32_t* ids,
                   size_t n) const final
    {
        double lb = 0, ub = 0;
        for (size_t k = 0; k < n; ++k) {
            const uint32_t i = ids[k];
            const double c[3] = {b.x[i], b.y[i], b.z[i]};
            double far2 = 0, near2 = 0;
            for (int a = 0; a < 3; ++a) {
                // Per axis as the printed code: the farther end, and 0 inside the slab.
                const double toLo = c[a] - lo[a], toHi = hi[a] - c[a];
                const double far = toLo > toHi ? toLo : toHi;
                const double near = toLo < 0 ? -toLo : (toHi < 0 ? -toHi : 0.0);
                far2 += far * far;
                near2 += near * near;
            }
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
            double near[3][2], far[3][2];
            for (int a = 0; a < 3; ++a) {
                // The same arithmetic as tightSum on each half, so the sums agree to the bit.
                const double bounds[3] = {lo[a], mid[a], hi[a]};
                for (int h = 0; h < 2; ++h) {
                    const double toLo = c[a] - bounds[h], toHi = bounds[h + 1] - c[a];
                    const double f = toLo > toHi ? toLo : toHi;
                    const double d = toLo < 0 ? -toLo : (toHi < 0 ? -toHi : 0.0);
                    far[a][h] = f * f;
                    near[a][h] = d * d;
                }
            }
            const double q = b.density[i], inv = b.invRadiusSq[i], r2 = b.radiusSq[i];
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
    double sampleSecondOrderSum(const double p[3], const BallView& b, const uint32_t* ids, size_t n,
                                double gradient[3], double hessian[6]) const final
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

// The kernel with this name, or nullptr.
const Kernel* findKernel(const std::string& name);
// The kernel with this name; throws InputError when there is none.
const Kernel& kernelByName(const std::string& name);
// "murakami, wyvill, nishimura": for messages and --help.
std::string kernelNames();

} // namespace mv
