#include "volume/error_control.h"

#include "error.h"
#include "number_text.h"

#include <algorithm>
#include <cmath>

namespace mv {

namespace {

// The two unrelated general lattices error control compares.
constexpr int kFirstLattice = 0;
constexpr int kSecondLattice = 1;
// How many levels below its finest cells a certified pass may split a cell.
constexpr int kSplitLevels = 3;
constexpr double kFirstSplitCost = 4;
// The noise (the part of the error that depends on where the lattice lies) is taken to fall at least this
// much per level when a coarser level's spread stands in for the finest one's; it falls faster on the
// benchmark's scenes once the cells resolve the surface, so this errs on the side of a larger estimate.
constexpr double kNoiseFallPerLevel = 4;
// The finest edge that resolves a ball: its influence sphere is then at least eight cells across.
constexpr double kResolvingEdgePerRadius = 0.25;

std::string number(double v)
{
    return human(v, 3);
}

// Why a scene whose extent and smallest ball cannot both be resolved is refused.
std::string unresolvable(const Field& field, int levels, int maxDepth)
{
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    double smallest = INFINITY;
    for (const Ball& b : field.balls()) {
        const Box own = influenceBox(b);
        lo = lo.cwiseMin(own.lo);
        hi = hi.cwiseMax(own.hi);
        smallest = std::min(smallest, b.radius);
    }
    levels = std::max(levels, int(std::ceil(std::log2((hi - lo).maxCoeff() / (kResolvingEdgePerRadius * smallest)))));
    return "the scene spans " + number((hi - lo).maxCoeff()) + " but its smallest influence radius is " +
           number(smallest) + ": cells small enough for that ball would need " + std::to_string(levels) +
           " levels of subdivision, more than the " + std::to_string(maxDepth) +
           " allowed; move the balls closer together or measure the far ones as a scene of their own";
}

// The terms the first depth's passes will sum, from a pass two levels coarser (a twentieth of the work or
// less): refused up front when it would pass the job's budget. Growth per level as for cells below. A probe
// that itself passes the budget stops early; its terms so far then give a lower bound of the need.
void refuseFirstDepthOverBudget(const Field& field, SubdivisionOptions options, int depth, int passes, double growth)
{
    WorkMeter* meter = options.meter;
    if (!meter || depth < 2)
        return;
    WorkMeter probe(*meter, 0);
    options.meter = &probe;
    options.depth = depth - 2;
    options.certify = false;
    options.successiveDepths = false;
    try {
        subdivisionVolume(field, options);
    } catch (const BudgetExhausted&) {
    }
    meter->add(probe.terms());
    if (meter->stopRequested())
        meter->throwIfStopped(); // the probe's terms may pass the budget: refused with a figure below
    const double predicted = double(probe.terms()) * growth * growth * passes;
    meter->setExpected(double(meter->terms()) + predicted);
    meter->refuseIfPredictedOver(predicted, "the first depth (" + std::to_string(depth) + ")");
}

// The pass after one that missed the target.
struct NextPass {
    int levels = 1;     // how much deeper the lattice goes
    bool split = false; // whether its finest cells are split (certified control)
    // Its cost over the last pass's: growth per level and, for the first split pass, the split boxes, which
    // can cost several times what the lattice's growth predicts. Later split passes grow like the lattice.
    double passCost(double growth, bool splitBefore) const
    {
        return std::pow(growth, levels) * (split && !splitBefore ? kFirstSplitCost : 1.0);
    }
};

// Jump to the depth the convergence order predicts (the bounds' width falls 4 times per level), one level at a
// time while nothing is seen under a positive upper bound. Certified passes then split the cells that are still
// too wide, down to kSplitLevels more levels, and the lattice deepens only by the levels splitting cannot make
// up. Where one level is predicted to do, it does, unsplit: splitting costs more than a level of the lattice
// for the same width. After a split pass every pass splits: an unsplit one would be wider than the pass before.
NextPass planNextPass(const ErrorControlOptions& control, const DepthEstimate& e, double scale, LeafRule leaf,
                      bool splitBefore)
{
    NextPass next;
    next.split = control.certified && splitBefore;
    if (!(scale > 0))
        return next;
    const double ratio = e.estimatedError / (control.relError * scale);
    const double fall = control.certified ? 4.0 : std::ldexp(1.0, convergenceOrder(leaf));
    const int predicted = int(std::ceil(std::log(ratio) / std::log(fall)));
    next.split = control.certified && (predicted > 1 || splitBefore);
    next.levels = std::clamp(next.split ? predicted - kSplitLevels : predicted, 1, 3);
    return next;
}

// Why the pass at depth `next`, costing `cost` times the last passes (a, b), would break a budget; empty when
// it would not. The work meter is told what to expect.
std::string passOverBudget(const SubdivisionOptions& options, const VolumeResult& a, const VolumeResult& b, int next,
                           double cost)
{
    const double cells = double(std::max(a.cells.visited, b.cells.visited)) * cost;
    if (cells > double(options.cellBudget))
        return "depth " + std::to_string(next) + " would visit about " + number(cells) +
               " cells, past the cell budget of " + std::to_string(options.cellBudget);
    WorkMeter* meter = options.meter;
    if (!meter)
        return {};
    const double terms = double(a.ballTerms + b.ballTerms) * cost;
    if (double(meter->terms()) + terms > double(meter->budget()))
        return "depth " + std::to_string(next) + " would sum about " + number(terms) +
               " more kernel terms, past the work budget of " + number(double(meter->budget())) + " (" +
               meter->option() + "; about " + number(1.2 * (double(meter->terms()) + terms)) + " would do)";
    meter->setExpected(double(meter->terms()) + terms);
    return {};
}

} // namespace

BoxRefinement certifiedRefinement(double relError, double volume, double cells, double leafEdge)
{
    if (!(volume > 0) || !(cells > 0))
        return {};
    return {kSplitLevels, 2 * relError * volume / (cells * leafEdge * leafEdge * leafEdge)};
}

int resolutionDepth(const Field& field, const LatticePlacement& placement)
{
    if (field.balls().empty())
        return 0;
    double smallest = INFINITY;
    for (const Ball& b : field.balls())
        smallest = std::min(smallest, b.radius);
    int depth = 0;
    const LatticeBasis basis = latticeBasis(field.balls(), placement, 0, depth, kMaxDepth);
    int d = 0;
    while (d < kMaxDepth && std::ldexp(basis.rootEdge, -d) > kResolvingEdgePerRadius * smallest)
        ++d;
    return d;
}

DepthEstimate estimateAtDepth(const VolumeResult& a, const VolumeResult& b, LeafRule leaf)
{
    DepthEstimate e;
    e.lower = std::max(a.lower, b.lower);
    e.upper = std::min(a.upper, b.upper);
    e.volume = 0.5 * (a.volume + b.volume);
    const double f = std::ldexp(1.0, convergenceOrder(leaf));
    double mean[kCoarseLevels + 1], spread[kCoarseLevels + 1];
    mean[0] = e.volume;
    spread[0] = 0.5 * std::fabs(a.volume - b.volume);
    for (int k = 1; k <= kCoarseLevels; ++k) {
        mean[k] = 0.5 * (a.coarser[size_t(k - 1)] + b.coarser[size_t(k - 1)]);
        spread[k] = 0.5 * std::fabs(a.coarser[size_t(k - 1)] - b.coarser[size_t(k - 1)]);
    }
    // Levels above the root (NaN) leave their terms out; the certified cap below still holds.
    const auto term = [](double v) { return std::isnan(v) ? 0.0 : v; };
    double error =
        std::max(term(std::fabs(mean[0] - mean[1]) / (f - 1)), term(std::fabs(mean[1] - mean[2]) / (f * (f - 1))));
    double fall = 1;
    for (int k = 0; k <= 2; ++k, fall *= kNoiseFallPerLevel)
        error = std::max(error, term(2 * spread[k] / fall));
    if (std::isnan(mean[1]))
        error = INFINITY; // one level only: nothing to compare
    e.volume = std::clamp(e.volume, std::min(e.lower, e.upper), std::max(e.lower, e.upper));
    e.estimatedError = std::min(error, std::max(e.volume - e.lower, e.upper - e.volume));
    return e;
}

ControlledVolume refineToRelativeError(const Field& field, SubdivisionOptions options,
                                       const ErrorControlOptions& control,
                                       const std::function<void(const VolumeResult&, const DepthEstimate&)>& progress)
{
    options.eps = 0;
    options.certify = true;
    ControlledVolume out;
    double seconds = 0;
    uint64_t evaluations = 0, ballTerms = 0;
    const LatticePlacement first = generalPlacement(kFirstLattice), second = generalPlacement(kSecondLattice);
    const int resolving = resolutionDepth(field, first);
    if (resolving > control.maxDepth)
        throw InputError(unresolvable(field, resolving, control.maxDepth));
    int depth = std::clamp(std::max(control.startDepth, resolving), 2, control.maxDepth);
    // Certified bounds need one lattice and no coarser levels: a bound holds on any lattice. The first pass
    // does not split: it tells how wide the cells are and where the liquid is.
    // Their volume is the bounds' midpoint, so no leaf rule is evaluated.
    if (control.certified) {
        options.successiveDepths = false;
        options.leaf = LeafRule::Half;
    }
    const double growth = options.criterion == Criterion::Range ? 8.0 : 4.5;
    refuseFirstDepthOverBudget(field, options, depth, control.certified ? 1 : 2, growth);
    for (;;) {
        options.depth = depth;
        options.placement = first;
        const VolumeResult a = subdivisionVolume(field, options);
        VolumeResult b;
        if (!control.certified) {
            options.placement = second;
            b = subdivisionVolume(field, options);
        }
        out.passes += control.certified ? 1 : 2;
        for (const VolumeResult* r : {&a, static_cast<const VolumeResult*>(&b)}) {
            seconds += r->seconds;
            evaluations += r->evaluations;
            ballTerms += r->ballTerms;
        }
        out.result = a;
        DepthEstimate e;
        if (control.certified) {
            e.lower = a.lower;
            e.upper = a.upper;
            e.volume = 0.5 * (e.lower + e.upper);
            e.estimatedError = 0.5 * (e.upper - e.lower);
        } else {
            e = estimateAtDepth(a, b, options.leaf);
        }
        out.estimate = e;
        if (progress)
            progress(a, e);
        const double scale = control.certified ? e.lower : e.volume;
        if (e.upper <= 0 || (scale > 0 && e.estimatedError <= control.relError * scale)) {
            out.converged = true; // an empty liquid is known exactly once the upper bound is 0
            out.certified = control.certified;
            break;
        }
        const bool splitBefore = options.refinement.levels > 0;
        const NextPass plan = planNextPass(control, e, scale, options.leaf, splitBefore);
        const int next = depth + plan.levels;
        if (next > control.maxDepth) {
            out.stopReason = "reached the deepest level allowed (" + std::to_string(control.maxDepth) + ")";
            break;
        }
        out.stopReason = passOverBudget(options, a, b, next, plan.passCost(growth, splitBefore));
        if (!out.stopReason.empty())
            break;
        depth = next;
        options.refinement = {};
        if (plan.split)
            options.refinement = certifiedRefinement(control.relError, e.lower,
                                                     double(a.cells.undetermined) * std::ldexp(1.0, 2 * plan.levels),
                                                     std::ldexp(a.leafEdge, -plan.levels));
    }
    if (!out.converged && out.estimate.volume == 0 && out.estimate.upper > 0)
        out.stopReason += "; no liquid was seen, but up to " + number(out.estimate.upper) + " may be there";
    out.result.seconds = seconds;
    out.result.evaluations = evaluations;
    out.result.ballTerms = ballTerms;
    return out;
}

ReportedVolume reportedVolume(const Field& field, const SubdivisionOptions& options, double relError)
{
    ReportedVolume out;
    if (field.balls().empty())
        return out;
    if (!(relError > 0)) {
        out.result = subdivisionVolume(field, options);
        return out;
    }
    ErrorControlOptions control;
    control.relError = relError;
    const ControlledVolume c = refineToRelativeError(field, options, control);
    out.result = c.result;
    out.result.volume = c.estimate.volume;
    out.result.lower = c.estimate.lower;
    out.result.upper = c.estimate.upper;
    out.estimatedError = c.estimate.estimatedError;
    out.converged = c.converged;
    out.stopReason = c.stopReason;
    return out;
}

} // namespace mv
