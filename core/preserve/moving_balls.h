#pragma once
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mv {

// The moving balls of Sect. 4.2: those whose centre differs from the previous frame's (1), aligned with now.
// A ball that the previous frame does not have is not moving.
inline std::vector<char> movingBalls(const std::vector<Ball>& previous, const std::vector<Ball>& now)
{
    std::vector<char> moving(now.size(), 0);
    for (size_t i = 0; i < now.size() && i < previous.size(); ++i)
        moving[i] = now[i].center != previous[i].center || now[i].axis != previous[i].axis ||
                            now[i].rotation.coeffs() != previous[i].rotation.coeffs()
                        ? 1
                        : 0;
    return moving;
}

// Whether the balls ids of now are those of previous moved by one translation, to the rounding of their
// tracks (a millionth of a millionth of the coordinates), with R, q, axes, sizes and
// rotations unchanged. The set's field is
// then the previous field moved, and so is {F > 0}, whose volume a rigid motion keeps.
inline bool movedRigidly(const std::vector<uint32_t>& ids, const std::vector<Ball>& previous,
                         const std::vector<Ball>& now)
{
    constexpr double kRounding = 1e-12;
    if (ids.empty())
        return true;
    const Vec3 shift = now[ids.front()].center - previous[ids.front()].center;
    for (uint32_t i : ids) {
        const Ball& a = previous[i];
        const Ball& b = now[i];
        if (a.radius != b.radius || a.density != b.density || a.axis != b.axis || a.shape != b.shape ||
            a.size != b.size || (a.shape != Shape::Ball && a.rotation.coeffs() != b.rotation.coeffs()))
            return false;
        const double scale = std::max({1.0, a.center.cwiseAbs().maxCoeff(), b.center.cwiseAbs().maxCoeff()});
        if (!((b.center - a.center - shift).cwiseAbs().maxCoeff() <= kRounding * scale))
            return false;
    }
    return true;
}

} // namespace mv
