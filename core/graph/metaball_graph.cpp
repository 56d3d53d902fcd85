#include "graph/metaball_graph.h"

#include "graph/overlap_search.h"

#include "error.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

namespace mv {

namespace {

// Counting the edges of a refused graph goes on to this multiple of the budget, then gives a lower bound:
// the count is O(edges) time, and a scene of a million coincident balls has 5e11.
constexpr uint64_t kCountPastBudget = 100;

[[noreturn]] void refuseEdges(uint64_t counted, bool complete, uint64_t budget)
{
    throw BudgetRefused("the metaball graph has " + std::string(complete ? "" : "more than ") +
                        std::to_string(counted) + " edges (overlapping influence spheres), past the edge budget of " +
                        std::to_string(budget) + " (--edge-budget); raise it to " +
                        (complete ? std::to_string(counted) : "more than that") +
                        " (about 16 bytes and a few nanoseconds per edge) or spread the balls apart");
}

} // namespace

MetaballGraph buildMetaballGraph(const std::vector<Ball>& balls, uint64_t edgeBudget)
{
    MetaballGraph g;
    g.balls = balls.size();
    if (balls.empty())
        return g;
    uint64_t counted = 0;
    const uint64_t countLimit = edgeBudget > UINT64_MAX / kCountPastBudget ? UINT64_MAX : edgeBudget * kCountPastBudget;
    forEachOverlap(balls, [&](uint32_t i, uint32_t j) {
        if (++counted <= edgeBudget)
            g.edges.emplace_back(i, j);
        return counted < countLimit;
    });
    if (counted > edgeBudget)
        refuseEdges(counted, counted < countLimit, edgeBudget);
    g.neighbours.resize(balls.size());
    std::sort(g.edges.begin(), g.edges.end());
    for (const auto& [i, j] : g.edges) {
        g.neighbours[i].push_back(j);
        g.neighbours[j].push_back(i);
    }
    for (auto& n : g.neighbours)
        std::sort(n.begin(), n.end());
    return g;
}

Partition connectedComponents(const std::vector<Ball>& balls)
{
    std::vector<uint32_t> parent(balls.size());
    std::iota(parent.begin(), parent.end(), 0u);
    const auto root = [&](uint32_t v) {
        while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
        return v;
    };
    if (!balls.empty()) {
        forEachOverlap(balls, [&](uint32_t i, uint32_t j) {
            const uint32_t a = root(i), b = root(j);
            if (a != b)
                parent[std::max(a, b)] = std::min(a, b);
            return true;
        });
    }
    std::vector<uint32_t> setOfRoot(balls.size(), UINT32_MAX);
    Partition sets;
    for (uint32_t v = 0; v < balls.size(); ++v) { // ascending, so sets come ordered by their smallest index
        uint32_t& b = setOfRoot[root(v)];
        if (b == UINT32_MAX) {
            b = uint32_t(sets.size());
            sets.emplace_back();
        }
        sets[b].push_back(v);
    }
    return sets;
}

Partition connectedComponents(const MetaballGraph& graph)
{
    Partition sets;
    std::vector<char> seen(graph.balls, 0);
    std::vector<uint32_t> stack;
    for (uint32_t start = 0; start < graph.balls; ++start) {
        if (seen[start])
            continue;
        std::vector<uint32_t> set;
        seen[start] = 1;
        stack.push_back(start);
        while (!stack.empty()) {
            const uint32_t v = stack.back();
            stack.pop_back();
            set.push_back(v);
            for (uint32_t w : graph.neighbours[v])
                if (!seen[w]) {
                    seen[w] = 1;
                    stack.push_back(w);
                }
        }
        std::sort(set.begin(), set.end());
        sets.push_back(std::move(set));
    }
    return sets; // starts ascend, so sets are ordered by their smallest index
}

std::vector<uint32_t> setIndex(const Partition& partition, size_t balls)
{
    std::vector<uint32_t> setOf(balls, 0);
    for (uint32_t b = 0; b < partition.size(); ++b)
        for (uint32_t i : partition[b])
            setOf[i] = b;
    return setOf;
}

} // namespace mv
