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
    const int p = convergenceOrder(leaf);
    const double f = std::ldexp(1.0, p); // how much the error shrinks per level
    const double d1 = v0 - v1, d0 = v1 - v2;
    const double ratio = d1 != 0 ? d0 / d1 : INFINITY;
    a.order = p;
    // In the asymptotic regime successive changes shrink by f = 2^p, and removing the h^p term (Richardson)
    // leaves an error of order p + 1: with V_d = V + a h^p + b h^(p+1), the extrapolated V_d + D1 / (f - 1)
    // is off by (f D1 - D0) / ((2 f - 1)(f - 1)). Changes that do not shrink like that are not yet
    // asymptotic, and the plain estimate is kept. The half rule's steps are too irregular to extrapolate.
    if (leaf != LeafRule::Half && ratio >= f / 1.6 && ratio <= f * 1.5) {
        a.extrapolated = true;
        a.value = v0 + d1 / (f - 1);
        // The floor, a third of the correction, covers an order that is still rising (ratios growing from f
        // towards 2f, as on ten-merge, where the b term alone under-estimates the error fourfold).
        a.error = std::max(std::fabs(f * d1 - d0) / ((2 * f - 1) * (f - 1)), std::fabs(d1) / (3 * (f - 1)));
        a.order = p + 1;
    } else {
        a.error = std::max(std::fabs(d1) / (f - 1), std::fabs(d0) / (f * (f - 1)));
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
    uint64_t evaluations = 0, ballTerms = 0;
    int depth = std::clamp(control.startDepth, 2, control.maxDepth);
    for (;;) {
        options.depth = depth;
        out.result = subdivisionVolume(field, options);
        seconds += out.result.seconds;
        evaluations += out.result.evaluations;
        ballTerms += out.result.ballTerms;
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
    out.result.evaluations = evaluations;
    out.result.ballTerms = ballTerms;
    return out;
}

} // namespace mv
