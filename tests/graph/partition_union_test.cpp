// Paper Appendix and Fig. 6: the union of the partitions of two successive frames.
#include "graph/partition_union.h"

#include "error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace mv {
namespace {

// The Appendix's pseudocode, literally: grow W_N by any set of either partition that meets it.
Partition appendixUnion(Partition previous, Partition current)
{
    Partition result;
    auto meets = [](const std::set<uint32_t>& w, const std::vector<uint32_t>& b) {
        return std::any_of(b.begin(), b.end(), [&](uint32_t v) { return w.count(v) > 0; });
    };
    while (!previous.empty()) {
        std::set<uint32_t> w(previous.front().begin(), previous.front().end());
        previous.erase(previous.begin());
        bool grew = true;
        while (grew) {
            grew = false;
            for (auto* p : {&current, &previous})
                for (auto it = p->begin(); it != p->end();) {
                    if (meets(w, *it)) {
                        w.insert(it->begin(), it->end());
                        it = p->erase(it);
                        grew = true;
                    } else {
                        ++it;
                    }
                }
        }
        result.emplace_back(w.begin(), w.end());
    }
    std::sort(result.begin(), result.end());
    return result;
}

// Fig. 6a, 0-based: {1,2,4},{3,5} with {1,2},{3,5},{4} gives {1,2,4},{3,5}.
TEST(PartitionUnion, Fig6a)
{
    EXPECT_EQ(unionPartitions({{0, 1, 3}, {2, 4}}, {{0, 1}, {2, 4}, {3}}, 5), (Partition{{0, 1, 3}, {2, 4}}));
}

// Fig. 6b: {1,2,4},{3,5} with {1,2},{3,4,5} gives {1,2,3,4,5}.
TEST(PartitionUnion, Fig6b)
{
    EXPECT_EQ(unionPartitions({{0, 1, 3}, {2, 4}}, {{0, 1}, {2, 3, 4}}, 5), (Partition{{0, 1, 2, 3, 4}}));
}

TEST(PartitionUnion, RandomPairsAgreeWithTheAppendix)
{
    std::mt19937 rng(2002);
    for (int trial = 0; trial < 300; ++trial) {
        const size_t n = 1 + rng() % 30;
        auto randomPartition = [&] {
            const size_t k = 1 + rng() % n;
            Partition p(k);
            for (uint32_t v = 0; v < n; ++v)
                p[rng() % k].push_back(v);
            p.erase(std::remove_if(p.begin(), p.end(), [](const auto& b) { return b.empty(); }), p.end());
            std::sort(p.begin(), p.end());
            return p;
        };
        const Partition a = randomPartition(), b = randomPartition();
        const Partition u = unionPartitions(a, b, n);
        EXPECT_EQ(u, appendixUnion(a, b));
        EXPECT_TRUE(refines(a, u, n));
        EXPECT_TRUE(refines(b, u, n));
        EXPECT_EQ(unionPartitions(b, a, n), u);
    }
}

TEST(PartitionUnion, RefusesBallsOutOfRange)
{
    EXPECT_THROW(unionPartitions({{0, 7}}, {{0}}, 3), InputError);
}

} // namespace
} // namespace mv
