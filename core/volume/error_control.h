#pragma once
#include "volume/octree_volume.h"

#include <functional>
#include <string>

namespace mv {

struct ErrorControlOptions {
    double relError = 1e-4; // target estimated relative error of the volume
    int startDepth = 3;     // first depth tried
    int maxDepth = 24;      // never refine past this
};

struct ControlledVolume {
    VolumeResult result;        // at the last depth run
    double estimatedError = 0;  // absolute; see refineToRelativeError
    bool converged = false;     // estimatedError <= relError * volume
    std::string stopReason;     // why refinement stopped when it did not converge
};

// Runs depth after depth until the estimated relative error is at most relError. The estimate at depth d
// is max(|V_d - V_(d-1)|, |V_(d-1) - V_(d-2)| / 4): the last change, guarded by the one before it against
// a change that is small by accident; it is capped by the guaranteed max(V - lower, upper - V). It stops,
// and says so, before a depth whose predicted cells would pass the budget. progress (may be empty) hears
// each depth.
ControlledVolume refineToRelativeError(const Field& field, SubdivisionOptions options, const ErrorControlOptions& control,
                                       const std::function<void(const VolumeResult&, double estimate)>& progress = {});

} // namespace mv
