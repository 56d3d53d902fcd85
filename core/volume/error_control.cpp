#include "volume/error_control.h"

#include "error.h"
#include "number_text.h"

#include <algorithm>
#include <cmath>
#include <optional>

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
        smallest = std::min(smallest, b.featureRadius());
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

// The estimate is aimed at this share of the target, so that a pass predicted from the estimate's own fall
// lands under the target even when the fall is a little slower than predicted.
constexpr double kAim = 0.8;
// Once the cells resolve the surface, the estimate is led by the part of the error that depends on where the
// lattice lies: each cell's error (h^p of its own volume h^3) has a sign of its own, so over the N ~ 1/h^2
// cells of the surface they add like a random walk, sqrt(N) h^(p + 3) = h^(p + 2), two orders faster than the
// part that falls with depth. A prediction that falls short costs one more pass; one that overshoots costs
// the refinement the estimate never needed.
constexpr int kNoiseOrderGain = 2;
// A pass refines by at most three levels' worth and at least this much over the last pass's edge.
constexpr double kLeastRefinement = 0.75;

// What one pass (both lattices) reached: its finest edge and its estimated error.
struct PassReach {
    double leafEdge = 0;
    double error = 0;
};

// The pass after one that missed the target.
struct NextPass {
    double leafEdge = 0; // its finest edge: any length, on an eps lattice (SubdivisionOptions::eps)
    double levels = 1;   // log2 of the last pass's edge over it
    bool split = false;  // whether its finest cells are split (certified control)
    // Its cost over the last pass's: growth per level and, for the first split pass, the split boxes, which
    // can cost several times what the lattice's growth predicts. Later split passes grow like the lattice.
    double passCost(double growth, bool splitBefore) const
    {
        return std::pow(growth, levels) * (split && !splitBefore ? kFirstSplitCost : 1.0);
    }
};

// The error falls as the edge to this power: as measured between the last two passes when there are two
// (within one of the assumed order), else the assumed order.
double observedOrder(const PassReach& last, const PassReach* before, double order)
{
    if (!before || !(before->error > last.error) || !(last.error > 0))
        return order;
    const double observed = std::log(before->error / last.error) / std::log(before->leafEdge / last.leafEdge);
    return std::clamp(observed, std::max(1.0, order - 1), order + 1);
}

// The edge at which the estimate is predicted to be kAim of the target, so that a run lands near what was
// asked instead of a whole level (up to 2^p in error) under it. Certified passes split the cells that are
// still too wide once the width must fall by more than a level's 4, down to kSplitLevels more levels, and
// the lattice deepens only by the levels splitting cannot make up; after a split pass every pass splits,
// since an unsplit one would be wider than the pass before.
NextPass planNextPass(const ErrorControlOptions& control, const PassReach& last, const PassReach* before, double wanted,
                      int leafOrder, bool splitBefore)
{
    NextPass next;
    const double order = control.certified ? 2.0 : double(leafOrder + kNoiseOrderGain);
    const double ratio = last.error / wanted;
    if (!(wanted > 0) || !std::isfinite(ratio)) { // nothing seen yet, or no estimate: one level at a time
        next.split = control.certified && splitBefore;
        next.leafEdge = 0.5 * last.leafEdge;
        return next;
    }
    const double levels = std::log2(ratio / kAim) / observedOrder(last, before, order);
    next.split = control.certified && (levels > 1 || splitBefore);
    if (next.split) {
        next.levels = std::clamp(std::ceil(levels) - kSplitLevels, 1.0, 3.0);
    } else {
        next.levels = std::clamp(levels, std::log2(1 / kLeastRefinement), 3.0);
    }
    next.leafEdge = last.leafEdge * std::exp2(-next.levels);
    return next;
}

