#pragma once
#include "scene/scene.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace mv {

// The metaball graph (paper Sect. 4.1): one vertex per ball, an edge where Condition I holds, i.e. the
// influence spheres overlap, |c_i - c_j| < R_i + R_j.
struct MetaballGraph {
    size_t balls = 0;
    std::vector<std::pair<uint32_t, uint32_t>> edges; // i < j, sorted
    std::vector<std::vector<uint32_t>> neighbours;    // sorted per ball
};

// Edges found through the spatial index: O(N * neighbours), never an O(N^2) scan.
MetaballGraph buildMetaballGraph(const std::vector<Ball>& balls);

// A partition of the balls into blocks (sets): each block sorted, blocks ordered by their smallest index.
using Partition = std::vector<std::vector<uint32_t>>;

// Connected components: the sets of balls that may generate one isolated surface (or several, Fig. 4).
Partition connectedComponents(const MetaballGraph& graph);

// blockOf[i] = index of the block holding ball i.
std::vector<uint32_t> blockIndex(const Partition& partition, size_t balls);

} // namespace mv
