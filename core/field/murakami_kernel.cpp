#include "field/kernels.h"

#include <cmath>

namespace mv {

namespace {

// f(s) = (1 - s^2)^2: the kernel of all the paper's examples (Eq. 2).
class MurakamiKernel final : public Kernel {
public:
    const char* name() const override { return "murakami"; }
    double valueSq(double u) const override
    {
        if (u >= 1)
            return 0;
        const double t = 1 - u;
        return t * t;
    }
    double gradientFactorSq(double u) const override { return u >= 1 ? 0.0 : -4 * (1 - u); }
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
