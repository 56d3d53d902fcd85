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

double predictVisitedCells(const Field& field, const SubdivisionOptions& options)
{
    int depth = options.depth;
    latticeFrame(field.balls(), options.placement, options.eps, depth, kMaxDepth);
    constexpr int kProbe = 7;
    if (depth <= kProbe + 1)
        return 0; // small enough to run; the runtime budget still applies
    SubdivisionOptions probe = options;
    probe.eps = 0;
    probe.certify = false;
    probe.cellBudget = kDefaultCellBudget;
    probe.depth = kProbe;
    const double fine = double(subdivisionVolume(field, probe).cells.visited);
    probe.depth = kProbe - 1;
    const double coarse = double(subdivisionVolume(field, probe).cells.visited);
    const double growth = std::clamp(fine / std::max(coarse, 1.0), 2.0, 8.0);
    return fine * std::pow(growth, depth - kProbe);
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
