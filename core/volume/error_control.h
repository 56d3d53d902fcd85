#pragma once
#include "volume/octree_volume.h"

#include <functional>
#include <string>

namespace mv {

struct ErrorControlOptions {
    double relError = 1e-4; // target estimated relative error of the volume
    int startDepth = 8;     // first depth tried: resolves most scenes in one run
    int maxDepth = 24;      // never refine past this
};

struct ControlledVolume {
    VolumeResult result;        // at the last depth run (result.volume is that depth's plain estimate)
    double volume = 0;          // the best estimate: result.volume, or its Richardson extrapolation
    bool extrapolated = false;  // volume is extrapolated from depths d, d - 1, d - 2
    double estimatedError = 0;  // absolute; see refineToRelativeError
    bool converged = false;     // estimatedError <= relError * volume
    std::string stopReason;     // why refinement stopped when it did not converge
};

// Refines until the estimated relative error is at most relError. Each run at depth d also yields the
// estimates at d - 1 and d - 2 (VolumeResult::coarser). With changes D1 = V_d - V_(d-1) and
// D0 = V_(d-1) - V_(d-2): when D0 / D1 lies in [2.5, 6] the linear leaf rule is in its h^2 regime, the
// volume is Richardson-extrapolated to V_d + D1 / 3 and its error estimated as
// max(|4 D1 - D0| / 21, |D1| / 30); otherwise the volume is V_d with error max(|D1| / 3, |D0| / 12).
// Either is capped by the guaranteed max(V - lower, upper - V). When the error is too large the next run
// goes straight to the depth the convergence order predicts. It stops, and says so, before a depth whose
// predicted cells would pass the budget. progress (may be empty) hears each run.
ControlledVolume refineToRelativeError(const Field& field, SubdivisionOptions options, const ErrorControlOptions& control,
                                       const std::function<void(const VolumeResult&, double estimate)>& progress = {});

} // namespace mv
