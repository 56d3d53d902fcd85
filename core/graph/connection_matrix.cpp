#include "graph/connection_matrix.h"

#include "error.h"

#include <string>

namespace mv {

namespace {

void checkDenseSize(const MetaballGraph& graph, const char* what)
{
    if (graph.balls > kMaxDenseBalls)
        throw InputError(std::string(what) + " is built for at most " + std::to_string(kMaxDenseBalls) +
                         " balls; this graph has " + std::to_string(graph.balls));
}

} // namespace

std::vector<std::vector<int>> adjacencyMatrix(const MetaballGraph& graph)
{
    checkDenseSize(graph, "the adjacency matrix");
    std::vector<std::vector<int>> a(graph.balls, std::vector<int>(graph.balls, 0));
    for (const auto& [i, j] : graph.edges)
        a[i][j] = a[j][i] = 1;
    return a;
}

BigMatrix connectionMatrix(const MetaballGraph& graph)
{
    checkDenseSize(graph, "the connection matrix");
    const size_t n = graph.balls;
    BigMatrix c(n, std::vector<BigInt>(n, 0));
    BigMatrix power(n, std::vector<BigInt>(n, 0)); // A^s, starting at s = 0
    for (size_t i = 0; i < n; ++i)
        power[i][i] = c[i][i] = 1;
    BigMatrix next(n, std::vector<BigInt>(n, 0));
    for (size_t s = 1; s < n; ++s) {
        // (A^s)_ij = sum over neighbours k of j of (A^(s-1))_ik.
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j) {
                BigInt sum = 0;
                for (uint32_t k : graph.neighbours[j])
                    sum += power[i][k];
                next[i][j] = std::move(sum);
            }
        std::swap(power, next);
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j)
                c[i][j] += power[i][j];
    }
    return c;
}

std::vector<uint32_t> setOrder(const Partition& partition)
{
    std::vector<uint32_t> order;
    for (const auto& set : partition)
        order.insert(order.end(), set.begin(), set.end());
    return order;
}

BigMatrix permuteSymmetric(const BigMatrix& m, const std::vector<uint32_t>& order)
{
    BigMatrix out(order.size(), std::vector<BigInt>(order.size()));
    for (size_t r = 0; r < order.size(); ++r)
        for (size_t c = 0; c < order.size(); ++c)
            out[r][c] = m[order[r]][order[c]];
    return out;
}

} // namespace mv
