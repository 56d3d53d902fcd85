#pragma once

namespace mv {

// The total volume's drift from frame 0's, relative to frame 0's: metavol animate's drift_last and drift_max and
// the Python module's Run give it alike. 0 while frame 0 holds no liquid.
inline double relativeDrift(double first, double now)
{
    return first > 0 ? (now - first) / first : 0.0;
}

} // namespace mv
