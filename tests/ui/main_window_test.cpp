// The window: it opens on the default scene, each layer toggles, undo restores the scene exactly,
// open then save round-trips the file, a bad file leaves the scene untouched.
#include "ui_test_support.h"

#include "test_support.h"

#include "scene/scene_io.h"
#include "ui/frame/series_worker.h"
#include "ui/frame/view_parameters.h"
#include "ui/panels/balls_panel.h"
#include "ui/panels/criteria_view.h"
#include "ui/panels/octree_panel.h"
#include "ui/panels/parameters_panel.h"
#include "ui/panels/volume_plot.h"
#include "ui/view/layer.h"
#include "ui/view/scene_view.h"
#include "ui/window/export_controller.h"
#include "ui/window/lecture_mode.h"
#include "ui/window/main_window.h"
#include "ui/window/screen_fit.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QMouseEvent>
#include <QScreen>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QUrl>

#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mv::ui {
namespace {

class MainWindowTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::ensureApplication();
        window = std::make_unique<MainWindow>();
        window->setQuietErrors(true);
        window->resize(1000, 700);
        window->show();
        QApplication::processEvents();
    }
    void TearDown() override
    {
        window->undoStack()->setClean();
        window->close();
        window.reset();
    }
    QImage viewImage()
    {
        const QString path = dir.filePath("view.png");
        EXPECT_TRUE(window->exports().viewScreenshotTo(path)) << window->lastError().toStdString();
        return QImage(path);
    }
    // The window's parts as a user finds them: by their object names.
    template <class T>
    T* find(const QString& name)
    {
        T* found = window->findChild<T*>(name);
        EXPECT_NE(found, nullptr) << name.toStdString();
        return found;
    }
    QAction* layerAction(Layer layer) { return find<QAction>(QString("layer_") + layerName(layer)); }
    BallsPanel* ballsPanel() { return find<BallsPanel>("ballsPanel"); }
    OctreePanel* octreePanel() { return find<OctreePanel>("octreePanel"); }
    VolumePlot* volumePlot() { return find<VolumePlot>("volume_plotPanel"); }
    ParametersPanel* parametersPanel() { return find<ParametersPanel>("parametersPanel"); }
    std::unique_ptr<MainWindow> window;
    QTemporaryDir dir;
};

