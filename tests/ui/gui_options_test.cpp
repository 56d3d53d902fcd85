// `metavol gui` options shape the window a person gets, not only a batch screenshot;
// batch runs read the user's settings but never write them.
#include "ui_test_support.h"

#include "ui/panels/matrices_panel.h"
#include "ui/panels/timeline.h"
#include "ui/view/layer.h"
#include "ui/window/gui.h"
#include "ui/window/lecture_mode.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QSettings>
#include <QSlider>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <gtest/gtest.h>

#include <functional>

namespace mv::ui {
namespace {

MainWindow* shownWindow()
{
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* window = qobject_cast<MainWindow*>(w); window && window->isVisible())
            return window;
    return nullptr;
}

// Runs the window as `metavol gui SCENE OPTIONS` does for a person (the event loop until it is closed) and
// hands it to check once it stands, then closes it as the user would.
void runAsUser(GuiOptions options, const std::function<void(MainWindow&)>& check)
{
    test::ensureApplication();
    options.scenePath = test::dataFile("fig3-animation.json").toStdString();
    bool checked = false;
    QTimer::singleShot(0, [&] {
        if (MainWindow* window = shownWindow()) {
            check(*window);
            checked = true;
        }
        for (QWidget* w : QApplication::topLevelWidgets())
            w->close();
    });
    EXPECT_EQ(runWindow(options), 0);
    EXPECT_TRUE(checked) << "no window was shown";
}

TEST(GuiOptions, FrameOpensOnThatFrame)
{
    GuiOptions o;
    o.frame = 7;
    runAsUser(o, [](MainWindow& w) {
        EXPECT_EQ(w.frame(), 7);
        EXPECT_EQ(w.snapshot().frame, 7);
        EXPECT_EQ(w.findChild<QSlider*>("timelineSlider")->value(), 7);
    });
}

TEST(GuiOptions, LayersAreTheOnesShown)
{
    GuiOptions o;
    o.layers = "octree,cube";
    runAsUser(o, [](MainWindow& w) {
        for (size_t i = 0; i < kLayerCount; ++i) {
            const Layer layer = Layer(i);
            const bool wanted = layer == Layer::Octree || layer == Layer::Cube;
            EXPECT_EQ(w.view().layers()[layer], wanted) << layerName(layer);
            EXPECT_EQ(w.findChild<QAction*>(QString("layer_") + layerName(layer))->isChecked(), wanted)
                << layerName(layer);
        }
    });
}

TEST(GuiOptions, LectureOpensAtThatStep)
{
    GuiOptions o;
    o.lectureStep = 4;
    runAsUser(o, [](MainWindow& w) {
        EXPECT_EQ(w.lectureStep(), 4);
        // Step 4 is about the weights: the matrices panel shows its weights tab.
        QTabWidget* tabs = w.findChild<MatricesPanel*>()->tabs();
        EXPECT_EQ(tabs->currentIndex(), tabs->count() - 1);
        EXPECT_FALSE(w.findChild<QDockWidget*>("matrices")->visibleRegion().isEmpty());
    });
}

TEST(GuiOptions, RaiseBringsThatPanelAndTabToTheFront)
{
    GuiOptions o;
    o.raiseDock = "matrices:2";
    runAsUser(o, [](MainWindow& w) {
        auto* dock = w.findChild<QDockWidget*>("matrices");
        EXPECT_TRUE(dock->isVisible());
        EXPECT_FALSE(dock->visibleRegion().isEmpty());
        EXPECT_FALSE(dock->isFloating()); // a person's window keeps its panels docked
        EXPECT_EQ(w.findChild<MatricesPanel*>()->tabs()->currentIndex(), 2);
    });
}

// The sets panel answers to its own word and to the dock name saved window layouts use.
TEST(GuiOptions, RaiseNamesTheSetsPanelEitherWay)
{
    for (const char* name : {"sets", "components"}) {
        GuiOptions o;
        o.raiseDock = name;
        runAsUser(o, [name](MainWindow& w) {
            auto* dock = w.findChild<QDockWidget*>("components");
            ASSERT_NE(dock, nullptr);
            EXPECT_FALSE(dock->visibleRegion().isEmpty()) << name;
            EXPECT_TRUE(w.findChild<QDockWidget*>("matrices")->visibleRegion().isEmpty()) << name;
        });
    }
}

TEST(GuiOptions, NoPreserveOpensWithPreservationOff)
{
    GuiOptions o;
    o.preserve = false;
    runAsUser(o, [](MainWindow& w) {
        EXPECT_FALSE(w.findChild<QAction*>("preserve")->isChecked());
        // Even once the series is computed, the frames show the keyframed balls.
        EXPECT_TRUE(test::waitUntil([&] { return w.series() != nullptr; }));
        w.setFrame(5);
        EXPECT_EQ(w.shownResult(), nullptr);
    });
    GuiOptions on; // and the default is on: the test above can fail
    runAsUser(on, [](MainWindow& w) { EXPECT_TRUE(w.findChild<QAction*>("preserve")->isChecked()); });
}

// A batch run (--screenshot of a floated panel, and one of the whole window) leaves the settings as they were: no
// window state, no recent files. A person's run writes both, so the test can fail.
TEST(GuiOptions, BatchRunsNeverWriteSettings)
{
    test::ensureApplication();
    QSettings().clear();
    QTemporaryDir dir;
    GuiOptions shot;
    shot.scenePath = test::dataFile("fig3-animation.json").toStdString();
    shot.screenshotPath = dir.filePath("shot.png").toStdString();
    shot.raiseDock = "matrices";
    EXPECT_EQ(runWindow(shot), 0);
    EXPECT_TRUE(QFileInfo::exists(dir.filePath("shot.png")));
    GuiOptions whole;
    whole.scenePath = test::dataFile("fig3-five-balls.json").toStdString();
    whole.screenshotPath = dir.filePath("whole.png").toStdString();
    EXPECT_EQ(runWindow(whole), 0);
    QSettings settings;
    settings.sync();
    EXPECT_TRUE(settings.allKeys().isEmpty()) << settings.allKeys().join(", ").toStdString();

    runAsUser(GuiOptions{}, [](MainWindow&) {});
    settings.sync();
    EXPECT_TRUE(settings.contains("window/state"));
    EXPECT_EQ(settings.value("recentFiles").toStringList().size(), 1);
}

} // namespace
} // namespace mv::ui
