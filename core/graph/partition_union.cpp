#include "graph/partition_union.h"

#include "error.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace mv {

namespace {

class DisjointSets {
public:
    explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }

    uint32_t find(uint32_t v)
    {
        while (parent_[v] != v) {
            parent_[v] = parent_[parent_[v]];
            v = parent_[v];
        }
        return v;
    }

    // The smaller root wins, so the result does not depend on the order of the joins.
    void join(uint32_t a, uint32_t b)
    {
        a = find(a);
        b = find(b);
        if (a == b)
            return;
        if (b < a)
            std::swap(a, b);
        parent_[b] = a;
    }

private:
    std::vector<uint32_t> parent_;
};

void joinSets(DisjointSets& sets, const Partition& p, size_t balls, const char* name)
{
    for (const auto& set : p)
        for (uint32_t v : set) {
            if (v >= balls)
                throw InputError(std::string("partition ") + name + ": ball " + std::to_string(v) +
                                 " is out of range (" + std::to_string(balls) + " balls)");
            sets.join(set.front(), v);
        }
}

} // namespace

Partition unionPartitions(const Partition& a, const Partition& b, size_t balls)
{
    DisjointSets sets(balls);
    joinSets(sets, a, balls, "a");
    joinSets(sets, b, balls, "b");
    std::vector<int64_t> setOfRoot(balls, -1);
    Partition out;
    for (uint32_t v = 0; v < balls; ++v) {
        const uint32_t r = sets.find(v);
        if (setOfRoot[r] < 0) {
            setOfRoot[r] = int64_t(out.size());
            out.emplace_back();
        }
        out[size_t(setOfRoot[r])].push_back(v);
    }
    return out; // v ascends, so each set is sorted and sets are ordered by their smallest index
}

bool refines(const Partition& fine, const Partition& coarse, size_t balls)
{
    const std::vector<uint32_t> setOf = setIndex(coarse, balls);
    for (const auto& set : fine)
        for (uint32_t v : set)
            if (setOf[v] != setOf[set.front()])
                return false;
    return true;
}

} // namespace mv
