#include "field/kernels.h"
#include "field/profile_kernel.h"

#include <boost/numeric/interval.hpp>

#include <array>

#include <cmath>

namespace mv {

namespace {

using Interval = boost::numeric::interval<double>;

// f(s) = 1 - 3 s^2 on [0, 1/3] and 3/2 (1 - s)^2 on [1/3, 1] (Eq. 4 as corrected in docs/method.md:
// the printed 3/2 (1 - s^2) is discontinuous at s = 1/3).
class NishimuraKernel final : public ProfileKernel<NishimuraKernel> {
public:
    static double f(double u)
    {
        if (u >= 1)
            return 0;
        if (u <= 1.0 / 9.0)
            return 1 - 3 * u;
        const double t = 1 - std::sqrt(u);
        return 1.5 * t * t;
    }
    static constexpr std::array<double, 1> kJoins = {1.0 / 9.0};
    const char* name() const override { return "nishimura"; }
    static double g(double u)
    {
        if (u >= 1)
            return 0;
        if (u <= 1.0 / 9.0)
            return -6;
        const double s = std::sqrt(u);
        return -3 * (1 - s) / s;
    }
    static double dg(double u)
    {
        // g = 3 - 3 u^(-1/2) on the outer piece; constant on the inner one.
        if (u >= 1 || u <= 1.0 / 9.0)
            return 0;
        return 1.5 / (u * std::sqrt(u));
    }
    Range naturalRangeOverU(double uLo, double uHi) const override
    {
        // Each piece by interval arithmetic on the part of [uLo, uHi] where it applies, then the hull.
        constexpr double kJoin = 1.0 / 9.0;
        bool any = false;
        Interval hull(0.0);
        if (uLo <= kJoin) {
            const Interval u(uLo, std::fmin(uHi, kJoin));
            hull = Interval(1.0) - Interval(3.0) * u;
            any = true;
        }
        if (uHi > kJoin) {
            const Interval s = boost::numeric::sqrt(Interval(std::fmax(uLo, kJoin), uHi));
            const Interval piece = Interval(1.5) * (Interval(1.0) - Interval(2.0) * s + s * s);
            hull = any ? boost::numeric::hull(hull, piece) : piece;
        }
        return {hull.lower(), hull.upper()};
    }
    double radiusAtLevel(double level) const override
    {
        if (level >= 2.0 / 3.0)
            return std::sqrt((1 - level) / 3);
        return 1 - std::sqrt(2 * level / 3);
    }
};

} // namespace

const Kernel& nishimuraKernel()
{
    static const NishimuraKernel kernel;
    return kernel;
}

} // namespace mv
