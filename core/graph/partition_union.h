#pragma once
#include "graph/metaball_graph.h"

namespace mv {

// The union of two partitions of the same balls (paper Appendix): the finest partition coarser than both,
// i.e. the connected components of "same set in a or same set in b". Sets sorted, ordered by their
// smallest index. A union-find gives the same sets as the Appendix's repeated merging in O(n alpha(n)).
// Throws InputError when a or b names a ball >= balls.
Partition unionPartitions(const Partition& a, const Partition& b, size_t balls);

// True when every set of fine lies inside one set of coarse.
bool refines(const Partition& fine, const Partition& coarse, size_t balls);

} // namespace mv
