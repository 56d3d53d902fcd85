#pragma once
#include "volume/octree_volume.h"

#include <functional>
#include <string>

namespace mv {

// How --certified splits wide finest cells on a pass whose finest cells have edge leafEdge, `cells` of them
// undetermined, around a liquid of about `volume`: boxes down to an eighth of the cell's edge, while what a
// box leaves undecided is more than each cell's share of the width the target allows, 2 E V / (cells
// leafEdge^3). Cells already narrow enough cost nothing more, so a pass spends its work where the width is.
// A volume of 0 (nothing seen yet) gives no split.
BoxRefinement certifiedRefinement(double relError, double volume, double cells, double leafEdge);

struct ErrorControlOptions {
    double relError = 1e-4; // target relative error of the volume
    int startDepth = 5;     // first depth tried; raised until the finest cells resolve the smallest ball
    int maxDepth = 24;      // never refine past this
    bool certified = false; // stop on the certified bounds, (upper - lower) / 2 <= relError * lower
};

// What a pass at one depth found, and what error control concluded from it.
struct DepthEstimate {
    double volume = 0;         // the mean of the two lattices' estimates
    double estimatedError = 0; // absolute; see refineToRelativeError
    double lower = 0;          // certified: the larger of the two lattices' lower bounds
    double upper = 0;          // certified: the smaller of their upper bounds
};

struct ControlledVolume {
    VolumeResult result; // the last pass on the first lattice (cells, depth, lattice), with its evaluations,
                         // ball terms and seconds replaced by the totals over every pass on both lattices
    DepthEstimate estimate;
    bool converged = false; // the stopping rule held (see refineToRelativeError)
    bool certified = false; // converged on the certified bounds (ErrorControlOptions::certified)
    int passes = 0;         // subdivisions run
    std::string stopReason; // why refinement stopped when it did not converge
};

// The depth at which the finest cells of this placement resolve every ball: an edge at most a quarter of
// the smallest influence radius, so that every influence sphere is at least eight cells across.
int resolutionDepth(const Field& field, const LatticePlacement& placement);

// The estimate from two passes at one depth on two unrelated general lattices, each with its estimates at
// depth - 1 .. depth - 3 (VolumeResult::coarser). With the means M_j of the two lattices' estimates at
// depth j, their half differences S_j, and the leaf rule's factor f = 2^p per level (p = 3 quadratic, 2
// linear, 1 half):
//     error = max(|M_d - M_(d-1)| / (f - 1), |M_(d-1) - M_(d-2)| / (f (f - 1)),
//                 2 S_d, 2 S_(d-1) / 4, 2 S_(d-2) / 16),
// capped by max(V - lower, upper - V), which holds by the certified bounds. The first two terms are the
// error that falls with depth; the others the part that depends on where the lattice lies, which a single
// lattice cannot see (docs/method.md, "Error control"). order is p, from estimateOrder.
DepthEstimate estimateAtDepth(const VolumeResult& a, const VolumeResult& b, int order);

// The order p the estimate takes for the leaf rule on this field: the rule's own (convergenceOrder), or at most
// 2 where a plane or cube leaves seams, curves where its flat faces meet its rounded edges, along which F is
// only C^1 and the quadratic rule's error falls as h^2 per level.
int estimateOrder(const Field& field, LeafRule leaf);

// Refines until the estimated relative error is at most relError, or with certified, until the certified
// bounds are that close (the volume is then their midpoint). The first depth resolves every ball; an
// estimate of 0 under a positive upper bound is not converged. When the error is too large, the next pass
// runs on eps lattices whose finest edge is the one at which the error is predicted to fall to 0.8 of the
// target (from its fall between the last two passes), so that a run lands near the target rather than up
// to a whole level's fall under it. It stops, and says so, before a depth whose predicted cells
// would pass the budget or past maxDepth. progress (may be empty) hears each pass's estimate.
ControlledVolume refineToRelativeError(
    const Field& field, SubdivisionOptions options, const ErrorControlOptions& control,
    const std::function<void(const VolumeResult&, const DepthEstimate&)>& progress = {});

// The volume a view reports for a field: with relError > 0, error control's estimate, bounds and estimated
// error (in result's volume, lower and upper; its cells and depth are the last pass's); otherwise one pass
// of options, with estimatedError -1. A field without balls gives zeros.
struct ReportedVolume {
    VolumeResult result;
    double estimatedError = -1;
    bool converged = true;  // under a relative error: whether the estimate met it
    std::string stopReason; // when it did not: why refinement stopped
};
ReportedVolume reportedVolume(const Field& field, const SubdivisionOptions& options, double relError);

} // namespace mv
