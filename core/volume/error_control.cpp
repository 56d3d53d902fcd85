#include "volume/error_control.h"

#include "error.h"

#include <cmath>

namespace mv {

namespace {

double guaranteedError(const VolumeResult& r)
{
    return std::max(r.volume - r.lower, r.upper - r.volume);
}

} // namespace

ControlledVolume refineToRelativeError(const Field& field, SubdivisionOptions options, const ErrorControlOptions& control,
                                       const std::function<void(const VolumeResult&, double estimate)>& progress)
{
    options.eps = 0;
    ControlledVolume out;
    double previous = NAN, previousChange = NAN;
    double seconds = 0;
    int runs = 0;
    for (int depth = control.startDepth; depth <= control.maxDepth; ++depth) {
        if (depth > control.startDepth) {
            // Surface cells grow about 4x per level (8x for the range criterion's interior).
            const double growth = options.criterion == Criterion::Range ? 8.0 : 4.5;
            if (double(out.result.cells.visited) * growth > double(options.cellBudget)) {
                out.stopReason = "the next depth (" + std::to_string(depth) + ") would pass the cell budget of " +
                                 std::to_string(options.cellBudget);
                break;
            }
        }
        options.depth = depth;
        out.result = subdivisionVolume(field, options);
        seconds += out.result.seconds;
        ++runs;
        const VolumeResult& r = out.result;
        double estimate = guaranteedError(r);
        if (!std::isnan(previous)) {
            const double change = std::fabs(r.volume - previous);
            double heuristic = change;
            if (!std::isnan(previousChange))
                heuristic = std::max(heuristic, previousChange / 4);
            estimate = std::min(estimate, heuristic);
            previousChange = change;
        }
        out.estimatedError = estimate;
        if (progress)
            progress(r, estimate);
        // An empty liquid is known exactly once no cell is left undetermined.
        if (r.upper == 0) {
            out.converged = true;
            break;
        }
        // Two changes are needed before the heuristic is trusted, unless the bounds already meet.
        if ((runs >= 3 || guaranteedError(r) == 0) && estimate <= control.relError * std::fabs(r.volume)) {
            out.converged = true;
            break;
        }
        previous = r.volume;
        if (depth == control.maxDepth)
            out.stopReason = "reached the deepest level allowed (" + std::to_string(control.maxDepth) + ")";
    }
    out.result.seconds = seconds;
    return out;
}

} // namespace mv
