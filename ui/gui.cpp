#include "ui/gui.h"

#include "error.h"
#include "ui/main_window.h"
#include "ui/series_worker.h"

#include <QAction>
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
    MainWindow window;
    if (!options.scenePath.empty()) {
        // A batch run must not wait on a message box; the error goes to stderr instead.
        window.setQuietErrors(options.measureDragSteps > 0 || !options.screenshotPath.empty());
        if (!window.openScene(QString::fromStdString(options.scenePath)) && window.lastError().size()) {
            if (options.measureDragSteps > 0 || !options.screenshotPath.empty())
                throw InputError(window.lastError().toStdString());
        }
        window.setQuietErrors(false);
    }
    window.show();
    if (options.measureDragSteps > 0 || !options.screenshotPath.empty()) {
        int code = 0;
        if (!options.layers.empty()) {
            const LayerSet layers = parseLayers(options.layers);
            for (size_t i = 0; i < kLayerCount; ++i)
                window.setLayer(Layer(i), layers.on[i]);
        }
        QTimer::singleShot(300, &window, [&] {
            if (!options.screenshotPath.empty() && options.waitForSeries) {
                QElapsedTimer waited;
                waited.start();
                while (window.seriesWorker()->running() && waited.elapsed() < 60000) {
                    QApplication::processEvents();
                    QThread::msleep(20);
                }
                QApplication::processEvents();
            }
            window.setFrame(options.frame);
            QApplication::processEvents();
            if (options.measureDragSteps > 0) {
                const double rate = window.measureDragRate(options.measureDragBall, options.measureDragSteps);
                std::printf("drag: ball %d, %d steps, %.1f updates/s (edit, recompute, redraw), snapshot %.1f ms\n",
                            options.measureDragBall, options.measureDragSteps, rate,
                            window.snapshot().seconds * 1e3);
                if (rate <= 0)
                    code = 2;
            }
            if (!options.screenshotPath.empty()) {
                window.setQuietErrors(true);
                if (!window.saveWindowScreenshot(QString::fromStdString(options.screenshotPath))) {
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
    return app.exec();
}

} // namespace mv::ui
