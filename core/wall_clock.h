#pragma once
#include <chrono>

namespace mv {

using Clock = std::chrono::steady_clock;

// Seconds on the steady clock since start: the time a result or a progress line reports.
inline double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace mv
