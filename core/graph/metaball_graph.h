#pragma once
#include "scene/scene.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace mv {

// The metaball graph (paper Sect. 4.1): one vertex per ball, an edge where Condition I holds, i.e. the
// influence regions overlap: the distance between the skeletons (centres, or capsules' segments) is below
// R_i + R_j; for two point balls |c_i - c_j| < R_i + R_j.
struct MetaballGraph {
    size_t balls = 0;
    std::vector<std::pair<uint32_t, uint32_t>> edges; // i < j, sorted
    std::vector<std::vector<uint32_t>> neighbours;    // sorted per ball
};

// Default ceiling on the edges a graph may store: 16 bytes each with the neighbour lists, so 160 MB, and
// about 200 MB printed as JSON. 25,000 coincident balls have 3.1e8 edges and are refused.
constexpr uint64_t kDefaultEdgeBudget = 10'000'000;

// Edges found through the spatial index: O(N * neighbours), never an O(N^2) scan. Throws BudgetRefused, naming
// the number of edges the scene has (or a lower bound when even counting them would take long), when they
// are more than edgeBudget; nothing past the budget is stored.
MetaballGraph buildMetaballGraph(const std::vector<Ball>& balls, uint64_t edgeBudget = kDefaultEdgeBudget);

// A partition of the balls into sets: each set sorted, sets ordered by their smallest index.
using Partition = std::vector<std::vector<uint32_t>>;

// The sets: the connected components of the graph, each the balls that may generate one isolated surface
// (or several, Fig. 4).
Partition connectedComponents(const MetaballGraph& graph);
// The same straight from the balls, storing no edge: memory O(N) however many spheres overlap.
Partition connectedComponents(const std::vector<Ball>& balls);

// setOf[i] = index of the set holding ball i.
std::vector<uint32_t> setIndex(const Partition& partition, size_t balls);

} // namespace mv
