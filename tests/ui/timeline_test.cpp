// The timeline under the 3D view: previous, play and pause, next, the frame number,
// a slider and the speed, visible in every mode of the window.
#include "ui_test_support.h"

#include "ui/panels/timeline.h"
#include "ui/window/main_window.h"
#include "ui/window/window_menus.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>

#include <gtest/gtest.h>

namespace mv::ui {
namespace {

TEST(Timeline, PlayingStepsThroughTheFramesAndWrapsAround)
{
    test::ensureApplication();
    Timeline timeline;
    timeline.setFrameCount(3);
    // The window shows each frame asked for, as MainWindow::setFrame does.
    QObject::connect(&timeline, &Timeline::frameRequested, &timeline, &Timeline::showFrame);
    QSignalSpy asked(&timeline, &Timeline::frameRequested);
    timeline.setPlaying(true);
    while (asked.size() < 4)
        ASSERT_TRUE(asked.wait(2000)) << "playing stopped after " << asked.size() << " frames";
    timeline.setPlaying(false);
    EXPECT_EQ(asked[0][0].toInt(), 1);
    EXPECT_EQ(asked[1][0].toInt(), 2);
    EXPECT_EQ(asked[2][0].toInt(), 0);
    EXPECT_EQ(asked[3][0].toInt(), 1);
    EXPECT_FALSE(timeline.playing());
    EXPECT_EQ(timeline.findChild<QAction*>("timelinePlay")->text(), "Play");
}

TEST(Timeline, FirstAndLastGoToTheEndsAndHomeAndEndPressThem)
{
    test::ensureApplication();
    Timeline timeline;
    timeline.setFrameCount(9);
    QObject::connect(&timeline, &Timeline::frameRequested, &timeline, &Timeline::showFrame);
    timeline.showFrame(4);
    auto* first = timeline.findChild<QAction*>("timelineFirst");
    auto* last = timeline.findChild<QAction*>("timelineLast");
    ASSERT_TRUE(first && last);
    last->trigger();
    EXPECT_EQ(timeline.findChild<QSpinBox*>("timelineFrame")->value(), 8);
    first->trigger();
    EXPECT_EQ(timeline.findChild<QSlider*>("timelineSlider")->value(), 0);
    EXPECT_EQ(first->shortcut(), QKeySequence(Qt::Key_Home));
    EXPECT_EQ(last->shortcut(), QKeySequence(Qt::Key_End));
}

TEST(Timeline, StepsStopAtTheEndsAndTheSpeedSetsTheRate)
{
    test::ensureApplication();
    Timeline timeline;
    timeline.setFrameCount(5);
    QObject::connect(&timeline, &Timeline::frameRequested, &timeline, &Timeline::showFrame);
    auto* next = timeline.findChild<QAction*>("timelineNext");
    auto* previous = timeline.findChild<QAction*>("timelinePrevious");
    ASSERT_TRUE(next && previous);
    for (int k = 0; k < 7; ++k)
        next->trigger();
    EXPECT_EQ(timeline.findChild<QSlider*>("timelineSlider")->value(), 4);
    EXPECT_EQ(timeline.findChild<QSpinBox*>("timelineFrame")->value(), 4);
    for (int k = 0; k < 7; ++k)
        previous->trigger();
    EXPECT_EQ(timeline.findChild<QSpinBox*>("timelineFrame")->value(), 0);

    auto* speed = timeline.findChild<QComboBox*>("timelineSpeed");
    ASSERT_NE(speed, nullptr);
    const double normal = timeline.framesPerSecond();
    speed->setCurrentIndex(speed->findText("2x"));
    EXPECT_DOUBLE_EQ(timeline.framesPerSecond(), 2 * normal);
    speed->setCurrentIndex(speed->findText("0.25x"));
    EXPECT_DOUBLE_EQ(timeline.framesPerSecond(), normal / 4);
}

// Whatever the mode, the timeline is shown inside the window: normal, lecture, full screen.
TEST(Timeline, IsPartOfTheWindowInEveryMode)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    ASSERT_TRUE(window.openScene(test::dataFile("fig3-animation.json")));
    window.resize(1100, 650);
    window.show();
    QApplication::processEvents();
    auto* timeline = window.findChild<Timeline*>("timeline");
    ASSERT_NE(timeline, nullptr);
    const auto inside = [&] {
        const QRect r(timeline->mapTo(&window, QPoint(0, 0)), timeline->size());
        return timeline->isVisible() && r.height() > 0 && window.rect().contains(r);
    };
    EXPECT_TRUE(inside()) << "normal";
    window.setLectureStep(2);
    QApplication::processEvents();
    EXPECT_TRUE(inside()) << "lecture";
    window.setLectureStep(0);
    window.findChild<QAction*>("fullScreen")->trigger();
    EXPECT_TRUE(test::waitUntil([&] { return window.isFullScreen(); }, 3000));
    EXPECT_TRUE(test::waitUntil(inside, 3000)) << "full screen";
    window.findChild<QAction*>("fullScreen")->trigger();
    EXPECT_TRUE(test::waitUntil([&] { return !window.isFullScreen(); }, 3000));
    // Setting a frame from the window moves the timeline with it.
    window.setFrame(4);
    EXPECT_EQ(timeline->findChild<QSlider*>("timelineSlider")->value(), 4);
    timeline->findChild<QSlider*>("timelineSlider")->setValue(6);
    EXPECT_EQ(window.frame(), 6);
}

// The standard shortcuts: Save As, Close, Full Screen.
TEST(WindowShortcuts, SaveAsCloseNewAndFullScreenAreThereOnce)
{
    test::ensureApplication();
    MainWindow window;
    EXPECT_EQ(window.findChild<QAction*>("saveAs")->shortcut(), QKeySequence("Ctrl+Shift+S"));
    EXPECT_EQ(window.findChild<QAction*>("close")->shortcut(), QKeySequence("Ctrl+W"));
    EXPECT_EQ(window.findChild<QAction*>("fullScreen")->shortcut(), QKeySequence("F11"));
    // No other action takes the same keys: Qt fires neither of two actions that share a shortcut.
    for (const char* keys : {"Ctrl+Shift+S", "Ctrl+W", "Ctrl+N", "F11", "Space", "Home", "End"}) {
        int holders = 0;
        for (QAction* a : window.findChildren<QAction*>())
            holders += a->shortcuts().contains(QKeySequence(keys));
        EXPECT_EQ(holders, 1) << keys;
    }
}

// Help > Mouse and keys lists every shortcut the window has (the layers' Ctrl+1..8 as one line).
TEST(WindowShortcuts, MouseAndKeysListsEveryShortcut)
{
    test::ensureApplication();
    MainWindow window;
    const QString help = mouseAndKeysText();
    int listed = 0;
    for (QAction* a : window.findChildren<QAction*>()) {
        if (a->shortcut().isEmpty() || a->objectName().startsWith("layer_"))
            continue;
        const QString keys = a->shortcut().toString(QKeySequence::PortableText);
        EXPECT_TRUE(help.contains(keys)) << keys.toStdString() << " (" << a->text().toStdString() << ")";
        ++listed;
    }
    EXPECT_GE(listed, 15);
    EXPECT_EQ(window.findChild<QAction*>("mouseAndKeys")->shortcut(), QKeySequence(Qt::Key_F1));
}

} // namespace
} // namespace mv::ui
