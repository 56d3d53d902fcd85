#include "field/kernels.h"

#include <cmath>

namespace mv {

namespace {

// f(s) = (1 - s^2)^2: the kernel of all the paper's examples (Eq. 2).
class MurakamiKernel final : public KernelWith<MurakamiKernel> {
public:
    static double f(double u)
    {
        const double t = u < 1 ? 1 - u : 0.0;
        return t * t;
    }
    const char* name() const override { return "murakami"; }
    static double g(double u) { return u < 1 ? -4 * (1 - u) : 0.0; }
    Range naturalRangeSq(double uLo, double uHi) const override
    {
        // (1 - U) * (1 - U) by the rules of Eqs. (6)-(8), not as a square.
        const double a = 1 - uHi, b = 1 - uLo;
        const double p[4] = {a * a, a * b, b * a, b * b};
        return {std::fmin(std::fmin(p[0], p[1]), std::fmin(p[2], p[3])),
                std::fmax(std::fmax(p[0], p[1]), std::fmax(p[2], p[3]))};
    }
    double radiusAtLevel(double level) const override { return std::sqrt(1 - std::sqrt(level)); }
};

} // namespace

const Kernel& murakamiKernel()
{
    static const MurakamiKernel kernel;
    return kernel;
}

} // namespace mv
