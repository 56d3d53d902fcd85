#pragma once
#include "scene/scene.h"

#include <algorithm>

namespace mv {

// Axis-aligned box [lo, hi] (scene units).
struct Box {
    Vec3 lo = Vec3::Zero();
    Vec3 hi = Vec3::Zero();

    Vec3 center() const { return 0.5 * (lo + hi); }
    Vec3 size() const { return hi - lo; }
    double volume() const { return std::max(0.0, (hi - lo).prod()); }
    bool empty() const { return !(lo.array() <= hi.array()).all(); }
};

// Smallest squared distance from p to the box; 0 inside.
inline double squaredDistance(const Box& box, const Vec3& p)
{
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
        const double d = p[a] < box.lo[a] ? box.lo[a] - p[a] : (p[a] > box.hi[a] ? p[a] - box.hi[a] : 0.0);
        d2 += d * d;
    }
    return d2;
}

// Bounding box of the influence spheres; an empty box for no balls.
Box influenceBounds(const std::vector<Ball>& balls);

} // namespace mv
