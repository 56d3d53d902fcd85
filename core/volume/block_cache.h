#pragma once
#include "scene/scene.h"
#include "volume/compensated_sum.h"

#include <array>
#include <cstdint>
#include <mutex>
#include <unordered_map>

namespace mv {

// What one block of the subdivision (a cell at the cache's level, with everything below it) added to the
// volume's sums: enough to add it again without visiting it.
// A block holds at most 16^3 finest cells (kBlockLevels), so 32-bit counts hold its cells.
struct BlockSums {
    static constexpr int kLevels = 5; // kBlockLevels + 1: the block's own level and four below
    std::array<uint32_t, kLevels> inside{}, visited{}, split{}; // per level, from the block's own level down
    uint32_t levels = 0;                                        // how many of them the block has
    uint32_t cellsVisited = 0;
    uint32_t undetermined = 0;
    CompensatedSum fraction; // finest undetermined cells, in finest-cell units
};

// A block by everything its sums depend on: where it lies (its cell, the root's corner and depth, the lattice's
// edge) and the balls that meet it, in order, with their centre, R, q and axis. Two halves of 64 bits from
// unrelated mixes, so that a collision is out of reach.
struct BlockKey {
    uint64_t a = 0, b = 0;
    bool operator==(const BlockKey&) const = default;
};

// Builds a BlockKey from the block's place and its balls.
class BlockKeyBuilder {
public:
    void add(uint64_t bits);
    void add(double value);
    void add(const Ball& ball);
    BlockKey key() const { return {a_, b_}; }

private:
    uint64_t a_ = 0x243f6a8885a308d3ull, b_ = 0x13198a2e03707344ull;
};

// The blocks that repeated measurements of slowly changing fields share: an animation's sets from frame to
// frame, where most blocks meet only balls that did not change, and whose sums are then those of the last
// frame, bit for bit. Thread safe. Two generations: a block not looked up since the older one was dropped is
// forgotten, so the cache holds about the blocks of the last measurements and never more than 2 * capacity.
class BlockCache {
public:
    explicit BlockCache(size_t capacity = 100'000) : capacity_(capacity) {}

    bool find(const BlockKey& key, BlockSums& out);
    void store(const BlockKey& key, const BlockSums& sums);
    uint64_t hits() const;
    size_t size() const; // blocks held

private:
    struct Hash {
        size_t operator()(const BlockKey& k) const { return size_t(k.a); }
    };
    using Map = std::unordered_map<BlockKey, BlockSums, Hash>;

    mutable std::mutex mutex_;
    size_t capacity_;
    Map current_, previous_;
    uint64_t hits_ = 0;
};

} // namespace mv
