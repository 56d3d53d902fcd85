// MainWindow's scene files: open (from the menu or dropped on the window), new and close, save, and where
// files are suggested.
#include "ui/window/main_window.h"

#include "field/kernel.h"
#include "scene/scene_io.h"
#include "ui/panels/octree_panel.h"
#include "ui/panels/parameters_panel.h"
#include "ui/panels/timeline.h"
#include "ui/panels/volume_plot.h"
#include "ui/window/recent_files.h"
#include "ui/window/scene_file_dialogs.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QStatusBar>
#include <QUndoStack>
#include <QUrl>

#include <utility>

namespace mv::ui {

namespace {

// The one local file a drop carries, or empty: a drop of several files or of a web address opens nothing.
QString droppedFile(const QMimeData* data)
{
    if (!data || !data->hasUrls() || data->urls().size() != 1 || !data->urls().front().isLocalFile())
        return {};
    return data->urls().front().toLocalFile();
}

} // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!droppedFile(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QString path = droppedFile(event->mimeData());
    if (path.isEmpty())
        return;
    event->acceptProposedAction();
    if (maybeSave())
        openScene(path); // a file that is not a scene gets openScene's message, naming it and the reason
}

bool MainWindow::openScene(const QString& path)
{
    Scene loaded;
    try {
        loaded = readScene(path.toStdString());
        kernelByName(loaded.kernel);
    } catch (const std::exception& e) {
        errors_.report("Cannot open scene", QString::fromStdString(e.what()));
        return false;
    }
    adoptScene(std::move(loaded), path);
    recent_->add(path);
    statusBar()->showMessage("Opened " + path, 4000);
    return true;
}

void MainWindow::newScene()
{
    if (!maybeSave())
        return;
    adoptScene(Scene{}, QString());
    statusBar()->showMessage("Untitled scene without balls: open a scene file (Ctrl+O) to work on one", 6000);
}

void MainWindow::adoptScene(Scene scene, const QString& path)
{
    scene_ = std::move(scene);
    path_ = path;
    frame_ = 0;
    selectBall(-1);
    selectCell(-1);
    undo_->clear();
    series_.reset();
    worker_->cancel(); // the last scene's frames: they would be taken for this one's
    drag_.forget();
    panels_.plot->clear();
    // A section chosen for the last scene would cut this one where nobody asked: each scene opens whole.
    panels_.octree->setSection(SectionPlane{});
    view_.setSection(SectionPlane{});
    // The subdivision's settings are the scene file's, or the defaults: the last scene's depth or criterion
    // would change this one's picture unasked. What the window draws and the mesh resolution stay the user's.
    ViewParameters fresh;
    fresh.surface = parameters_.surface;
    fresh.meshResolution = parameters_.meshResolution;
    parameters_ = withWindowSettings(fresh, scene_.window);
    panels_.parameters->setViewParameters(parameters_);
    panels_.parameters->setScene(scene_);
    timeline_->setFrameCount(scene_.animation.frames);
    timeline_->showFrame(0);
    refresh();
    startSeries(); // after the frame's certified volume has started, which it waits for
    view_.resetCamera();
    redraw();
    updateTitle();
}

bool MainWindow::saveSceneAs(const QString& path)
{
    try {
        writeScene(scene_, path.toStdString());
    } catch (const std::exception& e) {
        errors_.report("Cannot save scene", QString::fromStdString(e.what()));
        return false;
    }
    path_ = path;
    undo_->setClean();
    recent_->add(path);
    updateTitle();
    statusBar()->showMessage("Saved " + path, 4000);
    return true;
}

void MainWindow::updateTitle()
{
    setWindowTitle(windowTitleFor(path_));
    setWindowModified(!undo_->isClean());
}

bool MainWindow::maybeSave()
{
    if (undo_->isClean() || errors_.quiet())
        return true;
    const UnsavedAnswer answer = askAboutUnsavedChanges(this);
    if (answer == UnsavedAnswer::Save)
        return save();
    return answer == UnsavedAnswer::Discard;
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString path = askOpenPath(this, path_);
    if (!path.isEmpty())
        openScene(path);
}

bool MainWindow::saveAs()
{
    const QString path = askSavePath(this, path_, workFolder());
    return !path.isEmpty() && saveSceneAs(path);
}

QString MainWindow::workFolder() const
{
    return mv::ui::workFolder(path_, bundledFolder_);
}

} // namespace mv::ui