std::string fileText(const QString& path)
{
    std::ifstream in(path.toStdString(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The octree depth, criterion, leaf rule and volume width are the scene's: set in the window they are an
// undoable edit saved in the file, a scene without them opens with the defaults, and the frames are not
// computed again for them.
TEST_F(MainWindowTest, TheSubdivisionSettingsAreTheScenesAndSavedInIt)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    const ViewParameters defaults;
    EXPECT_EQ(window->viewParameters().subdivision.depth, defaults.subdivision.depth);
    ViewParameters p = window->viewParameters();
    p.subdivision.depth = 4;
    p.subdivision.criterion = Criterion::Range;
    emit find<ParametersPanel>("parametersPanel")->viewParametersChanged(p);
    ASSERT_TRUE(window->scene().window.has_value());
    EXPECT_EQ(window->scene().window->octreeDepth, 4);
    EXPECT_EQ(window->scene().window->criterion, "range");
    EXPECT_EQ(window->undoStack()->count(), 1);
    window->undoStack()->undo();
    EXPECT_FALSE(window->scene().window.has_value());
    EXPECT_EQ(window->viewParameters().subdivision.depth, defaults.subdivision.depth);
    window->undoStack()->redo();
    EXPECT_EQ(window->viewParameters().subdivision.depth, 4);
    QTemporaryDir dir;
    const QString path = dir.filePath("settings.json");
    ASSERT_TRUE(window->saveSceneAs(path)) << window->lastError().toStdString();
    ASSERT_TRUE(window->openScene(test::dataFile("drops-38.json")));
    EXPECT_EQ(window->viewParameters().subdivision.depth, defaults.subdivision.depth);
    EXPECT_EQ(window->viewParameters().subdivision.criterion, defaults.subdivision.criterion);
    ASSERT_TRUE(window->openScene(path));
    EXPECT_EQ(window->viewParameters().subdivision.depth, 4);
    EXPECT_EQ(window->viewParameters().subdivision.criterion, Criterion::Range);
}

TEST_F(MainWindowTest, OpensOnTheDefaultScene)
{
    ASSERT_TRUE(window->openScene(test::dataFile("default.json"))) << window->lastError().toStdString();
    EXPECT_EQ(window->snapshot().balls.size(), 38u);
    EXPECT_EQ(window->snapshot().sets.size(), 1u);
    ASSERT_TRUE(test::waitUntil([&] { return window->certifiedVolume().done; }));
    const CertifiedVolume& v = window->certifiedVolume();
    EXPECT_TRUE(v.certified) << v.stopReason;
    EXPECT_LE(v.lower, v.volume);
    EXPECT_LE(v.volume, v.upper);
    EXPECT_LE(v.halfWidth(), window->viewParameters().relError);
    EXPECT_EQ(ballsPanel()->table()->rowCount(), 38);
    EXPECT_TRUE(window->windowTitle().contains("default.json"));
    // Something is drawn: the picture is not one flat colour.
    const QImage image = viewImage();
    ASSERT_FALSE(image.isNull());
    const QRgb corner = image.pixel(image.width() / 2, image.height() / 2);
    bool varied = false;
    for (int y = 0; y < image.height() && !varied; y += 7)
        for (int x = 0; x < image.width() && !varied; x += 7)
            varied = std::abs(qGray(image.pixel(x, y)) - qGray(corner)) > 40;
    EXPECT_TRUE(varied);
}

// Every panel fits a 1280 x 720 projector beside the view (the window's minimum size, the docks' summed, is
// within it), a first start fills the screen it has without passing it, and the first picture shows the
// liquid, not the influence spheres.
TEST_F(MainWindowTest, FitsA1280x720ScreenAndOpensOnTheLiquid)
{
    ASSERT_TRUE(window->openScene(test::dataFile("default.json")));
    const QSize least = window->minimumSizeHint();
    EXPECT_LE(least.width(), 1280 - 8);
    EXPECT_LE(least.height(), 720 - 32);
    fitToScreen(*window, false);
    QApplication::processEvents();
    const QRect available = window->screen()->availableGeometry();
    EXPECT_TRUE(available.contains(window->frameGeometry()))
        << window->frameGeometry().width() << " x " << window->frameGeometry().height();
    EXPECT_GT(window->width(), available.width() / 2); // it uses the screen
    EXPECT_FALSE(window->view().layers()[Layer::Influence]);
    if (layerAction(Layer::Surface)->isEnabled())
        EXPECT_TRUE(window->view().layers()[Layer::Surface]);
}

TEST_F(MainWindowTest, EachLayerTogglesTheViewAndThePicture)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    for (size_t i = 0; i < kLayerCount; ++i) {
        const Layer layer = Layer(i);
        QAction* action = layerAction(layer);
        if (!action->isEnabled())
            continue; // a build without the mesh module has no isosurface layer
        const bool before = window->view().layers()[layer];
        const QImage a = viewImage();
        action->trigger();
        EXPECT_EQ(window->view().layers()[layer], !before) << layerName(layer);
        const QImage b = viewImage();
        EXPECT_GT(test::differingFraction(a, b, 8), 0.0002) << layerName(layer) << " did not change the picture";
        action->trigger();
        EXPECT_EQ(window->view().layers()[layer], before) << layerName(layer);
    }
}

TEST_F(MainWindowTest, UndoRestoresTheSceneExactly)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    const std::string original = sceneToJson(window->scene());
    // An edit through the table, as a user types it.
    QTableWidget* table = ballsPanel()->table();
    table->item(1, BallsPanel::Radius)->setText("1.37");
    EXPECT_DOUBLE_EQ(window->scene().balls[1].radius, 1.37);
    // A drag: many moves, one undo step.
    for (int k = 1; k <= 5; ++k)
        window->moveBall(2, Vec3(0.1 * k, 4.0, 0.05 * k));
    EXPECT_NE(sceneToJson(window->scene()), original);
    EXPECT_EQ(window->undoStack()->count(), 2);
    EXPECT_TRUE(window->isWindowModified());
    const std::string edited = sceneToJson(window->scene());
    window->undoStack()->undo();
    window->undoStack()->undo();
    EXPECT_EQ(sceneToJson(window->scene()), original);
    EXPECT_DOUBLE_EQ(window->snapshot().balls[1].radius, 1.0);
    EXPECT_FALSE(window->isWindowModified());
    window->undoStack()->redo();
    window->undoStack()->redo();
    EXPECT_EQ(sceneToJson(window->scene()), edited);
}

