#pragma once
#include "scene/scene.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace mv {

// Condition I for one pair (paper Sect. 4.1): the skeletons (centres, or capsules' segments) are closer
// than R_i + R_j, so the influence regions overlap. For Blender's other types the spheres about the centres
// that hold the regions overlap (a pair may then count as overlapping when only the spheres do, which only
// merges sets); a negative element overlaps nothing, since it joins no liquid.
bool influenceOverlaps(const Ball& a, const Ball& b);

// Calls fn(i, j), i < j, once for every pair of balls whose influence regions overlap, in no particular
// order; stops as soon as fn returns false, and then returns false. O(N * neighbours) for any spread of
// radii: the balls up to twice the median reach (R plus a capsule's half-axis) sit on a grid of their
// centres, the larger ones look them up there and are searched among themselves the same way.
bool forEachOverlap(const std::vector<Ball>& balls, const std::function<bool(uint32_t, uint32_t)>& fn);

} // namespace mv
