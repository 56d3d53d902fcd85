#include "volume/error_control.h"

#include "error.h"

#include <algorithm>
#include <cmath>

namespace mv {

namespace {

// Successive-depth analysis of one run: its estimates at depth, depth - 1 and depth - 2.
struct DepthAnalysis {
    double value = 0;   // the best estimate: Richardson-extrapolated when the changes are asymptotic
    double error = 0;   // estimated absolute error of value
    bool extrapolated = false;
    double order = 2;   // convergence order assumed for predicting the next depth
};

DepthAnalysis analyse(const VolumeResult& r, LeafRule leaf)
{
    DepthAnalysis a;
    a.value = r.volume;
    const double v0 = r.volume, v1 = r.coarser[0], v2 = r.coarser[1];
    if (std::isnan(v1) || std::isnan(v2)) {
        a.error = std::max(r.volume - r.lower, r.upper - r.volume);
        return a;
    }
    const double d1 = v0 - v1, d0 = v1 - v2;
    const double ratio = d1 != 0 ? d0 / d1 : INFINITY;
    // The linear rule's error is c h^2 + o(h^2) once cells resolve the surface: successive changes then
    // shrink by 4, and removing the h^2 term (Richardson) leaves an error of higher order. Changes that do
    // not shrink like that are not yet asymptotic, and the plain estimate is kept.
    if (leaf == LeafRule::Linear && ratio >= 2.5 && ratio <= 6.0) {
        a.extrapolated = true;
        a.value = v0 + d1 / 3;
        a.error = std::max(std::fabs(4 * d1 - d0) / 21, std::fabs(d1) / 30);
        a.order = 3;
    } else {
        a.error = std::max(std::fabs(d1) / 3, std::fabs(d0) / 12);
    }
    a.value = std::clamp(a.value, r.lower, r.upper);
    a.error = std::min(a.error, std::max(a.value - r.lower, r.upper - a.value));
    return a;
}

} // namespace

ControlledVolume refineToRelativeError(const Field& field, SubdivisionOptions options, const ErrorControlOptions& control,
                                       const std::function<void(const VolumeResult&, double estimate)>& progress)
{
    options.eps = 0;
    ControlledVolume out;
    double seconds = 0;
    int depth = std::clamp(control.startDepth, 2, control.maxDepth);
    for (;;) {
        options.depth = depth;
        out.result = subdivisionVolume(field, options);
        seconds += out.result.seconds;
        const VolumeResult& r = out.result;
        const DepthAnalysis a = analyse(r, options.leaf);
        out.estimatedError = a.error;
        out.extrapolated = a.extrapolated;
        out.volume = a.value;
        if (progress)
            progress(r, a.error);
        if (r.upper == 0 || a.error <= control.relError * std::fabs(a.value)) {
            out.converged = true; // an empty liquid is known exactly once no cell is left undetermined
            break;
        }
        // Jump straight to the depth the convergence order predicts, so that most of the work is one run.
        const double ratio = a.error / (control.relError * std::max(std::fabs(a.value), 1e-300));
        const int levels = std::clamp(int(std::ceil(std::log(ratio) / std::log(std::pow(2.0, a.order)))), 1, 3);
        const int next = depth + levels;
        if (next > control.maxDepth) {
            out.stopReason = "reached the deepest level allowed (" + std::to_string(control.maxDepth) + ")";
            break;
        }
        const double growth = options.criterion == Criterion::Range ? 8.0 : 4.5;
        const double predicted = double(r.cells.visited) * std::pow(growth, levels);
        if (predicted > double(options.cellBudget)) {
            out.stopReason = "depth " + std::to_string(next) + " would visit about " +
                             std::to_string(uint64_t(predicted)) + " cells, past the cell budget of " +
                             std::to_string(options.cellBudget);
            break;
        }
        depth = next;
    }
    out.result.seconds = seconds;
    return out;
}

} // namespace mv
