#include "preserve/set_volume.h"

#include "error.h"
#include "field/field.h"

#include <cmath>

namespace mv {

SetVolume setVolume(const std::vector<Ball>& balls, const Kernel& kernel, double threshold,
                    const SetVolumeOptions& options)
{
    if (!(options.eps > 0))
        throw InputError("the lattice's leaf edge must be > 0, got " + std::to_string(options.eps));
    SetVolume out;
    if (balls.empty())
        return out;
    const Field field(balls, kernel, threshold);
    SubdivisionOptions s;
    s.eps = options.eps;
    s.criterion = options.criterion;
    s.leaf = options.leaf;
    s.cellBudget = options.cellBudget;
    const VolumeResult r = subdivisionVolume(field, s);
    const double f = std::ldexp(1.0, convergenceOrder(options.leaf));
    out.volume = std::isnan(r.coarser[0]) ? r.volume : r.volume + (r.volume - r.coarser[0]) / (f - 1);
    out.plainVolume = r.volume;
    out.cells = r.cells.visited;
    out.seconds = r.seconds;
    return out;
}

} // namespace mv
