// The window on the screen it has: its frame and the timeline inside the
// screen in normal and lecture mode, and in lecture mode the 3D view over 60 % of the window with one panel
// beside it. ctest runs these on 1280 x 720 and 1920 x 1080 virtual screens with openbox decorating the
// window (tests/ui/on_screen.sh sets METAVOL_TEST_WM), and once more on the screen the other UI tests use.
#include "ui_test_support.h"

#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "ui/panels/volume_plot.h"

#include "ui/panels/criteria_view.h"
#include "ui/panels/timeline.h"
#include "ui/window/main_window.h"
#include "ui/window/screen_fit.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include <QVTKOpenGLNativeWidget.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <vector>

namespace mv::ui {
namespace {

std::string text(const QRect& r)
{
    return std::to_string(r.width()) + "x" + std::to_string(r.height()) + "+" + std::to_string(r.x()) + "+" +
           std::to_string(r.y());
}

class OnScreen : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::ensureApplication();
        QSettings().clear(); // a first start: the window fills the screen
        window = std::make_unique<MainWindow>();
        window->setQuietErrors(true);
        ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json")));
        window->show();
        if (qEnvironmentVariableIsSet("METAVOL_TEST_WM")) {
            // The window manager's frame is known once it has decorated the window; gui.cpp fits again then.
            ASSERT_TRUE(test::waitUntil([&] { return window->frameGeometry() != window->geometry(); }, 10000))
                << "no window manager decorated the window";
        }
        fitToScreen(*window, true);
        QApplication::processEvents();
    }
    void TearDown() override
    {
        window->setLectureStep(0);
        window->close();
    }

    // The frame and the timeline lie inside the screen's available area.
    bool onScreen(const char* mode)
    {
        const QRect screen = window->screen()->availableGeometry();
        const auto* timeline = window->findChild<Timeline*>("timeline");
        const QRect line(timeline->mapToGlobal(QPoint(0, 0)), timeline->size());
        const bool ok = screen.contains(window->frameGeometry()) && timeline->isVisible() && screen.contains(line);
        EXPECT_TRUE(ok) << mode << ": screen " << text(screen) << ", frame " << text(window->frameGeometry())
                        << ", timeline " << text(line);
        return ok;
    }
    // The 3D picture's share of the window's client area.
    double viewShare() const
    {
        const auto* vtk = window->findChild<QVTKOpenGLNativeWidget*>("viewVtk");
        return double(vtk->width()) * vtk->height() / (double(window->width()) * window->height());
    }
    std::set<std::string> shownDocks() const
    {
        std::set<std::string> shown;
        for (QDockWidget* d : window->findChildren<QDockWidget*>())
            if (d->isVisible())
                shown.insert(d->objectName().toStdString());
        return shown;
    }

    std::unique_ptr<MainWindow> window;
};

TEST_F(OnScreen, NormalModeFitsAndUsesTheScreen)
{
    onScreen("normal");
    const QRect screen = window->screen()->availableGeometry();
    EXPECT_GT(window->frameGeometry().width(), 0.9 * screen.width()); // a first start fills the screen
    EXPECT_GT(window->frameGeometry().height(), 0.9 * screen.height());
    EXPECT_GE(shownDocks().size(), 4u); // the balls share the plot's place, the matrices the sets'
}

// Leaving the lecture gives back the font and the toolbar as they were: no toolbar button is left behind the
// overflow arrow, the Preserve toggle least of all.
TEST_F(OnScreen, LeavingTheLectureRestoresTheFontAndTheToolbar)
{
    const QFont before = QApplication::font();
    QAction* preserve = window->findChild<QAction*>("preserve");
    ASSERT_NE(preserve, nullptr);
    const auto buttonShown = [&] {
        for (QToolBar* bar : window->findChildren<QToolBar*>())
            if (QWidget* button = bar->widgetForAction(preserve))
                return button->isVisible();
        return false;
    };
    ASSERT_TRUE(buttonShown());
    for (int step = 1; step <= 6; ++step)
        window->setLectureStep(step);
    window->setLectureStep(0);
    QApplication::processEvents();
    EXPECT_EQ(QApplication::font(), before);
    EXPECT_TRUE(buttonShown());
    onScreen("after the lecture");
}

// The criteria side by side (Ctrl+K) are three views wide: on a laptop's screen they are shrunk to fit.
TEST_F(OnScreen, TheCriteriaWindowFitsTheScreen)
{
    QWidget* criteria = window->showCriteria();
    ASSERT_NE(criteria, nullptr);
    if (qEnvironmentVariableIsSet("METAVOL_TEST_WM"))
        test::waitUntil([&] { return criteria->frameGeometry() != criteria->geometry(); }, 10000);
    QApplication::processEvents();
    const QRect screen = criteria->screen()->availableGeometry();
    EXPECT_TRUE(screen.contains(criteria->frameGeometry()))
        << "screen " << text(screen) << ", criteria window " << text(criteria->frameGeometry());
    criteria->close();
}

