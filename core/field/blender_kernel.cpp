#include "field/kernels.h"
#include "field/profile_kernel.h"

#include <boost/numeric/interval.hpp>

#include <array>
#include <cmath>

namespace mv {

namespace {

using Interval = boost::numeric::interval<double>;

// f(s) = (1 - s^2)^3: Blender's metaball field (each element's stiffness times this, summed against the
// object's threshold), so a Blender scene's R is the element's radius and q its stiffness. It is C^2 at
// s = 1, where the paper's kernels are C^1.
class BlenderKernel final : public ProfileKernel<BlenderKernel> {
public:
    static double f(double u)
    {
        const double t = u < 1 ? 1 - u : 0.0;
        return t * t * t;
    }
    static constexpr std::array<double, 0> kJoins{};
    const char* name() const override { return "blender"; }
    // f'(s) / s = 2 df/du = -6 (1 - u)^2, and its slope 12 (1 - u): both monotone on [0, 1].
    static double g(double u)
    {
        const double t = u < 1 ? 1 - u : 0.0;
        return -6 * t * t;
    }
    static double dg(double u) { return u < 1 ? 12 * (1 - u) : 0.0; }
    Range naturalRangeOverU(double uLo, double uHi) const override
    {
        // The expanded polynomial 1 - 3U + 3U^2 - U^3, as plain interval arithmetic would take it.
        const Interval u(uLo, uHi);
        const Interval f = Interval(1.0) - Interval(3.0) * u + Interval(3.0) * u * u - u * u * u;
        return {f.lower(), f.upper()};
    }
    double radiusAtLevel(double level) const override { return std::sqrt(1 - std::cbrt(level)); }
};

} // namespace

const Kernel& blenderKernel()
{
    static const BlenderKernel kernel;
    return kernel;
}

} // namespace mv
