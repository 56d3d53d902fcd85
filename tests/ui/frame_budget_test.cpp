// A frame of the window on a work budget: each part that passes its share, or that Cancel stops, is
// left out and named, the frame is still drawn with its root cube, and the computation runs off the GUI thread.
#include "ui_test_support.h"

#include "error.h"
#include "scene/scene_io.h"
#include "ui/frame/compute_snapshot.h"
#include "ui/frame/frame_job.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"

#include <gtest/gtest.h>

namespace mv::ui {
namespace {

Scene bundled(const char* name)
{
    return readScene(test::dataFile(name).toStdString());
}

Scene coincident(int balls)
{
    Scene scene;
    for (int i = 0; i < balls; ++i)
        scene.balls.push_back({Vec3(0, 0, 0), 1.0, 1.0});
    return scene;
}

ViewParameters everything()
{
    ViewParameters p;
    p.recordOctree = true;
    p.surface = true;
    p.relError = 0; // one pass, as a preview measures
    return p;
}

TEST(FrameBudget, APartPastItsShareIsLeftOutAndNamedWithTheRootCubeKept)
{
    FrameBudget work(200'000);
    const FrameSnapshot s = computeSnapshot(coincident(300), 0, everything(), nullptr, &work);
    EXPECT_NE(s.notice.find("octree cells not drawn: past the window's frame budget"), std::string::npos) << s.notice;
    EXPECT_NE(s.notice.find("volume not computed: past the window's frame budget"), std::string::npos) << s.notice;
    EXPECT_FALSE(s.volumeKnown);
    EXPECT_NE(s.notice.find("isosurface not drawn"), std::string::npos) << s.notice;
    EXPECT_FALSE(s.hasSurface);
    EXPECT_GT(s.octreeRoot.size().minCoeff(), 0); // the outline and the camera still have their cube
    EXPECT_EQ(s.sets.size(), 1u);
    // Each part kept to its own share: the picture passed it by at most what two threads sum between reports
    // to the meter (2^21 terms each).
    EXPECT_LT(work.picture.terms(), work.picture.budget() + 3 * (1u << 21));
}

TEST(FrameBudget, WithinTheBudgetTheFrameIsWholeAndTheSameAsUnmetered)
{
    const Scene scene = bundled("fig3-five-balls.json");
    FrameBudget work;
    const FrameSnapshot metered = computeSnapshot(scene, 0, everything(), nullptr, &work);
    const FrameSnapshot plain = computeSnapshot(scene, 0, everything());
    EXPECT_TRUE(metered.notice.empty()) << metered.notice;
    EXPECT_TRUE(metered.volumeKnown);
    EXPECT_EQ(metered.volume.volume, plain.volume.volume);
    EXPECT_EQ(metered.octree.cells.size(), plain.octree.cells.size());
    EXPECT_GT(work.volume.terms(), 0u);
}

TEST(FrameBudget, CancelStopsEveryPartAndSaysSo)
{
    FrameBudget work;
    work.requestStop();
    const FrameSnapshot s = computeSnapshot(coincident(50), 0, everything(), nullptr, &work);
    EXPECT_NE(s.notice.find("octree cells not drawn: stopped by Cancel"), std::string::npos) << s.notice;
    EXPECT_NE(s.notice.find("volume not computed: stopped by Cancel"), std::string::npos) << s.notice;
    EXPECT_FALSE(s.volumeKnown);
}

// The job computes on another thread and hands back what computeSnapshot gives; errors come back as thrown.
TEST(FrameBudget, TheJobReturnsTheSnapshotAndItsErrors)
{
    test::ensureApplication();
    FrameJob job(nullptr);
    const Scene scene = bundled("fig3-five-balls.json");
    const FrameSnapshot s = job.run(scene, 0, everything(), nullptr);
    EXPECT_FALSE(job.running());
    EXPECT_EQ(s.volume.volume, computeSnapshot(scene, 0, everything()).volume.volume);
    Scene bad = scene;
    bad.kernel = "no-such-kernel";
    EXPECT_THROW(job.run(bad, 0, everything(), nullptr), InputError);
    EXPECT_FALSE(job.running());
}

} // namespace
} // namespace mv::ui
