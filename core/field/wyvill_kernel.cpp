#include "field/kernels.h"
#include "field/profile_kernel.h"

#include <boost/numeric/interval.hpp>

#include <array>

namespace mv {

namespace {

using Interval = boost::numeric::interval<double>;

// f(s) = -4/9 s^6 + 17/9 s^4 - 22/9 s^2 + 1 (Eq. 3).
class WyvillKernel final : public ProfileKernel<WyvillKernel> {
public:
    static double f(double u)
    {
        const double p = ((-4.0 / 9.0 * u + 17.0 / 9.0) * u - 22.0 / 9.0) * u + 1.0;
        return u < 1 ? p : 0.0;
    }
    static constexpr std::array<double, 0> kJoins{};
    const char* name() const override { return "wyvill"; }
    static double g(double u)
    {
        // d/ds of the polynomial divided by s: -24/9 s^4 + 68/9 s^2 - 44/9.
        const double p = (-24.0 / 9.0 * u + 68.0 / 9.0) * u - 44.0 / 9.0;
        return u < 1 ? p : 0.0;
    }
    static double dg(double u) { return u < 1 ? -48.0 / 9.0 * u + 68.0 / 9.0 : 0.0; }
    Range naturalRangeOverU(double uLo, double uHi) const override
    {
        const Interval u(uLo, uHi);
        const Interval f =
            Interval(-4.0 / 9.0) * u * u * u + Interval(17.0 / 9.0) * u * u - Interval(22.0 / 9.0) * u + Interval(1.0);
        return {f.lower(), f.upper()};
    }
};

} // namespace

const Kernel& wyvillKernel()
{
    static const WyvillKernel kernel;
    return kernel;
}

} // namespace mv
