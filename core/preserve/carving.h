#pragma once
#include "scene/scene.h"

#include <vector>

namespace mv {

// A negative element joins no liquid (it is no vertex of the metaball graph's edges), but it carves every set
// whose influence region it meets, so a set's volume is that of {F > 0} for the set's elements and these
// carvers together. The test is the spheres about the centres that hold the regions: a carver that only
// seems to meet adds nothing where it does not.
inline std::vector<Ball> carversOf(const std::vector<Ball>& set, const std::vector<Ball>& frameBalls)
{
    std::vector<Ball> carvers;
    for (const Ball& n : frameBalls) {
        if (!n.isNegative())
            continue;
        for (const Ball& b : set) {
            const double reach = n.reach() + b.reach();
            if (!b.isNegative() && (n.center - b.center).squaredNorm() < reach * reach) {
                carvers.push_back(n);
                break;
            }
        }
    }
    return carvers;
}

// The set's elements followed by its carvers: what a measurement of the set takes.
inline std::vector<Ball> withCarvers(std::vector<Ball> set, const std::vector<Ball>& carvers)
{
    set.insert(set.end(), carvers.begin(), carvers.end());
    return set;
}

} // namespace mv
