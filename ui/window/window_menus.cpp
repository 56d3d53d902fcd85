#include "ui/window/window_menus.h"

#include "version.h"

#include "ui/frame/frame_snapshot.h"
#include "ui/view/layer.h"
#include "ui/window/export_controller.h"
#include "ui/window/lecture_mode.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QDockWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QToolBar>
#include <QUndoStack>

namespace mv::ui {

namespace {

// Help > Mouse and keys: what a first-time user must be told, in the order they will need it. Keys are
// written as Qt spells them, so that a test can find every shortcut of the window here.
constexpr const char* kMouseAndKeys =
    "<b>In the 3D view</b><table>"
    "<tr><td>drag</td><td>turn the camera; right drag or wheel: zoom; middle drag: pan</td></tr>"
    "<tr><td>click a ball's centre</td><td>select it (also a row of the balls or sets panel)</td></tr>"
    "<tr><td>drag the yellow handle</td><td>move the selected ball; with Preserve volume on, its set is "
    "re-solved as it moves</td></tr>"
    "<tr><td>Ctrl+click a cell</td><td>inspect an octree cell (the octree layer on): its box, [lb, ub], "
    "its balls</td></tr></table>"
    "<br><b>Keys</b><table>"
    "<tr><td>Ctrl+1 .. Ctrl+8</td><td>the layers</td></tr>"
    "<tr><td>Space</td><td>play or pause</td></tr>"
    "<tr><td>, and .</td><td>previous and next frame</td></tr>"
    "<tr><td>Home, End</td><td>first and last frame</td></tr>"
    "<tr><td>Ctrl+E</td><td>preserve volume on or off</td></tr>"
    "<tr><td>Ctrl+K</td><td>the criteria side by side</td></tr>"
    "<tr><td>F6, Shift+F6, Esc</td><td>lecture mode: next step, step back, leave</td></tr>"
    "<tr><td>Ctrl+R, F11</td><td>reset the camera, full screen</td></tr>"
    "<tr><td>Ctrl+Shift+W</td><td>influence spheres as wireframe</td></tr>"
    "<tr><td>Ctrl+Z, Ctrl+Shift+Z</td><td>undo and redo an edit</td></tr>"
    "<tr><td>Ctrl+N, Ctrl+O, Ctrl+S, Ctrl+Shift+S</td><td>new, open, save, save as</td></tr>"
    "<tr><td>Ctrl+W, Ctrl+Q</td><td>close the scene, quit</td></tr>"
    "<tr><td>Ctrl+P, Ctrl+Shift+M</td><td>screenshot of the view, mesh of the frame</td></tr>"
    "<tr><td>F1</td><td>this list</td></tr>"
    "</table>";

} // namespace

WindowMenus::WindowMenus(MainWindow& window, LectureMode& lecture, ExportController& exports)
    : QObject(&window), window_(window)
{
    createFileMenu();
    createEditMenu();
    createViewMenu();
    lecture.addActions(window_.menuBar()->addMenu("&Lecture"));
    exports.addActions(window_.menuBar()->addMenu("E&xport"));
    createHelpMenu();
}

void WindowMenus::createFileMenu()
{
    QMenu* file = window_.menuBar()->addMenu("&File");
    QAction* newScene = file->addAction("&New", &window_, &MainWindow::newScene);
    newScene->setObjectName("new");
    newScene->setShortcut(QKeySequence::New);
    file->addAction("&Open...", &window_, &MainWindow::open)->setShortcut(QKeySequence::Open);
    recent_ = file->addMenu("Open &Recent");
    file->addAction("&Save", &window_, &MainWindow::save)->setShortcut(QKeySequence::Save);
    // Spelled out: the platform's SaveAs sequence is empty under some desktops (and under Xvfb).
    QAction* saveAs = file->addAction("Save &As...", &window_, &MainWindow::saveAs);
    saveAs->setObjectName("saveAs");
    saveAs->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    file->addSeparator();
    // Close closes the scene, as in an editor; the window stays, and Quit leaves.
    QAction* close = file->addAction("&Close", &window_, &MainWindow::newScene);
    close->setObjectName("close");
    close->setShortcut(QKeySequence(int(Qt::CTRL) | Qt::Key_W));
    file->addAction("&Quit", &window_, &QWidget::close)->setShortcut(QKeySequence::Quit);
}

void WindowMenus::createEditMenu()
{
    QMenu* edit = window_.menuBar()->addMenu("&Edit");
    QAction* undo = window_.undoStack()->createUndoAction(this, "&Undo");
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = window_.undoStack()->createRedoAction(this, "&Redo");
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
}

void WindowMenus::createViewMenu()
{
    view_ = window_.menuBar()->addMenu("&View");
    QToolBar* bar = window_.addToolBar("Layers");
    bar->setObjectName("layers");
    for (size_t i = 0; i < kLayerCount; ++i) {
        const Layer layer = Layer(i);
        auto* a = new QAction(layerTitle(layer), this);
        a->setObjectName(QString("layer_") + layerName(layer));
        a->setCheckable(true);
        a->setChecked(window_.view().layers()[layer]);
        a->setShortcut(QKeySequence(int(Qt::CTRL) | (Qt::Key_1 + int(i))));
        a->setToolTip(QString("%1 (%2)").arg(layerTitle(layer), a->shortcut().toString()));
        connect(a, &QAction::toggled, &window_, [this, layer](bool on) { window_.setLayer(layer, on); });
        layers_[i] = a;
        view_->addAction(a);
        bar->addAction(a);
    }
    view_->addSeparator();
    QAction* wireframe = view_->addAction("Influence spheres as &wireframe");
    wireframe->setCheckable(true);
    wireframe->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W)); // Ctrl+W closes, as everywhere
    connect(wireframe, &QAction::toggled, &window_, [this](bool on) {
        window_.view().setInfluenceWireframe(on);
        window_.redraw();
    });
    view_
        ->addAction("&Reset camera", &window_,
                    [this] {
                        window_.view().resetCamera();
                        window_.redraw();
                    })
        ->setShortcut(QKeySequence(int(Qt::CTRL) | Qt::Key_R));
    QAction* fullScreen = view_->addAction("&Full screen", &window_, &MainWindow::toggleFullScreen);
    fullScreen->setObjectName("fullScreen");
    fullScreen->setShortcut(QKeySequence(Qt::Key_F11));
    view_->addAction("&Criteria side by side (Fig. 2 vs Sect. 3.2)", &window_, [this] { window_.showCriteria(); })
        ->setShortcut(QKeySequence(int(Qt::CTRL) | Qt::Key_K));
    view_->addSeparator();
    preserve_ = view_->addAction("&Preserve volume (animation and drags)");
    preserve_->setObjectName("preserve");
    preserve_->setCheckable(true);
    preserve_->setChecked(true);
    preserve_->setShortcut(QKeySequence(int(Qt::CTRL) | Qt::Key_E));
    connect(preserve_, &QAction::toggled, &window_, &MainWindow::setPreserve);
    bar->addSeparator();
    bar->addAction(preserve_);
    view_->addSeparator();
}

