#include "ui/gui.h"

#include "error.h"
#include "ui/main_window.h"
#include "ui/series_worker.h"
#include "preserve/animation.h"

#include <QAction>
#include <QDockWidget>
#include <QTabWidget>
#include <QElapsedTimer>
#include <QThread>

#include <QApplication>
#include <QSurfaceFormat>
#include <QTimer>
#include <QUndoStack>

#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <cstdlib>

namespace mv::ui {

namespace {

bool haveDisplay()
{
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        if (const char* v = std::getenv(name); v && *v)
            return true;
    return false;
}

// NAME or NAME:TAB, the tab's index for a panel made of tabs (matrices:2 is C in block form): shown and raised.
QDockWidget* raisePanel(MainWindow& window, const std::string& name)
{
    const QStringList parts = QString::fromStdString(name).split(':');
    QDockWidget* dock = window.findChild<QDockWidget*>(parts.front());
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

} // namespace

int runGui(int argc, char** argv, const GuiOptions& options)
{
    // Without a display Qt aborts the process; a message is better.
    if (!haveDisplay())
        throw Error("gui: no display (DISPLAY is not set); run on a desktop or under xvfb-run -a");
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication::setOrganizationName("MetaVol");
    QApplication::setApplicationName("metavol");
    QApplication app(argc, argv);
    const bool batch = options.measureDragSteps > 0 || !options.screenshotPath.empty();
    MainWindow window;
    window.setBatch(batch);
    if (!options.scenePath.empty()) {
        // A batch run must not wait on a message box; the error goes to stderr instead.
        window.setQuietErrors(batch);
        if (!window.openScene(QString::fromStdString(options.scenePath)) && window.lastError().size()) {
            if (batch)
                throw InputError(window.lastError().toStdString());
        }
        window.setQuietErrors(false);
    }
    window.show();
    window.fitToScreen(true);
    // Once more when the window manager has decorated the window and its frame is known.
    QTimer::singleShot(500, &window, [&window] { window.fitToScreen(true); });
    // The options shape the window a person gets as much as a batch picture.
    window.setPreserve(options.preserve);
    if (!options.layers.empty()) {
        const LayerSet layers = parseLayers(options.layers);
        for (size_t i = 0; i < kLayerCount; ++i)
            window.setLayer(Layer(i), layers.on[i]);
    }
    if (!batch) {
        window.setFrame(options.frame);
        if (options.lectureStep > 0)
            window.setLectureStep(options.lectureStep);
        if (!options.raiseDock.empty())
            raisePanel(window, options.raiseDock);
        return app.exec();
    }
    {
        int code = 0;
        QTimer::singleShot(300, &window, [&] {
            if (options.waitForSeries) {
                QElapsedTimer waited;
                waited.start();
                while (window.seriesWorker()->running() && waited.elapsed() < 60000) {
                    QApplication::processEvents();
                    QThread::msleep(20);
                }
                QApplication::processEvents();
            }
            window.setFrame(options.frame);
            if (options.lectureStep > 0)
                window.setLectureStep(options.lectureStep);
            QDockWidget* shown = options.raiseDock.empty() ? nullptr : raisePanel(window, options.raiseDock);
            if (shown && !options.screenshotPath.empty()) {
                // A panel's screenshot: the panel alone, floated to a readable size.
                shown->setFloating(true);
                shown->resize(980, 620);
                shown->show();
                shown->raise();
            }
            for (int k = 0; k < 5; ++k) {
                QApplication::processEvents();
                QThread::msleep(30);
            }
            window.setFrame(options.frame == 0 ? 1 : 0); // a frame change re-renders every view at its size
            window.setFrame(options.frame);
            QApplication::processEvents();
            if (options.measureDragSteps > 0) {
                const double rate = window.measureDragRate(options.measureDragBall, options.measureDragSteps);
                std::printf("drag: ball %d, %d steps, %.1f updates/s (edit, %s, snapshot, redraw); last re-solve "
                            "%.1f ms, last snapshot %.1f ms\n",
                            options.measureDragBall, options.measureDragSteps, rate,
                            options.preserve ? "re-solve" : "no preservation", options.preserve ? window.lastResolveSeconds() * 1e3 : 0.0,
                            window.snapshot().seconds * 1e3);
                if (rate <= 0)
                    code = 2;
            }
            if (!options.screenshotPath.empty()) {
                window.setQuietErrors(true);
                const QString path = QString::fromStdString(options.screenshotPath);
                if (shown ? !window.saveWidgetScreenshot(shown, path) : !window.saveWindowScreenshot(path)) {
                    std::fprintf(stderr, "metavol gui: %s\n", window.lastError().toStdString().c_str());
                    code = 1;
                }
            }
            window.undoStack()->setClean(); // a batch run discards its own edits without asking
            window.close();
        });
        app.exec();
        return code;
    }
}

} // namespace mv::ui