TEST_F(OnScreen, LectureModeGivesTheViewMostOfTheWindowWithTheStepsPanelBesideIt)
{
    const std::set<std::string> before = shownDocks();
    // The panel each step is about.
    const char* panels[] = {"balls", "components", "components", "matrices", "volume_plot", "volume_plot"};
    for (int step = 1; step <= 6; ++step) {
        window->setLectureStep(step);
        const std::set<std::string> only{panels[step - 1]};
        EXPECT_TRUE(test::waitUntil([&] { return shownDocks() == only && viewShare() >= 0.6; }, 3000))
            << "step " << step << ": view " << viewShare() * 100 << " % of the window, " << shownDocks().size()
            << " panels";
        EXPECT_TRUE(onScreen(("lecture step " + std::to_string(step)).c_str()));
    }
    window->setLectureStep(0);
    EXPECT_TRUE(test::waitUntil([&] { return shownDocks() == before; }, 3000)) << "the panels did not come back";
    EXPECT_TRUE(window->statusBar()->isVisible());
    onScreen("after lecture");
}

// Every figure of the status bar can be read whole on this screen, and each says what is true: V lies in its
// certified interval, which is at most the chosen width and holds the oracle's volume (a ray integration that
// shares no code with the engine); the mesh's figure carries its error; the drift is within the tolerance.
TEST_F(OnScreen, TheStatusBarsFiguresAreWholeAndTrue)
{
    ASSERT_TRUE(window->openScene(test::dataFile("drops-38.json")));
    ASSERT_TRUE(test::waitUntil([&] { return window->series() && !window->backgroundWorkRunning(); }, 60000));
    QApplication::processEvents();
    const QRect screen = window->screen()->availableGeometry();
    for (QLabel* label : window->statusBar()->findChildren<QLabel*>()) {
        if (!label->isVisible() || label->text().isEmpty())
            continue;
        const QRect shown(label->mapToGlobal(QPoint(0, 0)), label->size());
        EXPECT_GE(label->width(), label->minimumSizeHint().width()) << "cut: " << label->text().toStdString();
        EXPECT_TRUE(screen.contains(shown)) << "off screen: " << label->text().toStdString() << " at " << text(shown);
    }
    const CertifiedVolume& v = window->certifiedVolume();
    const QString volume = window->findChild<QLabel*>("statusVolume")->text();
    ASSERT_TRUE(v.certified) << v.stopReason << volume.toStdString();
    const std::vector<double> vlu = test::numbersIn(volume);
    ASSERT_EQ(vlu.size(), 3u) << volume.toStdString();
    EXPECT_NEAR(vlu[0], v.volume, 1e-5 * v.volume) << volume.toStdString();
    EXPECT_LE(vlu[1], vlu[0]) << volume.toStdString();
    EXPECT_LE(vlu[0], vlu[2]) << volume.toStdString();
    EXPECT_LE(v.halfWidth(), window->viewParameters().relError);
    const double truth = oracle::referenceVolume(oracle::oracleScene(window->scene(), 0), "drops-38");
    EXPECT_LE(v.lower, truth);
    EXPECT_GE(v.upper, truth);
    const QString mesh = window->findChild<QLabel*>("statusMesh")->text();
    if (!mesh.isEmpty()) {
        const std::vector<double> m = test::numbersIn(mesh);
        ASSERT_EQ(m.size(), 2u) << mesh.toStdString();
        EXPECT_LE(std::abs(m[0] - truth), m[1] * 1.01) << mesh.toStdString(); // the expected error covers it
    }
    const QString preserve = window->findChild<QLabel*>("statusPreserve")->text();
    const std::vector<double> td = test::numbersIn(preserve);
    ASSERT_EQ(td.size(), 2u) << preserve.toStdString();
    EXPECT_LE(std::abs(td[1]), window->scene().preserve.tolerance) << preserve.toStdString();
}

// The volume plot is tall enough to read on this screen, and its read-out gives the shown frame's figures.
TEST_F(OnScreen, TheVolumePlotIsTallEnoughToRead)
{
    ASSERT_TRUE(test::waitUntil([&] { return window->series() != nullptr; }, 60000));
    auto* plot = window->findChild<VolumePlot*>();
    ASSERT_NE(plot, nullptr);
    QApplication::processEvents();
    EXPECT_TRUE(plot->isVisible());
    EXPECT_GE(plot->height(), 200);
    const QString readout = window->findChild<QLabel*>("plotReadout")->text();
    EXPECT_TRUE(readout.contains("frame 0")) << readout.toStdString();
    EXPECT_GE(test::numbersIn(readout).size(), 4u) << readout.toStdString();
}

} // namespace
} // namespace mv::ui