void WindowMenus::addPanelToggles(const std::vector<QDockWidget*>& docks)
{
    for (QDockWidget* d : docks)
        view_->addAction(d->toggleViewAction());
}

QString mouseAndKeysText()
{
    return QString::fromUtf8(kMouseAndKeys);
}

void WindowMenus::createHelpMenu()
{
    QMenu* help = window_.menuBar()->addMenu("&Help");
    QAction* keys = help->addAction("&Mouse and keys", &window_, [this] {
        QMessageBox box(QMessageBox::NoIcon, "Mouse and keys - MetaVol", mouseAndKeysText(), QMessageBox::Close,
                        &window_);
        box.setTextFormat(Qt::RichText);
        box.exec();
    });
    keys->setObjectName("mouseAndKeys");
    keys->setShortcut(QKeySequence(Qt::Key_F1));
    help->addAction("&About MetaVol", &window_, [this] {
        QMessageBox::about(&window_, "About MetaVol",
                           QString("<b>MetaVol %1</b><br>").arg(kVersion) +
                               "Volume-preserving metaball liquids after Tong, Kaneda and Yamashita, "
                               "<i>The Visual Computer</i> 2002.<br><br>Help > Mouse and keys (F1) lists what the "
                               "mouse and the keys do.");
    });
}

} // namespace mv::ui
