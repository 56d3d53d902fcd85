#include "preserve/set_solve.h"

#include "error.h"
#include "field/field.h"
#include "preserve/carving.h"
#include "wall_clock.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace mv {

namespace {

// dlog V / dlog s for one ball alone when the controlled parameters grow by s: R scales the sphere (3), q
// lowers the level T0 / q at which the kernel is cut. The first step of the faster solver uses it.
double volumeExponent(const Kernel& kernel, double threshold, const std::vector<Ball>& balls, Control control)
{
    double exponent = control == Control::Q ? 0.0 : 3.0;
    if (control == Control::R)
        return exponent;
    double q = 0;
    for (const Ball& b : balls)
        q += b.density;
    q /= double(balls.size());
    const double level = threshold / q;
    constexpr double h = 0.05;
    if (level * (1 + h) < 1) {
        const double hi = kernel.radiusAtLevel(level * (1 - h)), lo = kernel.radiusAtLevel(level * (1 + h));
        if (hi > 0 && lo > 0)
            return exponent + 3 * (std::log(hi) - std::log(lo)) / (std::log(1 + h) - std::log(1 - h));
    }
    return exponent + 1;
}

// The exponent of the solver's model that a solve saw: V(mu) / V(0) = s^exponent with s = 1 + mu / n.
double seenExponent(double v0, double v, double mu, size_t balls)
{
    const double s = 1 + mu / double(balls);
    if (!(v0 > 0) || !(v > 0) || !(s > 0) || !(std::fabs(std::log(s)) > 1e-12))
        return 0;
    return std::log(v / v0) / std::log(s);
}

// The first step's exponent: the one the set's last solve saw, where there is one near the kernel's, since the
// set changes little between frames; so the first step mostly lands within the tolerance. A far one (the lattice's
// noise over a tiny step) is not trusted.
double firstStepExponent(double model, double seen)
{
    return seen > model / 3 && seen < 3 * model ? seen : model;
}

WeightOptions weightOptions(const PreserveOptions& o)
{
    WeightOptions w;
    w.scheme = o.mode == PreserveMode::Global ? WeightScheme::Equal : o.localWeights;
    w.coefficients = o.coefficients;
    return w;
}

} // namespace

SetVolumeOptions volumeOptionsForSet(const PreserveOptions& options, double eps)
{
    SetVolumeOptions v;
    v.eps = eps;
    v.cellBudget = options.cellBudget;
    v.meter = options.meter;
    v.leaf = options.measureLeaf;
    return v;
}

SetSolver::SetSolver(const Kernel& kernel, double threshold, const PreserveOptions& options)
    : kernel_(kernel), threshold_(threshold), options_(options),
      tolerance_(kSolverShareOfTolerance * options.solver.tolerance),
      volume_(volumeOptionsForSet(options, SetVolumeOptions{}.eps)), // its lattice comes with chooseLattice
      blocks_(std::make_unique<BlockCache>())
{
    volume_.blocks = blocks_.get();
}

double SetSolver::chooseLattice(const std::vector<Ball>& frame0)
{
    if (options_.eps > 0) {
        volume_.eps = options_.eps;
        // Refused before any work, like metavol volume --eps: frame 0 measured whole on this lattice must fit
        // the budget (a set's measurement is a part of it). A too-small eps throws from latticeBasis.
        SubdivisionOptions s;
        s.eps = options_.eps;
        s.cellBudget = options_.cellBudget;
        const double predicted = predictVisitedCells(Field(frame0, kernel_, threshold_), s);
        if (predicted > double(options_.cellBudget)) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "a lattice of leaf edge %g would visit about %.3g cells to measure frame 0, past the "
                          "budget of %llu cells; use a larger eps",
                          options_.eps, predicted, (unsigned long long)options_.cellBudget);
            throw BudgetRefused(text);
        }
        return 0;
    }
    const double wanted =
        options_.latticeRelError > 0 ? options_.latticeRelError : kLatticeShareOfTolerance * options_.solver.tolerance;
    double error = 0;
    const SetVolumeOptions chosen =
        chooseSetLattice(frame0, kernel_, threshold_, wanted, options_.cellBudget, error, options_.meter);
    volume_.eps = chosen.eps;
    return error;
}

double SetSolver::measure(const std::vector<Ball>& set) const
{
    return volumeOfSet(set, kernel_, threshold_, volume_).volume;
}

bool SetSolver::reached(double v, double target) const
{
    return std::fabs(v - target) <= tolerance_ * target;
}

SolvedSet SetSolver::solve(const std::vector<uint32_t>& ids, double target, const SetHistory& history,
                           const std::vector<Ball>& frameBalls, const MetaballGraph& graph,
                           const std::vector<char>& moving) const
{
    const auto start = Clock::now();
    SolvedSet out;
    out.result.balls = ids;
    out.result.target = target;
    for (uint32_t i : ids)
        out.balls.push_back(frameBalls[i]);
    out.weights.assign(ids.size(), 0.0);
    out.exponent = history.exponent; // kept until a solve sees another
    const std::vector<Ball> carvers = carversOf(out.balls, frameBalls);
    double v0 = 0;
    if (history.known && carvers.empty()) { // a carver that stood still while the set moved changed its field
        v0 = *history.known;
    } else {
        v0 = measure(withCarvers(out.balls, carvers));
        ++out.result.evaluations;
    }
    out.result.volume = v0;
    if (options_.mode != PreserveMode::None && !reached(v0, target) && target > 0) {
        out.weights = weightsOfSet(graph, ids, moving, weightOptions(options_));
        SolverOptions solver = options_.solver;
        solver.tolerance = tolerance_;
        solver.volumeExponent =
            firstStepExponent(volumeExponent(kernel_, threshold_, out.balls, solver.control), history.exponent);
        const std::vector<Ball> base = out.balls;
        const SolveResult r = solveMu(
            [&](double mu) {
                return measure(withCarvers(scaledBalls(base, out.weights, mu, solver.control), carvers));
            },
            target, v0, out.weights, solver);
        out.result.solved = true;
        out.result.mu = r.mu;
        out.result.volume = r.volume;
        out.result.evaluations += r.evaluations;
        out.balls = scaledBalls(base, out.weights, r.mu, solver.control);
        if (const double seen = seenExponent(v0, r.volume, r.mu, ids.size()); seen != 0)
            out.exponent = seen;
    }
    out.result.reached = target > 0 ? reached(out.result.volume, target) : out.result.volume == 0;
    out.result.seconds = secondsSince(start);
    return out;
}

} // namespace mv
