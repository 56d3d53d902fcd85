#include "ui/window/gui.h"

#include "error.h"
#include "ui/frame/series_worker.h"
#include "ui/view/layer.h"
#include "ui/window/export_controller.h"
#include "ui/window/main_window.h"
#include "ui/window/screen_fit.h"

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>

#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <cstdlib>

namespace mv::ui {

namespace {

// A screenshot waits this long for the preserved frames before it shows the keyframed balls.
constexpr int kSeriesWaitMs = 60000;
// Time for the window manager and the layout to settle before a batch run draws (a frame of a panel).
constexpr int kSettleMs = 300;
// Once the window manager has decorated the window its frame is known, and it is fitted again.
constexpr int kDecoratedMs = 500;
// A floated panel's screenshot: large enough to read.
constexpr QSize kPanelShotSize(980, 620);

bool haveDisplay()
{
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        if (const char* v = std::getenv(name); v && *v)
            return true;
    return false;
}

// Runs the event loop for ms: the layout and the window manager settle (no sleep: events keep coming).
void settle(int ms)
{
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

// The preserved frames and the certified volume of the frame shown, at most kSeriesWaitMs: a screenshot shows
// what a user sees once the window's background work is done.
void waitForBackgroundWork(MainWindow& window)
{
    constexpr int kPollMs = 20;
    QElapsedTimer clock;
    clock.start();
    QApplication::processEvents();
    while (window.backgroundWorkRunning() && clock.elapsed() < kSeriesWaitMs) {
        QEventLoop loop;
        QTimer::singleShot(kPollMs, &loop, &QEventLoop::quit);
        loop.exec();
    }
    QApplication::processEvents(); // a result posted as a thread ended
}

// NAME or NAME:TAB, the tab's index for a panel made of tabs (matrices:2 is C in block form): shown and raised.
// The sets' dock is named components; sets names it too.
QDockWidget* raisePanel(MainWindow& window, const std::string& name)
{
    const QStringList parts = QString::fromStdString(name).split(':');
    const QString dockName = parts.front() == "sets" ? QStringLiteral("components") : parts.front();
    QDockWidget* dock = window.findChild<QDockWidget*>(dockName);
    if (!dock) {
        std::fprintf(stderr, "metavol gui: no panel named %s\n", parts.front().toStdString().c_str());
        return nullptr;
    }
    if (parts.size() > 1)
        if (auto* tabs = dock->findChild<QTabWidget*>())
            tabs->setCurrentIndex(parts[1].toInt());
    dock->show();
    dock->raise();
    return dock;
}

bool isBatch(const GuiOptions& options)
{
    return !options.screenshotPath.empty();
}

// What a batch run does once the window stands: screenshot, and close without asking to save.
int runBatch(MainWindow& window, const GuiOptions& options, QDockWidget* shown)
{
    int code = 0;
    if (shown) {
        // A panel's screenshot: the panel alone, floated to a readable size.
        shown->setFloating(true);
        shown->resize(kPanelShotSize);
        shown->show();
        shown->raise();
    }
    settle(kSettleMs);
    window.setFrame(options.frame == 0 ? 1 : 0); // a frame change re-renders every view at its size
    window.setFrame(options.frame);
    if (options.waitForSeries)
        waitForBackgroundWork(window); // the shown frame's certified volume
    settle(kSettleMs);                 // the status bar's layout follows its last text
    window.setQuietErrors(true);
    const QString path = QString::fromStdString(options.screenshotPath);
    if (!window.exports().widgetScreenshotTo(shown ? static_cast<QWidget*>(shown) : &window, path)) {
        std::fprintf(stderr, "metavol gui: %s\n", window.lastError().toStdString().c_str());
        code = 1;
    }
    window.undoStack()->setClean(); // a batch run discards its own edits without asking
    window.close();
    return code;
}

// Preservation, layers, frame, lecture step and raised panel as the options say, for a person's window and
// a batch run alike. Returns the raised panel's dock, or null.
QDockWidget* applyGuiOptions(MainWindow& window, const GuiOptions& options)
{
    window.setPreserve(options.preserve);
    if (!options.layers.empty()) {
        const LayerSet layers = parseLayers(options.layers);
        for (size_t i = 0; i < kLayerCount; ++i)
            window.setLayer(Layer(i), layers.on[i]);
    }
    window.setFrame(options.frame);
    if (options.lectureStep > 0)
        window.setLectureStep(options.lectureStep);
    return options.raiseDock.empty() ? nullptr : raisePanel(window, options.raiseDock);
}

} // namespace

int runWindow(const GuiOptions& options)
{
    const bool batch = isBatch(options);
    MainWindow window;
    window.setBatch(batch);
    window.setBundledFolder(QString::fromStdString(options.bundledFolder));
    if (!options.scenePath.empty()) {
        // A batch run must never wait on a message box (here or when a frame fails later): errors go to
        // stderr instead.
        window.setQuietErrors(batch);
        if (!window.openScene(QString::fromStdString(options.scenePath)) && batch)
            throw InputError(window.lastError().toStdString());
    }
    window.show();
    fitToScreen(window, true);
    QTimer::singleShot(kDecoratedMs, &window, [&window] { fitToScreen(window, true); });
    if (!batch) {
        // The options shape the window a person gets as much as a batch picture.
        applyGuiOptions(window, options);
        return QApplication::exec();
    }
    if (options.waitForSeries)
        waitForBackgroundWork(window);
    return runBatch(window, options, applyGuiOptions(window, options));
}

int runGui(int argc, char** argv, const GuiOptions& options)
{
    // Without a display Qt aborts the process; a message is better.
    if (!haveDisplay())
        throw Error("gui: no display (DISPLAY is not set); run on a desktop or under xvfb-run -a");
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication::setOrganizationName("MetaVol");
    QApplication::setApplicationName("metavol");
    QApplication app(argc, argv);
    return runWindow(options);
}

} // namespace mv::ui