TEST_F(MainWindowTest, RefusesABadValueInTheTable)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    ballsPanel()->table()->item(0, BallsPanel::Radius)->setText("-2");
    ballsPanel()->table()->item(0, BallsPanel::Density)->setText("abc");
    EXPECT_DOUBLE_EQ(window->scene().balls[0].radius, 1.0);
    EXPECT_DOUBLE_EQ(window->scene().balls[0].density, 1.0);
    EXPECT_EQ(window->undoStack()->count(), 0);
    EXPECT_EQ(ballsPanel()->table()->item(0, BallsPanel::Radius)->text(), "1");
}

TEST_F(MainWindowTest, OpenThenSaveRoundTripsTheFile)
{
    for (const char* name : {"drops-38.json", "fig3-five-balls.json"}) {
        const QString source = test::dataFile(name);
        ASSERT_TRUE(window->openScene(source));
        const QString copy = dir.filePath(QString("copy-") + name);
        ASSERT_TRUE(window->saveSceneAs(copy)) << window->lastError().toStdString();
        EXPECT_EQ(sceneToJson(readScene(copy.toStdString())), sceneToJson(readScene(source.toStdString()))) << name;
        // Saving what was read writes the same bytes as the writer does for the file's scene.
        EXPECT_EQ(fileText(copy), sceneToJson(readScene(source.toStdString()))) << name;
        EXPECT_FALSE(window->isWindowModified());
    }
}

TEST_F(MainWindowTest, ABadFileIsReportedAndLeavesTheSceneUntouched)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    const std::string before = sceneToJson(window->scene());
    const QString bad = dir.filePath("bad.json");
    {
        std::ofstream out(bad.toStdString());
        out << R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25,
                   "balls": [{"center": [0, 0, 0], "radius": -1, "density": 1}]})";
    }
    EXPECT_FALSE(window->openScene(bad));
    EXPECT_TRUE(window->lastError().contains("balls[0].radius")) << window->lastError().toStdString();
    EXPECT_FALSE(window->openScene(dir.filePath("missing.json")));
    EXPECT_EQ(sceneToJson(window->scene()), before);
    EXPECT_TRUE(window->scenePath().endsWith("fig3-five-balls.json"));
    EXPECT_EQ(window->snapshot().balls.size(), 5u);
}

// Work budgets: 4,500 coincident balls have 10.1 million overlapping pairs, past the graph's edge budget. The
// frame is still drawn, with its one set found without edges, and the status bar says what was left out.
TEST_F(MainWindowTest, AGraphPastTheEdgeBudgetLeavesOutTheEdgesAndSaysSo)
{
    const QString path = dir.filePath("coincident.json");
    {
        std::ofstream out(path.toStdString());
        out << R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25, "balls": [)";
        for (int i = 0; i < 4500; ++i)
            out << (i ? "," : "") << R"({"center": [0, 0, 0], "radius": 1, "density": 1})";
        out << "]}";
    }
    window->setLayer(Layer::Surface, false);
    window->setPreserve(false);
    ASSERT_TRUE(window->openScene(path)) << window->lastError().toStdString();
    EXPECT_EQ(window->snapshot().balls.size(), 4500u);
    EXPECT_EQ(window->snapshot().sets.size(), 1u);
    EXPECT_TRUE(window->snapshot().graph.edges.empty());
    EXPECT_NE(window->snapshot().notice.find("past the edge budget"), std::string::npos) << window->snapshot().notice;
    auto* notice = find<QLabel>("statusNotice");
    EXPECT_FALSE(notice->isHidden());
    EXPECT_TRUE(notice->text().contains("graph edges not drawn")) << notice->text().toStdString();
    EXPECT_TRUE(notice->toolTip().contains("--edge-budget")) << notice->toolTip().toStdString();
    // Its volume is certified in the background, within the command line's budget, and the field says how far
    // that has come while the window stays live.
    const QString volume = find<QLabel>("statusVolume")->text();
    EXPECT_TRUE(volume.contains("certif") || volume.contains("refining") || volume.contains("not computed"))
        << volume.toStdString();
}

