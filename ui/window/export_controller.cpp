#include "ui/window/export_controller.h"

#include "field/field.h"
#include "field/kernel.h"
#include "io/atomic_file.h"
#include "io/file_set.h"
#include "mesh/frame_series_exporter.h"
#include "mesh/isosurface.h"
#include "mesh/mesh_io.h"
#include "preserve/frame_csv.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/series_worker.h"
#include "ui/panels/view_widget.h"
#include "ui/view/render_window_png.h"
#include "ui/view/video_export.h"
#include "ui/window/error_report.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QProgressDialog>
#include <QRegularExpression>
#include <QStatusBar>

#include <vtkGenericOpenGLRenderWindow.h>

namespace mv::ui {

namespace {
// The isosurface a mesh export writes: finer than the view's, the export is for other programs.
constexpr int kExportMeshResolution = 128;
constexpr const char* kStillComputing = "the animation is still being computed; try again when it is done";
} // namespace

ExportController::ExportController(MainWindow& window, ViewWidget& view, ErrorReport& errors)
    : QObject(&window), window_(window), view_(view), errors_(errors)
{
}

void ExportController::addActions(QMenu* menu)
{
    QWidget* parent = &window_;
    QAction* shot = menu->addAction("&Screenshot of the view (PNG)...", this, [this, parent] {
        const QString path = QFileDialog::getSaveFileName(parent, "View screenshot", suggested("metavol-view.png"),
                                                          "PNG images (*.png)");
        if (!path.isEmpty())
            viewScreenshotTo(path);
    });
    shot->setShortcut(QKeySequence(int(Qt::CTRL) | Qt::Key_P));
    menu->addAction("Screenshot of the &window (PNG)...", this, [this, parent] {
        const QString path = QFileDialog::getSaveFileName(parent, "Window screenshot", suggested("metavol-window.png"),
                                                          "PNG images (*.png)");
        if (!path.isEmpty())
            widgetScreenshotTo(parent, path);
    });
    menu->addSeparator();
    QAction* mesh = menu->addAction("&Mesh of this frame (.vtp, .ply, .obj, .stl)...", this, [this, parent] {
        const QString path = QFileDialog::getSaveFileName(
            parent, "Export the frame's mesh", suggested("metavol-frame.vtp"), "Meshes (*.vtp *.ply *.obj *.stl)");
        if (!path.isEmpty())
            meshTo(path);
    });
    mesh->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    menu->addAction("&Time series for ParaView (a folder)...", this, [this, parent] {
        const QString dir =
            QFileDialog::getExistingDirectory(parent, "Export the time series into a folder", window_.workFolder());
        if (!dir.isEmpty())
            seriesTo(dir);
    });
    menu->addAction("&Volumes per frame and set (CSV)...", this, [this, parent] {
        const QString path = QFileDialog::getSaveFileName(parent, "Export the volumes per frame and set",
                                                          suggested("metavol-sets.csv"), "CSV (*.csv)");
        if (!path.isEmpty())
            csvTo(path, QString());
    });
    menu->addAction("&Ball parameters per frame (CSV)...", this, [this, parent] {
        const QString path = QFileDialog::getSaveFileName(parent, "Export each ball's R, q and weight per frame",
                                                          suggested("metavol-balls.csv"), "CSV (*.csv)");
        if (!path.isEmpty())
            csvTo(QString(), path);
    });
    QAction* video = menu->addAction("&Video of the animation (.ogv)...", this, [this, parent] {
        const QString path = QFileDialog::getSaveFileName(parent, "Export the animation as a video",
                                                          suggested("metavol.ogv"), "Ogg Theora video (*.ogv)");
        if (!path.isEmpty())
            videoTo(path);
    });
    video->setObjectName("exportVideo");
}

QString ExportController::suggested(const QString& name) const
{
    return QDir(window_.workFolder()).filePath(name);
}

bool ExportController::viewScreenshotTo(const QString& path)
{
    try {
        view_.render();
        writeRenderWindowPng(view_.renderWindow(), path.toStdString());
    } catch (const std::exception& e) {
        errors_.report("Cannot save the screenshot", QString::fromStdString(e.what()));
        return false;
    }
    window_.statusBar()->showMessage("Wrote " + path, 4000);
    return true;
}

bool ExportController::widgetScreenshotTo(QWidget* widget, const QString& path)
{
    view_.render();
    QApplication::processEvents();
    const QImage image = widget->grab().toImage();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) {
        errors_.report("Cannot save the screenshot", path + ": PNG encoding failed");
        return false;
    }
    try {
        writeFileAtomically(path.toStdString(), bytes.toStdString());
    } catch (const std::exception& e) {
        errors_.report("Cannot save the screenshot", QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

bool ExportController::meshTo(const QString& path)
{
    try {
        const Scene& scene = window_.scene();
        const Field field(window_.snapshot().balls, kernelByName(scene.kernel), scene.threshold);
        IsosurfaceOptions options;
        options.grid.resolution = kExportMeshResolution;
        options.normals = true;
        writeMesh(extractIsosurface(field, options).mesh, path.toStdString());
        window_.statusBar()->showMessage(QString("mesh of frame %1 written to %2").arg(window_.frame()).arg(path),
                                         8000);
        return true;
    } catch (const std::exception& e) {
        errors_.report("Cannot export the mesh", QString::fromStdString(e.what()));
        return false;
    }
}

bool ExportController::seriesTo(const QString& directory)
{
    const FrameSeries* series = window_.series();
    if (!series || series->preserved.empty()) {
        errors_.report("Cannot export the time series", kStillComputing);
        return false;
    }
    const auto& frames = series->preserved;
    QProgressDialog progress("Writing the time series...", "Cancel", 0, int(frames.size()), &window_);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    try {
        FrameSeriesExporter exporter(directory.toStdString(), window_.scene());
        for (size_t k = 0; k < frames.size(); ++k) {
            progress.setValue(int(k));
            QApplication::processEvents();
            if (progress.wasCanceled()) {
                window_.statusBar()->showMessage(QString("time series cancelled after %1 frame(s): %2")
                                                     .arg(k)
                                                     .arg(QString::fromStdString(exporter.leftBehind())),
                                                 8000);
                return false;
            }
            exporter.addPreservedFrame(frames[k], series->leafEdge, 0.0);
        }
        exporter.finish(); // the .pvd and volumes.csv, only once every frame is there
        progress.setValue(int(frames.size()));
        window_.statusBar()->showMessage(QString("%1 frames written; open %2 in ParaView")
                                             .arg(frames.size())
                                             .arg(QString::fromStdString(exporter.seriesPath())),
                                         10000);
        return true;
    } catch (const std::exception& e) {
        errors_.report("Cannot export the time series", QString::fromStdString(e.what()));
        return false;
    }
}

bool ExportController::videoTo(const QString& path)
{
    constexpr int kVideoHeight = 720;
    const FrameSeries* series = window_.series();
    if (!series || series->preserved.empty()) {
        errors_.report("Cannot export the video", kStillComputing);
        return false;
    }
    VideoRequest request;
    const QSize shown = view_.size();
    request.height = kVideoHeight;
    request.width = shown.height() > 0 ? kVideoHeight * shown.width() / shown.height() : request.width;
    request.layers = window_.view().layers();
    request.depthLimit = window_.view().depthLimit();
    request.camera = window_.view().cameraPose();
    request.parameters = window_.viewParameters();
    const int frames = int(series->preserved.size());
    QProgressDialog progress("Writing the video...", "Cancel", 0, frames, &window_);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    try {
        const bool done = writeVideo(window_.scene(), series->preserved, request, path.toStdString(), [&](int k, int) {
            progress.setValue(k);
            QApplication::processEvents();
            return !progress.wasCanceled();
        });
        progress.setValue(frames);
        window_.statusBar()->showMessage(done ? QString("%1 frames written to %2").arg(frames).arg(path)
                                              : QString("video cancelled; %1 left as it was").arg(path),
                                         10000);
        return done;
    } catch (const std::exception& e) {
        errors_.report("Cannot export the video", QString::fromStdString(e.what()));
        return false;
    }
}

bool ExportController::csvTo(const QString& setsPath, const QString& ballsPath)
{
    const FrameSeries* series = window_.series();
    if (!series || series->preserved.empty()) {
        errors_.report("Cannot export the CSV", kStillComputing);
        return false;
    }
    const BallColumns axes = ballColumnsOf(window_.scene()); // as metavol animate --params
    std::string sets = setsCsvHeader(), balls = ballsCsvHeader(axes);
    for (const FrameResult& f : series->preserved) {
        if (!setsPath.isEmpty())
            appendSetRows(sets, f);
        if (!ballsPath.isEmpty())
            appendBallRows(balls, f, axes);
    }
    std::vector<std::pair<std::string, std::string>> files;
    if (!setsPath.isEmpty())
        files.emplace_back(setsPath.toStdString(), std::move(sets));
    if (!ballsPath.isEmpty())
        files.emplace_back(ballsPath.toStdString(), std::move(balls));
    try {
        writeFilesTogether(files);
        const QStringList written = QStringList{setsPath, ballsPath}.filter(QRegularExpression(".+"));
        window_.statusBar()->showMessage("written: " + written.join(", "), 8000);
        return true;
    } catch (const std::exception& e) {
        errors_.report("Cannot export the CSV", QString::fromStdString(e.what()));
        return false;
    }
}

} // namespace mv::ui
