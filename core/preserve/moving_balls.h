#pragma once
#include "scene/scene.h"

#include <vector>

namespace mv {

// The moving balls of Sect. 4.2: those whose centre differs from the previous frame's (1), aligned with now.
// A ball that the previous frame does not have is not moving.
inline std::vector<char> movingBalls(const std::vector<Ball>& previous, const std::vector<Ball>& now)
{
    std::vector<char> moving(now.size(), 0);
    for (size_t i = 0; i < now.size() && i < previous.size(); ++i)
        moving[i] = now[i].center != previous[i].center ? 1 : 0;
    return moving;
}

} // namespace mv