// Work budgets: the window's preservation runs on a work budget like the command line's. Past it the worker
// fails with the budget's message (the window shows it) instead of running on.
TEST(SeriesWorkerBudget, PastTheTermBudgetTheRunFailsNamingIt)
{
    test::ensureApplication();
    SeriesWorker worker;
    QString message;
    bool finished = false;
    QObject::connect(&worker, &SeriesWorker::failed, [&](const QString& m) { message = m; });
    QObject::connect(&worker, &SeriesWorker::finished, [&] { finished = true; });
    const Scene scene = readScene(test::dataFile("fig3-animation.json").toStdString());
    worker.start(scene, preserveOptionsFor(scene, ViewParameters{}), 100000);
    ASSERT_TRUE(test::waitUntil([&] { return !message.isEmpty() || finished; }));
    EXPECT_FALSE(finished);
    EXPECT_TRUE(message.contains("work budget of 100000")) << message.toStdString();
    EXPECT_TRUE(message.contains("--term-budget")) << message.toStdString();
}

TEST_F(MainWindowTest, SaveToAnUnwritablePlaceIsReported)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    EXPECT_FALSE(window->saveSceneAs(dir.filePath("no/such/dir/scene.json")));
    EXPECT_FALSE(window->lastError().isEmpty());
    EXPECT_TRUE(window->scenePath().endsWith("fig3-five-balls.json"));
}

} // namespace
} // namespace mv::ui

namespace mv::ui {
namespace {

// Waits for the preserved frames of the current scene (the worker thread), at most 20 s.
bool waitForSeries(MainWindow& window)
{
    return test::waitUntil([&] { return window.series() && !window.seriesWorker()->running(); });
}

TEST_F(MainWindowTest, DraggingABallReSolvesItsSetAndChangesTheVolumePlot)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json"))) << window->lastError().toStdString();
    ASSERT_TRUE(waitForSeries(*window));
    const int frame = std::min(5, window->scene().animation.frames - 1);
    window->setFrame(frame);
    ASSERT_NE(window->shownResult(), nullptr);
    const auto before = volumePlot()->lines();
    ASSERT_GE(before.size(), 3u);
    EXPECT_EQ(before[0].y.size(), size_t(window->scene().animation.frames));

    const int ball = 0;
    const Vec3 start = window->snapshot().balls[ball].center;
    window->beginDrag();
    for (int k = 1; k <= 4; ++k)
        window->moveBall(ball, start + Vec3(0.08 * k, 0.0, 0.05 * k));
    const FrameResult* r = window->shownResult();
    ASSERT_NE(r, nullptr);
    EXPECT_TRUE(r->balls[ball].moving);
    EXPECT_TRUE((r->balls[ball].ball.center - (start + Vec3(0.32, 0, 0.2))).norm() < 1e-9);
    const double tolerance = window->scene().preserve.tolerance;
    const SetResult& set = r->sets[r->balls[ball].set];
    EXPECT_TRUE(set.solved);
    EXPECT_LE(std::abs(set.relativeError()), tolerance * 1.0001)
        << "target " << set.target << " reached " << set.volume;
    window->endDrag();
    EXPECT_EQ(window->undoStack()->count(), 1);

    // The series restarts after a short pause and replaces the plot.
    test::waitUntil([&] { return volumePlot()->lines().size() >= 2 && volumePlot()->lines()[1].y != before[1].y; });
    const auto after = volumePlot()->lines();
    ASSERT_GE(after.size(), 3u);
    EXPECT_NE(after[1].y, before[1].y) << "the reached volume did not change";
    EXPECT_NE(after[2].y, before[2].y) << "the unpreserved volume did not change";
}

} // namespace
} // namespace mv::ui

