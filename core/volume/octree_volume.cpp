#include "volume/octree_volume.h"

#include "error.h"
#include "volume/subdivision.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mv {

VolumeResult subdivisionVolume(const Field& field, const SubdivisionOptions& options)
{
    return detail::subdivide(field, options, nullptr, 0);
}

PredictedWork predictWork(const Field& field, const SubdivisionOptions& options)
{
    int depth = options.depth;
    latticeFrame(field.balls(), options.placement, options.eps, depth, kMaxDepth);
    constexpr int kProbe = 7;
    if (depth <= kProbe + 1)
        return {}; // small enough to run; the runtime budgets still apply
    SubdivisionOptions probe = options;
    probe.eps = 0;
    probe.certify = false;
    probe.cellBudget = kDefaultCellBudget;
    probe.depth = kProbe;
    const VolumeResult fine = subdivisionVolume(field, probe);
    probe.depth = kProbe - 1;
    const VolumeResult coarse = subdivisionVolume(field, probe);
    const double growth = std::clamp(double(fine.cells.visited) / std::max(double(coarse.cells.visited), 1.0), 2.0, 8.0);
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
    } catch (const BudgetError&) {
        if (!record.truncated)
            throw;
    }
    return record;
}

void moveToScene(OctreeRecord& record)
{
    const LatticeFrame& frame = record.result.lattice;
    if (!frame.axes.isIdentity(0))
        throw std::invalid_argument("only an axis-aligned lattice maps its cells to boxes of the scene");
    for (OctreeCell& c : record.cells)
        c.box = Box{frame.toScene(c.box.lo), frame.toScene(c.box.hi)};
}

Box sceneRoot(const LatticeFrame& frame)
{
    return Box{frame.toScene(Vec3::Zero()), frame.toScene(Vec3::Constant(frame.rootEdge))};
}

} // namespace mv
