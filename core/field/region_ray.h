#pragma once
#include "scene/scene.h"

namespace mv {

// The first t >= 0 at which the ray origin + t dir is inside the element's influence region {D < R}, or
// +infinity when it never is (0 when the origin is inside). Every type alike: in the element's frame
// (elementFrame) D^2 along the ray is convex and piecewise quadratic in t, so the pieces are walked in order
// and the first one whose quadratic falls to R^2 gives the entry. The window picks what it draws with it.
double rayEntersRegion(const Vec3& origin, const Vec3& dir, const Ball& ball);

} // namespace mv
