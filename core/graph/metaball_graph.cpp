#include "graph/metaball_graph.h"

#include "field/spatial_index.h"

#include <algorithm>
#include <numeric>

namespace mv {

MetaballGraph buildMetaballGraph(const std::vector<Ball>& balls)
{
    MetaballGraph g;
    g.balls = balls.size();
    g.neighbours.resize(balls.size());
    if (balls.empty())
        return g;
    const SpatialIndex index(balls);
    for (uint32_t i = 0; i < balls.size(); ++i) {
        const Ball& a = balls[i];
        // A ball j overlaps i only if j's sphere box meets i's sphere box.
        const Box box{a.center - Vec3::Constant(a.radius), a.center + Vec3::Constant(a.radius)};
        index.forEachInBox(box, [&](uint32_t j) {
            if (j <= i)
                return;
            const double reach = a.radius + balls[j].radius;
            if ((a.center - balls[j].center).squaredNorm() < reach * reach)
                g.edges.emplace_back(i, j);
        });
    }
    std::sort(g.edges.begin(), g.edges.end());
    for (const auto& [i, j] : g.edges) {
        g.neighbours[i].push_back(j);
        g.neighbours[j].push_back(i);
    }
    for (auto& n : g.neighbours)
        std::sort(n.begin(), n.end());
    return g;
}

Partition connectedComponents(const MetaballGraph& graph)
{
    Partition blocks;
    std::vector<char> seen(graph.balls, 0);
    std::vector<uint32_t> stack;
    for (uint32_t start = 0; start < graph.balls; ++start) {
        if (seen[start])
            continue;
        std::vector<uint32_t> block;
        seen[start] = 1;
        stack.push_back(start);
        while (!stack.empty()) {
            const uint32_t v = stack.back();
            stack.pop_back();
            block.push_back(v);
            for (uint32_t w : graph.neighbours[v])
                if (!seen[w]) {
                    seen[w] = 1;
                    stack.push_back(w);
                }
        }
        std::sort(block.begin(), block.end());
        blocks.push_back(std::move(block));
    }
    return blocks; // starts ascend, so blocks are ordered by their smallest index
}

std::vector<uint32_t> blockIndex(const Partition& partition, size_t balls)
{
    std::vector<uint32_t> blockOf(balls, 0);
    for (uint32_t b = 0; b < partition.size(); ++b)
        for (uint32_t i : partition[b])
            blockOf[i] = b;
    return blockOf;
}

} // namespace mv
