// Big scenes stay interactive: balls drawn as instanced glyphs and picked by the
// mouse's ray; a cheaper picture while a ball is dragged, which the window names, and the full frame after.
#include "ui_test_support.h"

#include "number_text.h"
#include "ui/panels/timeline.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QUndoStack>

#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <memory>

namespace mv::ui {
namespace {

TEST(BigScenes, AClickOnABallsCentrePicksThatBall)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    window.resize(1100, 700);
    window.show();
    ASSERT_TRUE(window.openScene(test::dataFile("fig3-five-balls.json")));
    window.view().render();
    vtkRenderer* renderer = window.view().renderer();
    for (int ball = 0; ball < 5; ++ball) {
        const Vec3 c = window.snapshot().balls[size_t(ball)].center;
        renderer->SetWorldPoint(c.x(), c.y(), c.z(), 1.0);
        renderer->WorldToDisplay();
        const double* d = renderer->GetDisplayPoint();
        EXPECT_EQ(window.view().pickBall(int(d[0]), int(d[1])), ball);
    }
    EXPECT_EQ(window.view().pickBall(2, 2), -1); // the corner: nothing there
}

// fig3-animation open, its preserved series computed, and the status bar's preview label found.
class PreviewTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::ensureApplication();
        window = std::make_unique<MainWindow>();
        window->setQuietErrors(true);
        window->show();
        ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json")));
        ASSERT_TRUE(test::waitUntil([&] { return window->series() != nullptr; }));
        preview = window->findChild<QLabel*>("statusPreview");
        ASSERT_NE(preview, nullptr);
        volume = window->findChild<QLabel*>("statusVolume");
        ASSERT_NE(volume, nullptr);
    }
    void TearDown() override
    {
        if (window)
            window->undoStack()->setClean();
    }

    std::unique_ptr<MainWindow> window;
    QLabel* preview = nullptr;
    QLabel* volume = nullptr;
};

TEST_F(PreviewTest, ADragShowsACheaperPictureAndSaysSoThenTheFullFrame)
{
    EXPECT_FALSE(preview->isVisible());
    EXPECT_TRUE(window->snapshot().volume.certified);
    const size_t cells = window->snapshot().octree.cells.size();
    const Vec3 start = window->snapshot().balls[0].center;
    window->beginDrag();
    window->moveBall(0, start + Vec3(0.1, 0, 0.05));
    EXPECT_TRUE(preview->isVisible());
    EXPECT_FALSE(window->snapshot().volume.certified);
    // The re-solve has just measured the frame's sets: their total is the frame's volume until the release.
    EXPECT_FALSE(window->snapshot().volumeKnown);
    ASSERT_NE(window->shownResult(), nullptr);
    const QString shown = volume->text();
    EXPECT_TRUE(shown.startsWith("V = " + QString::fromStdString(human(window->shownResult()->totalVolume))))
        << shown.toStdString();
    EXPECT_TRUE(shown.contains("solver")) << shown.toStdString();
    EXPECT_EQ(window->snapshot().octree.cells.size(), 1u); // no octree layer shown: its cells wait for the release
    EXPECT_FALSE(window->snapshot().cgalVolume.has_value());
    window->endDrag();
    EXPECT_FALSE(preview->isVisible());
    EXPECT_TRUE(window->snapshot().volume.certified);
    EXPECT_TRUE(window->snapshot().volumeKnown);
    EXPECT_FALSE(volume->text().contains("solver")) << volume->text().toStdString();
    EXPECT_GT(window->snapshot().octree.cells.size(), cells / 2);
    if (window->findChild<QAction*>("layer_surface")->isChecked())
        EXPECT_TRUE(window->snapshot().cgalVolume.has_value());
}

// Playback takes the same cheaper picture while it runs, and the full frame when it stops.
TEST_F(PreviewTest, PlaybackPreviewsWhileItRunsAndShowsTheFullFrameWhenItStops)
{
    auto* timeline = window->findChild<Timeline*>("timeline");
    QSignalSpy frames(timeline, &Timeline::frameRequested);
    timeline->setPlaying(true);
    ASSERT_TRUE(frames.wait(3000));
    EXPECT_TRUE(preview->isVisible());
    EXPECT_FALSE(window->snapshot().volume.certified);
    timeline->setPlaying(false);
    EXPECT_FALSE(preview->isVisible());
    EXPECT_TRUE(window->snapshot().volume.certified);
    EXPECT_GT(window->frame(), 0);
}

} // namespace
} // namespace mv::ui
