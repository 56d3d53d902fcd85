#include "preserve/set_volume.h"

#include "error.h"
#include "field/field.h"
#include "volume/error_control.h"

#include <cmath>

namespace mv {

SetVolume volumeOfSet(const std::vector<Ball>& balls, const Kernel& kernel, double threshold,
                      const SetVolumeOptions& options)
{
    if (!(options.eps > 0))
        throw InputError("the lattice's leaf edge must be > 0, got " + std::to_string(options.eps));
    SetVolume out;
    if (balls.empty())
        return out;
    SubdivisionOptions s;
    s.eps = options.eps;
    s.criterion = options.criterion;
    s.leaf = options.leaf;
    s.cellBudget = options.cellBudget;
    s.meter = options.meter;
    s.blocks = options.blocks;
    s.placement.rootGrid = kBlockLevels;
    s.certify = false;
    s.successiveDepths = false;
    const VolumeResult r = subdivisionVolume(Field(balls, kernel, threshold), s);
    out.volume = r.volume;
    out.cells = r.cells.visited;
    out.seconds = r.seconds;
    return out;
}

SetVolumeOptions chooseSetLattice(const std::vector<Ball>& frame0, const Kernel& kernel, double threshold,
                                  double relError, uint64_t cellBudget, double& estimatedError, WorkMeter* meter)
{
    SetVolumeOptions o;
    o.cellBudget = cellBudget;
    const Field field(frame0, kernel, threshold);
    ErrorControlOptions control;
    control.relError = relError;
    SubdivisionOptions s;
    s.cellBudget = cellBudget;
    s.meter = meter;
    const ControlledVolume c = refineToRelativeError(field, s, control);
    o.eps = exactLatticeEdge(c.result.leafEdge > 0 ? c.result.leafEdge : 1.0);
    estimatedError = c.estimate.volume > 0 ? c.estimate.estimatedError / c.estimate.volume : 0;
    return o;
}

} // namespace mv
