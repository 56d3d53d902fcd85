// Sect. 3's subdivision reusing the blocks of earlier passes (SubdivisionOptions::blocks): the animation's sets
// are measured again every frame, and only the blocks near changed balls are visited again. The volume must be
// the one a pass without the cache gives, bit for bit, whatever changed.
#include "test_support.h"

#include "volume/block_cache.h"
#include "volume/octree_volume.h"

#include <gtest/gtest.h>

namespace mv {
namespace {

SubdivisionOptions setMeasure(BlockCache* blocks)
{
    SubdivisionOptions o;
    o.eps = 0.05;
    o.certify = false;
    o.successiveDepths = false;
    o.placement.rootGrid = kBlockLevels;
    o.blocks = blocks;
    return o;
}

double freshVolume(const std::vector<Ball>& balls, const Scene& scene)
{
    return subdivisionVolume(Field(balls, kernelByName(scene.kernel), scene.threshold), setMeasure(nullptr)).volume;
}

TEST(BlockCacheSect3, ReusedBlocksGiveTheVolumeOfAFreshPassBitForBit)
{
    const Scene scene = test::loadData("drops-38.json");
    std::vector<Ball> balls = scene.ballsAtFrame(20);
    BlockCache blocks;
    const auto cached = [&](const std::vector<Ball>& b) {
        return subdivisionVolume(Field(b, kernelByName(scene.kernel), scene.threshold), setMeasure(&blocks));
    };
    const VolumeResult cold = cached(balls);
    EXPECT_EQ(cold.volume, freshVolume(balls, scene));
    EXPECT_EQ(blocks.hits(), 0u);

    const VolumeResult warm = cached(balls); // nothing changed: every block comes from the cache
    EXPECT_EQ(warm.volume, cold.volume);
    EXPECT_EQ(warm.cells.visited, cold.cells.visited);
    EXPECT_GT(blocks.hits(), 0u);
    EXPECT_LT(warm.evaluations, cold.evaluations / 10);

    balls[5].center += Vec3(0.13, -0.07, 0.02); // one ball moved: only the blocks it meets are visited again
    const uint64_t hitsBefore = blocks.hits();
    const VolumeResult moved = cached(balls);
    EXPECT_EQ(moved.volume, freshVolume(balls, scene));
    EXPECT_GT(blocks.hits(), hitsBefore);
    EXPECT_LT(moved.evaluations, cold.evaluations / 2);

    for (Ball& b : balls) { // every R and q scaled, as a mu of global preservation does: nothing is reused
        b.radius *= 1.001;
        b.density *= 1.001;
    }
    EXPECT_EQ(cached(balls).volume, freshVolume(balls, scene));
}

TEST(BlockCacheSect3, TheKeyTellsEveryParameterOfABallApart)
{
    const Ball ball{Vec3(0.5, -1, 2), 1.5, 0.75, Vec3(0, 0, 0.25)};
    const auto keyOf = [](const Ball& b) {
        BlockKeyBuilder k;
        k.add(uint64_t(7));
        k.add(b);
        return k.key();
    };
    const BlockKey base = keyOf(ball);
    EXPECT_EQ(keyOf(ball), base);
    for (int change = 0; change < 8; ++change) {
        Ball b = ball;
        if (change < 3)
            b.center[change] = std::nextafter(b.center[change], 10.0);
        else if (change == 3)
            b.radius = std::nextafter(b.radius, 10.0);
        else if (change == 4)
            b.density = std::nextafter(b.density, 10.0);
        else
            b.axis[change - 5] = std::nextafter(b.axis[change - 5], 10.0);
        const BlockKey k = keyOf(b);
        EXPECT_NE(k.a, base.a) << "change " << change;
        EXPECT_NE(k.b, base.b) << "change " << change;
    }
}

} // namespace
} // namespace mv