// Why the pass `what`, costing `cost` times the last passes (a, b), would break a budget; empty when it would
// not. The work meter is told what to expect.
std::string passOverBudget(const SubdivisionOptions& options, const VolumeResult& a, const VolumeResult& b,
                           const std::string& what, double cost)
{
    const double cells = double(std::max(a.cells.visited, b.cells.visited)) * cost;
    if (cells > double(options.cellBudget))
        return what + " would visit about " + number(cells) + " cells, past the cell budget of " +
               std::to_string(options.cellBudget);
    WorkMeter* meter = options.meter;
    if (!meter)
        return {};
    const double terms = double(a.ballTerms + b.ballTerms) * cost;
    if (double(meter->terms()) + terms > double(meter->budget()))
        return what + " would sum about " + number(terms) + " more kernel terms, past the work budget of " +
               number(double(meter->budget())) + " (" + meter->option() + "; about " +
               number(1.2 * (double(meter->terms()) + terms)) + " would do)";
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
        smallest = std::min(smallest, b.featureRadius());
    int depth = 0;
    const LatticeBasis basis = latticeBasis(field.balls(), placement, 0, depth, kMaxDepth);
    int d = 0;
    while (d < kMaxDepth && std::ldexp(basis.rootEdge, -d) > kResolvingEdgePerRadius * smallest)
        ++d;
    return d;
}

int estimateOrder(const Field& field, LeafRule leaf)
{
    const bool seams = std::any_of(field.balls().begin(), field.balls().end(),
                                   [](const Ball& b) { return b.shape == Shape::Plane || b.shape == Shape::Cube; });
    return seams ? std::min(convergenceOrder(leaf), 2) : convergenceOrder(leaf);
}

DepthEstimate estimateAtDepth(const VolumeResult& a, const VolumeResult& b, int order)
{
    DepthEstimate e;
    e.lower = std::max(a.lower, b.lower);
    e.upper = std::min(a.upper, b.upper);
    e.volume = 0.5 * (a.volume + b.volume);
    const double f = std::ldexp(1.0, order);
    double mean[kCoarseLevels + 1], spread[kCoarseLevels + 1];
    mean[0] = e.volume;
    spread[0] = 0.5 * std::fabs(a.volume - b.volume);
    for (int k = 1; k <= kCoarseLevels; ++k) {
        mean[k] = 0.5 * (a.coarser[size_t(k - 1)] + b.coarser[size_t(k - 1)]);
        spread[k] = 0.5 * std::fabs(a.coarser[size_t(k - 1)] - b.coarser[size_t(k - 1)]);
    }
    // Levels above the root (NaN) leave their terms out; the certified cap below still holds.
    const auto term = [](double v) { return std::isnan(v) ? 0.0 : v; };
    // Before the rule reaches its order the error falls by less than f per level; the fall seen between the
    // last three levels, when slower, extrapolates instead (Aitken's), and no fall at all leaves the last
    // difference whole.
    const double last = std::fabs(mean[0] - mean[1]), previous = std::fabs(mean[1] - mean[2]);
    const double seen = previous / last;
    const double fall = std::isnan(seen) ? f : std::clamp(seen, 2.0, f);
    double error = std::max(term(last / (fall - 1)), term(previous / (f * (f - 1))));
    double noiseFall = 1;
    for (int k = 0; k <= 2; ++k, noiseFall *= kNoiseFallPerLevel)
        error = std::max(error, term(2 * spread[k] / noiseFall));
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
    // Later passes lie on eps lattices whose edge error control picks (planNextPass).
    std::optional<PassReach> before;
    double firstRoot = 0;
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
            e = estimateAtDepth(a, b, estimateOrder(field, options.leaf));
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
        const PassReach reach{a.leafEdge, e.estimatedError};
        const NextPass plan = planNextPass(control, reach, before ? &*before : nullptr, control.relError * scale,
                                           estimateOrder(field, options.leaf), splitBefore);
        before = reach;
        // The depth the first pass's root would need for that edge: the limit is on levels of that root.
        if (firstRoot == 0)
            firstRoot = a.lattice.rootEdge;
        if (std::log2(firstRoot / plan.leafEdge) > control.maxDepth + 1e-9) {
            out.stopReason = "reached the deepest level allowed (" + std::to_string(control.maxDepth) + ")";
            break;
        }
        out.stopReason = passOverBudget(options, a, b, "a pass with finest cells of " + number(plan.leafEdge),
                                        plan.passCost(growth, splitBefore));
        if (!out.stopReason.empty())
            break;
        options.eps = plan.leafEdge;
        options.refinement = {};
        if (plan.split)
            options.refinement = certifiedRefinement(
                control.relError, e.lower, double(a.cells.undetermined) * std::exp2(2 * plan.levels), plan.leafEdge);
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
