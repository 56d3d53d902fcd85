// Big scenes stay interactive: balls drawn as instanced glyphs and picked by the
// mouse's ray; a cheaper picture while a ball is dragged, which the window names, and the full frame after.
#include "ui_test_support.h"

#include "number_text.h"
#include "ui/panels/timeline.h"
#include "ui/panels/view_widget.h"
#include "ui/view/layer.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QUndoStack>

#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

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

// A centre is what a user aims at: a click a few pixels off it picks it, the centre nearest the eye wins
// inside the surface and the influence spheres, and the handle on the picked ball is large enough to take.
TEST(BigScenes, AClickNearACentreInsideTheLiquidPicksItAndItsHandleCanBeTaken)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    window.resize(1280, 720);
    window.show();
    ASSERT_TRUE(window.openScene(test::dataFile("drops-38.json")));
    window.setLayer(Layer::Surface, true);
    window.setLayer(Layer::Influence, true);
    window.view().render();
    vtkRenderer* renderer = window.view().renderer();
    for (int ball : {0, 7, 20, 37}) {
        const Vec3 c = window.snapshot().balls[size_t(ball)].center;
        renderer->SetWorldPoint(c.x(), c.y(), c.z(), 1.0);
        renderer->WorldToDisplay();
        const double* d = renderer->GetDisplayPoint();
        const int picked = window.view().pickBall(int(d[0]) + 5, int(d[1]) - 3);
        ASSERT_GE(picked, 0) << "ball " << ball;
        // Another centre may lie as near on screen; the one picked is then no farther from the eye.
        if (picked != ball) {
            const Vec3 p = window.snapshot().balls[size_t(picked)].center;
            renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
            renderer->WorldToDisplay();
            EXPECT_LE(renderer->GetDisplayPoint()[2], d[2]) << "ball " << ball << " picked " << picked;
        }
    }
    window.selectBall(3);
    auto* view = window.findChild<ViewWidget*>();
    ASSERT_NE(view, nullptr);
    const Vec3 c = window.snapshot().balls[3].center;
    EXPECT_GE(2 * view->handleRadius() / window.view().worldPerPixel(c), 16.0);
    window.undoStack()->setClean();
}

// fig3-animation open, its preserved series and its certified volume computed, and the status bar's fields found.
class PreviewTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::ensureApplication();
        window = std::make_unique<MainWindow>();
        window->setQuietErrors(true);
        window->show();
        ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json")));
        ASSERT_TRUE(test::waitUntil([&] { return window->series() != nullptr && !window->backgroundWorkRunning(); }));
        volume = window->findChild<QLabel*>("statusVolume");
        ASSERT_NE(volume, nullptr);
        preserve = window->findChild<QLabel*>("statusPreserve");
        ASSERT_NE(preserve, nullptr);
    }
    void TearDown() override
    {
        if (window)
            window->undoStack()->setClean();
    }

    std::unique_ptr<MainWindow> window;
    QLabel* volume = nullptr;
    QLabel* preserve = nullptr;
};

TEST_F(PreviewTest, ADragShowsACheaperPictureAndSaysSoThenTheFullFrame)
{
    ASSERT_TRUE(window->certifiedVolume().done);
    EXPECT_TRUE(volume->text().contains("(certified)")) << volume->text().toStdString();
    ASSERT_NE(window->shownResult(), nullptr);
    const double targetBefore = window->shownResult()->totalTarget;
    const double tau = window->scene().preserve.tolerance;
    const size_t cells = window->snapshot().octree.cells.size();
    const Vec3 start = window->snapshot().balls[0].center;
    window->beginDrag();
    window->moveBall(0, start + Vec3(0.1, 0, 0.05));
    // The re-solve has just measured the frame's sets: their total is the preview's volume, marked as one,
    // and the drift is against the target measured on the same (preview) lattice.
    EXPECT_FALSE(window->snapshot().volumeKnown);
    ASSERT_NE(window->shownResult(), nullptr);
    const QString shown = volume->text();
    EXPECT_TRUE(shown.startsWith(QString::fromUtf8("V \u2248 ") +
                                 QString::fromStdString(human(window->shownResult()->totalVolume))))
        << shown.toStdString();
    EXPECT_TRUE(shown.contains("preview")) << shown.toStdString();
    EXPECT_TRUE(preserve->text().contains("preview lattice")) << preserve->text().toStdString();
    EXPECT_FALSE(preserve->text().contains("target")) << preserve->text().toStdString();
    EXPECT_EQ(window->snapshot().octree.cells.size(), 1u); // no octree layer shown: its cells wait for the release
    EXPECT_FALSE(window->snapshot().cgalVolume.has_value());
    window->endDrag();
    EXPECT_FALSE(volume->text().contains("preview")) << volume->text().toStdString();
    EXPECT_GT(window->snapshot().octree.cells.size(), cells / 2);
    if (window->findChild<QAction*>("layer_surface")->isChecked())
        EXPECT_TRUE(window->snapshot().cgalVolume.has_value());
    // After the release the target is the series' again, the drift from it is within the tolerance, and the
    // certified interval of V holds the target to within that tolerance.
    const std::vector<double> kept = test::numbersIn(preserve->text());
    ASSERT_EQ(kept.size(), 2u) << preserve->text().toStdString();
    EXPECT_NEAR(kept[0], targetBefore, tau * targetBefore) << preserve->text().toStdString();
    EXPECT_LE(std::abs(kept[1]), tau) << preserve->text().toStdString();
    ASSERT_TRUE(test::waitUntil([&] { return window->certifiedVolume().done; }));
    const CertifiedVolume& v = window->certifiedVolume();
    EXPECT_TRUE(v.certified);
    EXPECT_TRUE(volume->text().contains("(certified)")) << volume->text().toStdString();
    EXPECT_GE(kept[0] * (1 + tau), v.lower);
    EXPECT_LE(kept[0] * (1 - tau), v.upper);
}

// Playback takes the same cheaper picture while it runs, and the full frame when it stops.
TEST_F(PreviewTest, PlaybackPreviewsWhileItRunsAndShowsTheFullFrameWhenItStops)
{
    auto* timeline = window->findChild<Timeline*>("timeline");
    QSignalSpy frames(timeline, &Timeline::frameRequested);
    timeline->setPlaying(true);
    ASSERT_TRUE(frames.wait(3000));
    EXPECT_TRUE(volume->text().contains("preview")) << volume->text().toStdString();
    timeline->setPlaying(false);
    EXPECT_FALSE(volume->text().contains("preview")) << volume->text().toStdString();
    ASSERT_TRUE(test::waitUntil([&] { return window->certifiedVolume().done; }));
    EXPECT_TRUE(volume->text().contains("(certified)")) << volume->text().toStdString();
    EXPECT_GT(window->frame(), 0);
}

} // namespace
} // namespace mv::ui