namespace mv::ui {
namespace {

unsigned long long visitedIn(const std::string& caption)
{
    const size_t colon = caption.find(": ");
    return colon == std::string::npos ? 0 : std::stoull(caption.substr(colon + 2));
}

// The subdivision debugger: a Ctrl+click on the view picks the cell drawn under the mouse (its box, projected,
// holds the click) and the octree panel describes it; a finest undetermined cell shows its leaf estimate.
TEST_F(MainWindowTest, CtrlClickPicksTheCellUnderTheMouseAndShowsItsLeafEstimate)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    window->setLayer(Layer::Octree, true);
    const FrameSnapshot& snapshot = window->snapshot();
    int deepest = 0, leaf = -1;
    for (size_t k = 0; k < snapshot.octree.cells.size(); ++k)
        deepest = std::max(deepest, snapshot.octree.cells[k].level);
    for (size_t k = 0; k < snapshot.octree.cells.size() && leaf < 0; ++k) {
        const OctreeCell& c = snapshot.octree.cells[k];
        if (c.level == deepest && c.state == CellState::Undetermined && !c.split)
            leaf = int(k);
    }
    ASSERT_GE(leaf, 0);
    octreePanel()->setDepthLimit(deepest);
    QApplication::processEvents();
    window->view().render();

    vtkRenderer* renderer = window->view().renderer();
    const auto toDisplay = [&](const Vec3& p) {
        renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
        renderer->WorldToDisplay();
        const double* d = renderer->GetDisplayPoint();
        return QPointF(d[0], d[1]);
    };
    const QPointF target = toDisplay(snapshot.octree.cells[size_t(leaf)].box.center());
    QWidget* widget = find<QVTKOpenGLNativeWidget>("viewVtk");
    const double ratio = widget->devicePixelRatioF();
    const QPoint at(int(std::lround(target.x() / ratio)), int(std::lround(widget->height() - 1 - target.y() / ratio)));
    QMouseEvent press(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
    QMouseEvent release(QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, Qt::ControlModifier);
    QApplication::sendEvent(widget, &press);
    QApplication::sendEvent(widget, &release);
    QApplication::processEvents();

    const QString text = octreePanel()->cellText();
    ASSERT_TRUE(text.startsWith("<b>cell ")) << text.toStdString();
    const int picked = text.mid(8, text.indexOf("</b>") - 8).toInt();
    ASSERT_GE(picked, 0);
    ASSERT_LT(size_t(picked), snapshot.octree.cells.size());
    const Box& box = snapshot.octree.cells[size_t(picked)].box;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
        const QPointF p = toDisplay(Vec3(corner & 1 ? box.hi.x() : box.lo.x(), corner & 2 ? box.hi.y() : box.lo.y(),
                                         corner & 4 ? box.hi.z() : box.lo.z()));
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    const double slack = 2 * ratio; // the click lands on whole pixels
    EXPECT_GE(target.x(), x0 - slack);
    EXPECT_LE(target.x(), x1 + slack);
    EXPECT_GE(target.y(), y0 - slack);
    EXPECT_LE(target.y(), y1 + slack);

    window->selectCell(leaf);
    const QString leafText = octreePanel()->cellText();
    EXPECT_NE(leafText.indexOf("leaf estimate (quadratic rule)"), -1) << leafText.toStdString();
}

TEST_F(MainWindowTest, CriteriaSideBySideShowTheTightTestVisitingFewestCells)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    CriteriaView* criteria = window->showCriteria();
    ASSERT_NE(criteria, nullptr);
    const auto& captions = criteria->captions();
    EXPECT_NE(captions[0].find("range"), std::string::npos);
    EXPECT_NE(captions[2].find("tight"), std::string::npos);
    const auto range = visitedIn(captions[0]), interval = visitedIn(captions[1]), tight = visitedIn(captions[2]);
    EXPECT_GT(tight, 0u);
    EXPECT_LT(tight, interval); // Sect. 3.2's ranges cut more than natural intervals (Sect. 3.1) ...
    EXPECT_LT(interval, range); // ... which cut more than the influence-sphere test of Fig. 2
    criteria->close();
}

} // namespace
} // namespace mv::ui

