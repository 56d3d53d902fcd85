#pragma once
#include "volume/octree_volume.h"

#include <functional>
#include <string>

namespace mv {

struct ErrorControlOptions {
    double relError = 1e-4; // target estimated relative error of the volume
    int startDepth = 7;     // first depth tried: resolves most scenes at 1e-4 in one run
    int maxDepth = 24;      // never refine past this
};

struct ControlledVolume {
    VolumeResult result;        // at the last depth run (result.volume is that depth's plain estimate), but its
                                // seconds, evaluations and ballTerms are the totals over every depth run
    double volume = 0;          // the best estimate: result.volume, or its Richardson extrapolation
    bool extrapolated = false;  // volume is extrapolated from depths d, d - 1, d - 2
    double estimatedError = 0;  // absolute; see refineToRelativeError
    bool converged = false;     // estimatedError <= relError * volume
    std::string stopReason;     // why refinement stopped when it did not converge
};

// Refines until the estimated relative error is at most relError. Each run at depth d also yields the
// estimates at d - 1 and d - 2 (VolumeResult::coarser). The leaf rule's error falls like h^p (half p = 1,
// linear 2, quadratic 3), by f = 2^p per level. With changes D1 = V_d - V_(d-1) and D0 = V_(d-1) - V_(d-2):
// when D0 / D1 lies in [f / 1.6, 1.5 f] (linear or quadratic) the rule is in its h^p regime, the volume is
// Richardson-extrapolated to V_d + D1 / (f - 1) and its error estimated as
// max(|f D1 - D0| / ((2f - 1)(f - 1)), |D1| / (3 (f - 1))); otherwise the volume is V_d with error
// max(|D1| / (f - 1), |D0| / (f (f - 1))). Either is capped by the guaranteed max(V - lower, upper - V). When the error is too large the next run
// goes straight to the depth the convergence order predicts. It stops, and says so, before a depth whose
// predicted cells would pass the budget. progress (may be empty) hears each run.
ControlledVolume refineToRelativeError(const Field& field, SubdivisionOptions options, const ErrorControlOptions& control,
                                       const std::function<void(const VolumeResult&, double estimate)>& progress = {});

} // namespace mv
