#include "volume/octree_volume.h"

#include "error.h"
#include "volume/subdivision.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace mv {

VolumeResult subdivisionVolume(const Field& field, const SubdivisionOptions& options)
{
    return detail::subdivide(field, options, nullptr, 0);
}

PredictedWork predictWork(const Field& field, const SubdivisionOptions& options)
{
    int depth = options.depth;
    latticeBasis(field.balls(), options.placement, options.eps, depth, kMaxDepth);
    constexpr int kProbe = 7;
    if (depth <= kProbe + 1)
        return {}; // small enough to run; the runtime budgets still apply
    SubdivisionOptions probe = options;
    probe.eps = 0;
    probe.certify = false;
    probe.cellBudget = kDefaultCellBudget;
    VolumeResult fine, coarse;
    // Probes run on meters of their own: one that passes the job's budget ends the prediction, whose lower
    // bound (the terms so far, grown to the depth) then refuses the job with a figure.
    std::optional<WorkMeter> fineMeter, coarseMeter;
    if (options.meter) {
        fineMeter.emplace(*options.meter, 0);
        coarseMeter.emplace(*options.meter, 0);
    }
    try {
        probe.meter = fineMeter ? &*fineMeter : nullptr;
        probe.depth = kProbe;
        fine = subdivisionVolume(field, probe);
        probe.meter = coarseMeter ? &*coarseMeter : nullptr;
        probe.depth = kProbe - 1;
        coarse = subdivisionVolume(field, probe);
    } catch (const BudgetExhausted&) {
        if (!options.meter)
            throw; // the cell budget, not the work meter: nothing to predict from
        options.meter->add(fineMeter->terms() + coarseMeter->terms());
        return {0, double(fineMeter->terms()) * std::pow(4.5, depth - kProbe)};
    }
    if (options.meter) {
        options.meter->add(fine.ballTerms + coarse.ballTerms);
        if (options.meter->stopRequested())
            options.meter->throwIfStopped(); // the probes' terms may pass the budget: refused with a figure below
    }
    const double growth =
        std::clamp(double(fine.cells.visited) / std::max(double(coarse.cells.visited), 1.0), 2.0, 8.0);
    const double termGrowth = std::clamp(double(fine.ballTerms) / std::max(double(coarse.ballTerms), 1.0), 2.0, 8.0);
    return {double(fine.cells.visited) * std::pow(growth, depth - kProbe),
            double(fine.ballTerms) * std::pow(termGrowth, depth - kProbe)};
}

double predictVisitedCells(const Field& field, const SubdivisionOptions& options)
{
    return predictWork(field, options).cells;
}

OctreeRecord recordOctree(const Field& field, const SubdivisionOptions& options, size_t maxCells)
{
    OctreeRecord record;
    try {
        record.result = detail::subdivide(field, options, &record, maxCells);
    } catch (const BudgetExhausted&) {
        if (!record.truncated)
            throw;
    }
    return record;
}

void moveToScene(OctreeRecord& record)
{
    const LatticeBasis& basis = record.result.lattice;
    if (!basis.axes.isIdentity(0))
        throw std::invalid_argument("only an axis-aligned lattice maps its cells to boxes of the scene");
    for (OctreeCell& c : record.cells)
        c.box = Box{basis.toScene(c.box.lo), basis.toScene(c.box.hi)};
}

Box sceneRoot(const LatticeBasis& basis)
{
    return Box{basis.toScene(Vec3::Zero()), basis.toScene(Vec3::Constant(basis.rootEdge))};
}

} // namespace mv