namespace mv::ui {
namespace {

TEST_F(MainWindowTest, LectureModeWalksTheSixStepsAndLeavesTheViewAsItWas)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json")));
    ASSERT_TRUE(waitForSeries(*window));
    window->setFrame(6);
    const LayerSet before = window->view().layers();
    const char* names[] = {"Step 1", "Step 2", "Step 3", "Step 4", "Step 5", "Step 6"};
    for (int step = 1; step <= LectureMode::kSteps; ++step) {
        const QString caption = window->setLectureStep(step);
        EXPECT_TRUE(caption.startsWith(names[step - 1])) << caption.toStdString();
    }
    // The last step extracts the surface (when the mesh module is built).
    EXPECT_EQ(window->view().layers()[Layer::Surface], layerAction(Layer::Surface)->isEnabled());
    EXPECT_EQ(window->snapshot().hasSurface, layerAction(Layer::Surface)->isEnabled());
    window->setLectureStep(0);
    EXPECT_EQ(window->view().layers().on, before.on);
}

} // namespace
} // namespace mv::ui

namespace mv::ui {
namespace {

// A scene file dropped on the window opens; a drop of two files, or of something else, opens nothing.
TEST_F(MainWindowTest, ASceneFileDroppedOnTheWindowOpens)
{
    ASSERT_TRUE(window->openScene(test::dataFile("sheet-38.json")));
    const auto drop = [&](const QList<QUrl>& urls) {
        QMimeData data;
        data.setUrls(urls);
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        enter.ignore();
        QApplication::sendEvent(window.get(), &enter);
        if (enter.isAccepted()) {
            QDropEvent event(QPointF(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(window.get(), &event);
        }
        return enter.isAccepted();
    };
    const QUrl five = QUrl::fromLocalFile(test::dataFile("fig3-five-balls.json"));
    EXPECT_FALSE(drop({five, QUrl::fromLocalFile(test::dataFile("drops-38.json"))}));
    EXPECT_FALSE(drop({QUrl("https://example.org/scene.json")}));
    EXPECT_TRUE(window->windowTitle().startsWith("sheet-38.json")) << window->windowTitle().toStdString();
    EXPECT_TRUE(drop({five}));
    EXPECT_EQ(window->scene().balls.size(), 5u);
    EXPECT_TRUE(window->windowTitle().startsWith("fig3-five-balls.json")) << window->windowTitle().toStdString();
}

// File > Close (Ctrl+W) closes the scene, not the application; File > New gives the same untitled scene.
TEST_F(MainWindowTest, CloseLeavesTheWindowWithAnUntitledScene)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json")));
    ASSERT_GT(window->scene().balls.size(), 0u);
    window->findChild<QAction*>("close")->trigger();
    QApplication::processEvents();
    EXPECT_TRUE(window->isVisible());
    EXPECT_TRUE(window->scene().balls.empty());
    EXPECT_TRUE(window->windowTitle().startsWith("untitled")) << window->windowTitle().toStdString();
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-five-balls.json")));
    window->findChild<QAction*>("new")->trigger();
    QApplication::processEvents();
    EXPECT_TRUE(window->scene().balls.empty());
    EXPECT_EQ(window->findChild<QAction*>("new")->shortcut(), QKeySequence(QKeySequence::New));
}

// The Export menu: the frame's mesh, the ParaView time series and the animate tables, from the window's series.
TEST_F(MainWindowTest, ExportsTheMeshTheTimeSeriesAndTheTables)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json"))) << window->lastError().toStdString();
    ASSERT_TRUE(waitForSeries(*window));
    window->setFrame(2);
    ASSERT_TRUE(window->exports().meshTo(dir.filePath("frame.ply"))) << window->lastError().toStdString();
    EXPECT_GT(QFileInfo(dir.filePath("frame.ply")).size(), 1000);

    ASSERT_TRUE(window->exports().csvTo(dir.filePath("sets.csv"), dir.filePath("balls.csv")))
        << window->lastError().toStdString();
    const std::string sets = fileText(dir.filePath("sets.csv"));
    EXPECT_EQ(sets.rfind("frame,set,balls,target,volume,rel_error,mu,evaluations,seconds\n", 0), 0u);
    const std::string balls = fileText(dir.filePath("balls.csv"));
    EXPECT_EQ(std::count(balls.begin(), balls.end(), '\n'),
              1 + long(window->scene().animation.frames) * long(window->scene().balls.size()));
    // Each table alone: the file named and no other.
    ASSERT_TRUE(window->exports().csvTo(dir.filePath("only-sets.csv"), QString()));
    EXPECT_EQ(fileText(dir.filePath("only-sets.csv")), sets);
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("only-sets-balls.csv")));
    const QStringList before = QDir(dir.path()).entryList(QDir::Files);
    ASSERT_TRUE(window->exports().csvTo(QString(), dir.filePath("only-balls.csv")));
    EXPECT_EQ(fileText(dir.filePath("only-balls.csv")), balls);
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files).size(), before.size() + 1);

    const QString series = dir.filePath("series");
    ASSERT_TRUE(window->exports().seriesTo(series)) << window->lastError().toStdString();
    EXPECT_TRUE(QFileInfo(series + "/metavol.pvd").exists());
    EXPECT_TRUE(QFileInfo(series + "/frame_0000.vtp").exists());
    const std::string pvd = fileText(series + "/metavol.pvd");
    size_t datasets = 0;
    for (size_t at = pvd.find("<DataSet "); at != std::string::npos; at = pvd.find("<DataSet ", at + 1))
        ++datasets;
    EXPECT_EQ(datasets, size_t(window->scene().animation.frames));
    // Each frame's row has its enclosure (subdivision_lower, subdivision_upper), as animate --export writes it.
    std::stringstream volumes(fileText(series + "/volumes.csv"));
    std::string row;
    std::getline(volumes, row);
    while (std::getline(volumes, row)) {
        const std::vector<std::string> cells = mv::test::csvFields(row);
        ASSERT_GE(cells.size(), 5u) << row;
        ASSERT_FALSE(cells[3].empty() || cells[4].empty()) << row;
        EXPECT_LE(std::stod(cells[3]), std::stod(cells[2])) << row;
        EXPECT_GE(std::stod(cells[4]), std::stod(cells[2])) << row;
    }

    // An unwritable place is reported and writes nothing.
    EXPECT_FALSE(window->exports().csvTo("/nonexistent-dir/sets.csv", "/nonexistent-dir/balls.csv"));
    EXPECT_FALSE(window->lastError().isEmpty());
}

} // namespace
} // namespace mv::ui

