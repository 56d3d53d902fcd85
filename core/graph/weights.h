#pragma once
#include "enum_names.h"
#include "graph/metaball_graph.h"

#include <vector>

namespace mv {

// How a set's volume-compensation duty is shared among its balls (paper Sect. 4.2).
enum class WeightScheme {
    Equal, // global preservation (Fig. 7): every ball of the set the same weight
    Walks, // the paper's G = sum_s c_s A^s: d_j = sum over moving i of g_ij, walk counts
    Hops,  // d_j = c_h, h = the BFS distance from j to the nearest moving ball: the prose's 4 : 4 : 2 : 1 exactly
};

template <>
struct EnumNames<WeightScheme> {
    static constexpr std::array names = {std::pair{WeightScheme::Walks, "walks"}, std::pair{WeightScheme::Hops, "hops"},
                                         std::pair{WeightScheme::Equal, "equal"}};
};

struct WeightOptions {
    WeightScheme scheme = WeightScheme::Walks;
    std::vector<double> coefficients{4, 4, 2, 1}; // c_0, c_1, ...; the rest are 0 (Walks and Hops)
};

// The weights w_j = d_j / sum d of the balls of one set (set: sorted ball ids; their neighbours in graph
// must lie in the set, as for a set of one frame's partition or of a union of partitions). moving[i] != 0
// marks a ball whose centre changed; a set with no moving ball treats all its balls as moving. Aligned with
// set; they sum to 1 unless every duty is 0 (an empty result is all zeros).
// Walks never forms a power of A: each step is one sparse product v <- A v over the neighbour lists, and v
// and the running sum d are rescaled as they go, so long walks on large sets cannot overflow.
std::vector<double> weightsOfSet(const MetaballGraph& graph, const std::vector<uint32_t>& set,
                                 const std::vector<char>& moving, const WeightOptions& options);

// BFS distance within the set from the nearest moving ball; -1 where none is reachable.
std::vector<int> hopDistances(const MetaballGraph& graph, const std::vector<uint32_t>& set,
                              const std::vector<char>& moving);

} // namespace mv
