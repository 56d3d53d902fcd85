#pragma once
// What the subdivision (subdivision.cpp) sums over a subtree; not a public interface.
#include "volume/block_cache.h"
#include "volume/compensated_sum.h"
#include "volume/octree_volume.h"

#include <array>
#include <cstdint>

namespace mv::detail {

struct Sums {
    std::array<uint64_t, kMaxDepth + 1> insideAt{}, visitedAt{}, splitAt{};
    uint64_t visited = 0;
    uint64_t undetermined = 0;
    CompensatedSum fraction, certifiedLow, certifiedHigh; // finest undetermined cells, in finest-cell units
    // A run at depth d also gives the runs at d - k: the cells at level d - k that this run split are the
    // finest cells of that run, counted here in their own units (inside ones and leaf fractions).
    double coarseInside[kCoarseLevels + 1] = {};
    double coarseFraction[kCoarseLevels + 1] = {};
    uint64_t evaluations = 0;
    uint64_t ballTerms = 0;
    uint64_t reportedTerms = 0; // the part of ballTerms already added to the job's meter

    // What a block (a cell at `level` and its subtree) added, for a block cache.
    BlockSums block(int level, int depth) const
    {
        BlockSums b;
        b.levels = uint32_t(depth - level + 1);
        for (uint32_t l = 0; l < b.levels; ++l) {
            b.inside[l] = uint32_t(insideAt[size_t(level) + l]);
            b.visited[l] = uint32_t(visitedAt[size_t(level) + l]);
            b.split[l] = uint32_t(splitAt[size_t(level) + l]);
        }
        b.cellsVisited = uint32_t(visited);
        b.undetermined = uint32_t(undetermined);
        b.fraction = fraction;
        return b;
    }

    // A cached block at `level`: its cells and estimate as if visited; no work, so no evaluations or terms.
    void add(const BlockSums& b, int level)
    {
        for (uint32_t l = 0; l < b.levels; ++l) {
            insideAt[size_t(level) + l] += b.inside[l];
            visitedAt[size_t(level) + l] += b.visited[l];
            splitAt[size_t(level) + l] += b.split[l];
        }
        visited += b.cellsVisited;
        undetermined += b.undetermined;
        fraction.add(b.fraction);
    }

    void add(const Sums& o)
    {
        for (int l = 0; l <= kMaxDepth; ++l) {
            insideAt[size_t(l)] += o.insideAt[size_t(l)];
            visitedAt[size_t(l)] += o.visitedAt[size_t(l)];
            splitAt[size_t(l)] += o.splitAt[size_t(l)];
        }
        visited += o.visited;
        undetermined += o.undetermined;
        fraction.add(o.fraction);
        certifiedLow.add(o.certifiedLow);
        certifiedHigh.add(o.certifiedHigh);
        for (int k = 1; k <= kCoarseLevels; ++k) {
            coarseInside[k] += o.coarseInside[k];
            coarseFraction[k] += o.coarseFraction[k];
        }
        evaluations += o.evaluations;
        ballTerms += o.ballTerms;
        reportedTerms += o.reportedTerms;
    }
};

} // namespace mv::detail