namespace mv::ui {
namespace {

// The parameters panel's preservation choices apply live: mode, coefficients and tolerance are undoable scene
// edits, weights and control re-run the series with the new options.
TEST_F(MainWindowTest, PreservationParametersApplyLive)
{
    ASSERT_TRUE(window->openScene(test::dataFile("fig3-animation.json"))) << window->lastError().toStdString();
    ASSERT_TRUE(waitForSeries(*window));
    ParametersPanel* panel = parametersPanel();

    panel->modeBox()->setCurrentIndex(panel->modeBox()->findData(int(PreserveMode::Local)));
    panel->coefficientsEdit()->setText("4, 4, 2, 0.2");
    emit panel->coefficientsEdit()->editingFinished();
    EXPECT_EQ(window->scene().preserve.mode, PreserveMode::Local);
    EXPECT_EQ(window->scene().preserve.coefficients, (std::vector<double>{4, 4, 2, 0.2}));
    // The worker's thread may end before its result reaches the window: wait for the result itself.
    auto seriesHas = [&](auto predicate) {
        return test::waitUntil([&] { return window->series() && predicate(*window->series()); });
    };
    EXPECT_TRUE(seriesHas([](const FrameSeries& s) { return s.options.mode == PreserveMode::Local; }));

    panel->controlBox()->setCurrentIndex(panel->controlBox()->findData(int(Control::Q)));
    EXPECT_TRUE(seriesHas([](const FrameSeries& s) { return s.options.solver.control == Control::Q; }));

    // A bad list is not used: the scene keeps its coefficients.
    panel->coefficientsEdit()->setText("0, 1");
    emit panel->coefficientsEdit()->editingFinished();
    EXPECT_EQ(window->scene().preserve.coefficients, (std::vector<double>{4, 4, 2, 0.2}));

    window->undoStack()->undo();
    window->undoStack()->undo();
    EXPECT_EQ(window->scene().preserve.mode, PreserveMode::Global);
}

} // namespace
} // namespace mv::ui
