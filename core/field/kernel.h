#pragma once
#include <cstddef>
#include <string>

namespace mv {

// Closed interval [lo, hi].
struct Range {
    double lo = 0;
    double hi = 0;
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
    // f'(s) / s at u = s^2 (finite at 0 for a C1 kernel with f'(0) = 0); 0 for u >= 1.
    // The gradient of q f(|p - c| / R) is q * gradientFactorSq(u) * (p - c) / R^2.
    virtual double gradientFactorSq(double u) const = 0;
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
// A new kernel derives from KernelWith<NewKernel>.
template <typename Derived>
class KernelWith : public Kernel {
public:
    double valueSq(double u) const final { return Derived::f(u); }
    double gradientFactorSq(double u) const final { return Derived::g(u); }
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
};

// The kernel with this name, or nullptr.
const Kernel* findKernel(const std::string& name);
// The kernel with this name; throws InputError when there is none.
const Kernel& kernelByName(const std::string& name);
// "murakami, wyvill, nishimura": for messages and --help.
std::string kernelNames();

} // namespace mv
