#include "field/kernels.h"
#include "field/profile_kernel.h"

#include <boost/numeric/interval.hpp>

#include <array>

#include <cmath>

namespace mv {

namespace {

using Interval = boost::numeric::interval<double>;

// f(s) = (1 - s^2)^2: the kernel of all the paper's examples (Eq. 2).
class MurakamiKernel final : public ProfileKernel<MurakamiKernel> {
public:
    static double f(double u)
    {
        const double t = u < 1 ? 1 - u : 0.0;
        return t * t;
    }
    static constexpr std::array<double, 0> kJoins{};
    const char* name() const override { return "murakami"; }
    static double g(double u) { return u < 1 ? -4 * (1 - u) : 0.0; }
    static double dg(double u) { return u < 1 ? 4.0 : 0.0; }
    Range naturalRangeOverU(double uLo, double uHi) const override
    {
        // The polynomial 1 - 2U + U * U by the rules of Eqs. (6)-(8), as plain interval arithmetic would.
        const Interval u(uLo, uHi);
        const Interval f = Interval(1.0) - Interval(2.0) * u + u * u;
        return {f.lower(), f.upper()};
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
