// Paper Sect. 2 Step 4 and Sect. 3: the volume the solver measures per set, on one lattice for a whole animation.
#include "preserve/set_volume.h"

#include "error.h"
#include "field/kernels.h"
#include "graph/metaball_graph.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace mv {
namespace {

std::vector<Ball> gather(const std::vector<Ball>& balls, const std::vector<uint32_t>& ids)
{
    std::vector<Ball> out;
    for (uint32_t i : ids)
        out.push_back(balls[i]);
    return out;
}

// Sets do not share influence, so the volume of the whole scene is the sum of its sets' volumes, even though
// each set is subdivided from its own root cube: the cells are those of one lattice.
TEST(SetVolume, SetsAddUpToTheWholeScene)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const Kernel& k = murakamiKernel();
    const SetVolumeOptions o{0.03};
    const Partition sets = connectedComponents(buildMetaballGraph(scene.balls));
    ASSERT_EQ(sets.size(), 2u);
    const double whole = volumeOfSet(scene.balls, k, scene.threshold, o).volume;
    const double parts = volumeOfSet(gather(scene.balls, sets[0]), k, scene.threshold, o).volume +
                         volumeOfSet(gather(scene.balls, sets[1]), k, scene.threshold, o).volume;
    EXPECT_NEAR(whole, parts, 1e-12 * whole);
}

// A set that did not change gives the same volume to the bit, however the other balls moved.
TEST(SetVolume, UnchangedSetGivesTheSameVolume)
{
    const Scene scene = test::loadData("fig3-animation.json");
    const Kernel& k = murakamiKernel();
    const SetVolumeOptions o{0.05};
    const double first = volumeOfSet(gather(scene.ballsAtFrame(0), {2, 4}), k, scene.threshold, o).volume;
    for (int frame : {5, 12, 24})
        EXPECT_EQ(volumeOfSet(gather(scene.ballsAtFrame(frame), {2, 4}), k, scene.threshold, o).volume, first);
}

// One ball on a fine lattice is close to its exact sphere (docs/method.md), wherever it sits on the lattice.
TEST(SetVolume, OneBallIsNearTheExactSphere)
{
    const Kernel& k = murakamiKernel();
    const double exact = test::singleBallVolume(k, 1.0, 1.0, 0.25);
    for (double x : {0.0, 0.013, -3.31})
        EXPECT_NEAR(volumeOfSet({Ball{Vec3(x, 0.5, 7.7), 1.0, 1.0}}, k, 0.25, SetVolumeOptions{0.02}).volume, exact,
                    1e-3 * exact);
}

TEST(SetVolume, RefusesANonPositiveLeafEdge)
{
    EXPECT_THROW(volumeOfSet({Ball{}}, murakamiKernel(), 0.25, SetVolumeOptions{0.0}), InputError);
}

} // namespace
} // namespace mv
