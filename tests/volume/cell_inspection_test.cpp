// The subdivision debugger's view of one cell: kept balls, enclosure, sampled range (Sect. 3.2).
#include "volume/cell_inspection.h"

#include "field/kernels.h"
#include "volume/octree_volume.h"

#include <gtest/gtest.h>

namespace mv {
namespace {

TEST(SampleFieldRange, OneBallBoxAroundTheCentreReachesQMinusT0)
{
    const Field field({Ball{Vec3::Zero(), 1.0, 1.0}}, murakamiKernel(), 0.25);
    const Box box{Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5)};
    const Range r = sampleFieldRange(field, box, 5); // odd: the centre is a lattice point
    EXPECT_DOUBLE_EQ(r.hi, 0.75);
    // The corners are at s^2 = 0.75: f = (1 - 0.75)^2 = 0.0625.
    EXPECT_DOUBLE_EQ(r.lo, 0.0625 - 0.25);
}

TEST(InspectCell, EnclosureContainsTheSampledRange)
{
    const Field field({Ball{Vec3(0, 0, 0), 1.2, 1.0}, Ball{Vec3(1, 0.3, 0), 1.0, 0.8}}, murakamiKernel(), 0.5);
    for (Criterion criterion : {Criterion::Tight, Criterion::Interval, Criterion::Range}) {
        for (double x = -1.0; x < 1.5; x += 0.37) {
            const Box box{Vec3(x, -0.2, -0.3), Vec3(x + 0.4, 0.25, 0.1)};
            const CellInspection c = inspectCell(field, box, criterion, 6);
            EXPECT_LE(c.enclosure.lo, c.sampled.lo + 1e-12);
            EXPECT_GE(c.enclosure.hi, c.sampled.hi - 1e-12);
            EXPECT_LE(c.sampled.lo, c.sampled.hi);
        }
    }
}

TEST(InspectCell, KeptBallsMatchTheRecordedOctree)
{
    const Field field({Ball{Vec3(0, 0, 0), 1.0, 1.0}, Ball{Vec3(1.5, 0, 0), 1.0, 1.0}, Ball{Vec3(0, 4, 0), 1.0, 1.0}},
                      murakamiKernel(), 0.25);
    SubdivisionOptions options;
    options.depth = 4;
    options.placement = paperPlacement();
    OctreeRecord record = recordOctree(field, options, 100000);
    ASSERT_FALSE(record.truncated);
    moveToScene(record);
    size_t checked = 0;
    for (const OctreeCell& cell : record.cells) {
        const CellInspection c = inspectCell(field, cell.box, Criterion::Tight, 2);
        EXPECT_EQ(c.balls.size(), cell.balls);
        if (cell.balls > 0) {
            EXPECT_EQ(c.state, cell.state);
            ++checked;
        }
    }
    EXPECT_GT(checked, 10u);
}

} // namespace
} // namespace mv
