#pragma once
// The octree traversal behind subdivisionVolume and recordOctree (octree_volume.h); not a public interface.
#include "volume/octree_volume.h"
#include "volume/rounding_bound.h"

namespace mv::detail {

// Runs the subdivision of the field in the lattice of options.placement. With a record, it runs on one
// thread and appends each cell it looks at (up to maxCells; past that it stops and marks the record).
VolumeResult subdivide(const Field& field, const SubdivisionOptions& options, OctreeRecord* record, size_t maxCells);

} // namespace mv::detail
