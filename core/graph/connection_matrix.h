#pragma once
#include "graph/metaball_graph.h"

#include <boost/multiprecision/cpp_int.hpp>

#include <cstdint>
#include <vector>

namespace mv {

// Exact integers: entries of C grow like (degree + 1)^(n - 1), past any machine word for n around 30.
using BigInt = boost::multiprecision::cpp_int;
using BigMatrix = std::vector<std::vector<BigInt>>;

// Largest graph for which the dense matrices are built (display and tests, paper Sect. 4.1).
constexpr size_t kMaxDenseBalls = 64;

// A = [a_ij], a_ij = 1 where Condition I holds. Throws InputError past kMaxDenseBalls.
std::vector<std::vector<int>> adjacencyMatrix(const MetaballGraph& graph);

// C = I + A + A^2 + ... + A^(n-1) (Sect. 4.1): c_ij > 0 iff i and j lie in one connected set. Each power is
// one sparse product with the neighbour lists, O(n^2 * edges) in all. Throws InputError past kMaxDenseBalls.
BigMatrix connectionMatrix(const MetaballGraph& graph);

// The order that lists the sets one after another (sets in their order, balls ascending within each);
// permuting rows and columns of C by it gives the block-diagonal form of Sect. 4.1, one block per set.
std::vector<uint32_t> setOrder(const Partition& partition);

// m[order[r]][order[c]] at (r, c).
BigMatrix permuteSymmetric(const BigMatrix& m, const std::vector<uint32_t>& order);

} // namespace mv
