#pragma once
// The kernels' profiles as the oracle writes them (ray_volume.h), sharing nothing with core/'s; only
// ray_volume.cpp includes it.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mv::oracle::detail {

enum class Kind { Murakami, Wyvill, Nishimura, Blender };

inline Kind kindOf(const std::string& name)
{
    if (name == "murakami")
        return Kind::Murakami;
    if (name == "wyvill")
        return Kind::Wyvill;
    if (name == "nishimura")
        return Kind::Nishimura;
    if (name == "blender")
        return Kind::Blender;
    throw std::invalid_argument("oracle: unknown kernel " + name);
}

// f and df/du at u = (d / R)^2, written out here from the formulas (paper Eqs. 2-4, Blender's (1 - u)^3).
struct Profile {
    double f = 0;
    double dfdu = 0;
};

inline Profile profile(Kind kind, double u)
{
    if (u >= 1)
        return {};
    switch (kind) {
    case Kind::Murakami: {
        const double a = 1 - u;
        return {a * a, -2 * a};
    }
    case Kind::Wyvill:
        return {((-4.0 / 9 * u + 17.0 / 9) * u - 22.0 / 9) * u + 1, (-4.0 / 3 * u + 34.0 / 9) * u - 22.0 / 9};
    case Kind::Nishimura: {
        if (u <= 1.0 / 9)
            return {1 - 3 * u, -3};
        const double s = std::sqrt(u), a = 1 - s;
        return {1.5 * a * a, -1.5 * a / s};
    }
    case Kind::Blender: {
        const double a = 1 - u;
        return {a * a * a, -3 * a * a};
    }
    }
    return {};
}

// The largest |df/ds| of the kernel, sampled finely and rounded up: F changes by at most |q| K / R per unit
// of distance for each element (|q| K / (R min s) for an ellipsoid).
inline double kernelSlopeBound(Kind kind)
{
    double k = 0;
    for (int i = 1; i < 100000; ++i) {
        const double s = i / 100000.0;
        k = std::max(k, std::fabs(profile(kind, s * s).dfdu * 2 * s));
    }
    return 1.05 * k;
}

} // namespace mv::oracle::detail
