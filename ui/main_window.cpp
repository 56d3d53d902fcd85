#include "ui/main_window.h"
#include "ui/screen_fit.h"

#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "io/atomic_file.h"
#include "scene/scene_edit.h"
#include "scene/scene_io.h"
#include "ui/ball_dragger.h"
#include "ui/balls_panel.h"
#include "ui/components_panel.h"
#include "ui/criteria_view.h"
#include "ui/matrices_panel.h"
#include "ui/octree_panel.h"
#include "ui/parameters_panel.h"
#include "ui/render_window_png.h"
#include "ui/scene_edit_command.h"
#include "ui/series_worker.h"
#include "ui/volume_plot.h"
#include "preserve/edit_step.h"
#include "preserve/frame_csv.h"
#ifdef METAVOL_WITH_MESH
#include "mesh/frame_series_exporter.h"
#include "mesh/isosurface.h"
#include "mesh/mesh_io.h"
#endif

#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QProgressBar>
#include <QProgressDialog>

#include <limits>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSettings>
#include <QToolButton>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>

namespace mv::ui {

namespace {

constexpr int kMaxRecent = 8;
constexpr int kMergeThreshold = 1;
constexpr int kPlayIntervalMs = 1000 / 24;
constexpr double kDragLatticeFactor = 4.0;

QString human(double v) { return QString::number(v, 'g', 6); }

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    vtkWidget_ = new QVTKOpenGLNativeWidget(this);
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkWidget_->setRenderWindow(window);
    renderWindow_ = window;
    // Multisampling costs more than the whole frame's computation on a software renderer (llvmpipe).
    renderWindow_->SetMultiSamples(0);
    renderWindow_->AddRenderer(view_.renderer());
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    renderWindow_->GetInteractor()->SetInteractorStyle(style);
    setCentralWidget(vtkWidget_);
    vtkWidget_->installEventFilter(this);

    dragger_ = std::make_unique<BallDragger>(renderWindow_->GetInteractor(), view_.renderer());
    dragger_->onMove = [this](const Vec3& p) {
        if (selectedBall_ < 0)
            return;
        if (!dragging_)
            beginDrag();
        moveBall(selectedBall_, p);
    };
    dragger_->onEnd = [this] {
        if (dragging_)
            endDrag();
    };

    worker_ = new SeriesWorker(this);
    seriesTimer_ = new QTimer(this);
    seriesTimer_->setSingleShot(true);
    seriesTimer_->setInterval(250); // an edit burst (typing, a spin box) starts one run, not one per step
    connect(seriesTimer_, &QTimer::timeout, this, &MainWindow::startSeries);
    connect(worker_, &SeriesWorker::progress, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
    });
    connect(worker_, &SeriesWorker::finished, this, [this](std::shared_ptr<const FrameSeries> series) {
        series_ = std::move(series);
        leafEdge_ = series_->leafEdge;
        edit_.reset();
        plot_->setSeries(series_);
        progress_->hide();
        cancelButton_->hide();
        refresh();
    });
    connect(worker_, &SeriesWorker::failed, this, [this](const QString& message) {
        progress_->hide();
        cancelButton_->hide();
        statusBar()->showMessage("Preservation failed: " + message, 10000);
    });
    connect(worker_, &SeriesWorker::cancelled, this, [this] {
        progress_->hide();
        cancelButton_->hide();
    });

    undo_ = new QUndoStack(this);
    connect(undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });

    createActions();
    createDocks();
    createTimeline();

    volumeLabel_ = new QLabel(this);
    setsLabel_ = new QLabel(this);
    timeLabel_ = new QLabel(this);
    preserveLabel_ = new QLabel(this);
    statusBar()->addPermanentWidget(volumeLabel_);
    statusBar()->addPermanentWidget(preserveLabel_);
    statusBar()->addPermanentWidget(setsLabel_);
    statusBar()->addPermanentWidget(timeLabel_);
    progress_ = new QProgressBar(this);
    progress_->setMaximumWidth(180);
    progress_->setFormat("frames %v / %m");
    progress_->hide();
    cancelButton_ = new QToolButton(this);
    cancelButton_->setText("Cancel");
    cancelButton_->setToolTip("Stop computing the preserved frames");
    cancelButton_->hide();
    connect(cancelButton_, &QToolButton::clicked, this, [this] {
        worker_->cancel();
        statusBar()->showMessage("Preservation cancelled: frames show the keyframed balls", 6000);
    });
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancelButton_);

    readSettings();
    view_.setLayers(view_.layers());
    refresh();
    view_.resetCamera();
    updateTitle();
}

MainWindow::~MainWindow()
{
    worker_->cancel();
    worker_->wait();
    dragger_.reset();
}

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu("&File");
    QAction* open = file->addAction("&Open...", this, &MainWindow::open);
    open->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu("Open &Recent");
    QAction* save = file->addAction("&Save", this, [this] { this->save(); });
    save->setShortcut(QKeySequence::Save);
    QAction* saveAs = file->addAction("Save &As...", this, [this] { this->saveAs(); });
    saveAs->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* quit = file->addAction("&Quit", this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu("&Edit");
    QAction* undo = undo_->createUndoAction(this, "&Undo");
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undo_->createRedoAction(this, "&Redo");
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    // The first picture shows the liquid, the thing MetaVol is about; the influence spheres would hide it.
    LayerSet first = view_.layers();
    first[Layer::Influence] = false;
    first[Layer::Surface] = surfaceAvailable();
    view_.setLayers(first);
    parameters_.surface = first[Layer::Surface];

    QMenu* viewMenu = viewMenu_ = menuBar()->addMenu("&View");
    QToolBar* layers = addToolBar("Layers");
    layers->setObjectName("layers");
    for (size_t i = 0; i < kLayerCount; ++i) {
        const Layer layer = Layer(i);
        auto* a = new QAction(layerTitle(layer), this);
        a->setCheckable(true);
        a->setChecked(view_.layers()[layer]);
        a->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + int(i))));
        a->setToolTip(QString("%1 (%2)").arg(layerTitle(layer), a->shortcut().toString()));
        connect(a, &QAction::toggled, this, [this, layer](bool on) { setLayer(layer, on); });
        layerActions_[i] = a;
        // The isosurface needs the mesh module; a build without it offers no such layer.
        if (layer == Layer::Surface && !surfaceAvailable()) {
            a->setEnabled(false);
            a->setVisible(false);
        }
        viewMenu->addAction(a);
        layers->addAction(a);
    }
    viewMenu->addSeparator();
    wireframeAction_ = viewMenu->addAction("Influence spheres as &wireframe");
    wireframeAction_->setCheckable(true);
    wireframeAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_W));
    connect(wireframeAction_, &QAction::toggled, this, [this](bool on) {
        view_.setInfluenceWireframe(on);
        redraw();
    });
    QAction* reset = viewMenu->addAction("&Reset camera", this, [this] {
        view_.resetCamera();
        redraw();
    });
    reset->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));

    QAction* criteria = viewMenu->addAction("&Criteria side by side (Fig. 2 vs Sect. 3.2)", this,
                                            [this] { showCriteria(); });
    criteria->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    viewMenu->addSeparator();
    preserveAction_ = viewMenu->addAction("&Preserve volume (animation and drags)");
    preserveAction_->setCheckable(true);
    preserveAction_->setChecked(preserve_);
    preserveAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    connect(preserveAction_, &QAction::toggled, this, &MainWindow::setPreserve);
    layers->addSeparator();
    layers->addAction(preserveAction_);

    QMenu* lecture = menuBar()->addMenu("&Lecture");
    QAction* next = lecture->addAction("&Next step", this, [this] {
        statusBar()->showMessage(setLectureStep(lectureStep_ % kLectureSteps + 1));
    });
    next->setShortcut(QKeySequence(Qt::Key_F6));
    QAction* previous = lecture->addAction("&Previous step", this, [this] {
        statusBar()->showMessage(setLectureStep(std::max(1, lectureStep_ - 1)));
    });
    previous->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F6));
    QAction* leave = lecture->addAction("&Leave lecture mode", this, [this] { setLectureStep(0); });
    leave->setShortcut(QKeySequence(Qt::Key_Escape));

    QMenu* exportMenu = menuBar()->addMenu("E&xport");
    QAction* shot = exportMenu->addAction("&Screenshot of the view (PNG)...", this, &MainWindow::exportScreenshot);
    shot->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    exportMenu->addAction("Screenshot of the &window (PNG)...", this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, "Window screenshot", "metavol-window.png",
                                                          "PNG images (*.png)");
        if (!path.isEmpty())
            saveWindowScreenshot(path);
    });

    exportMenu->addSeparator();
    QAction* meshAction = exportMenu->addAction("&Mesh of this frame (.vtp, .ply, .obj, .stl)...", this, &MainWindow::exportMesh);
    meshAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    meshAction->setEnabled(surfaceAvailable());
    QAction* seriesAction =
        exportMenu->addAction("&Time series for ParaView (a folder)...", this, &MainWindow::exportSeries);
    seriesAction->setEnabled(surfaceAvailable());
    exportMenu->addAction("&Volumes and parameters (CSV)...", this, &MainWindow::exportCsv);

    QMenu* help = menuBar()->addMenu("&Help");
    help->addAction("&About MetaVol", this, [this] {
        QMessageBox::about(this, "About MetaVol",
                           "<b>MetaVol</b><br>Volume-preserving metaball liquids after Tong, Kaneda and Yamashita, "
                           "<i>The Visual Computer</i> 2002.<br><br>Click a ball to select it and drag its yellow "
                           "handle; Ctrl+click an octree cell to inspect it; Ctrl+1..8 toggle the layers.");
    });
    updateRecentMenu();
}

void MainWindow::createDocks()
{
    balls_ = new BallsPanel(this);
    components_ = new ComponentsPanel(this);
    octree_ = new OctreePanel(this);
    paramsPanel_ = new ParametersPanel(this);
    paramsPanel_->setViewParameters(parameters_);
    // Each panel scrolls inside its dock, so that the docks' minimum sizes do not add up past a laptop's or a
    // projector's screen (they summed to 1500 x 1062).
    auto dock = [this](QWidget* w, const QString& title, const char* name, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        auto* scroll = new QScrollArea(d);
        scroll->setWidget(w);
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        d->setWidget(scroll);
        addDockWidget(area, d);
        return d;
    };
    QDockWidget* ballsDock = dock(balls_, "Balls", "balls", Qt::RightDockWidgetArea);
    QDockWidget* setsDock = dock(components_, "Sets (components)", "components", Qt::RightDockWidgetArea);
    QDockWidget* paramsDock = dock(paramsPanel_, "Parameters", "parameters", Qt::LeftDockWidgetArea);
    QDockWidget* octreeDock = dock(octree_, "Octree", "octree", Qt::LeftDockWidgetArea);
    plot_ = new VolumePlot(this);
    QDockWidget* plotDock = dock(plot_, "Volume over time", "volume_plot", Qt::BottomDockWidgetArea);
    matrices_ = new MatricesPanel(this);
    QDockWidget* matricesDock = dock(matrices_, "Matrices", "matrices", Qt::RightDockWidgetArea);
    tabifyDockWidget(setsDock, matricesDock);
    setsDock->raise();
    splitDockWidget(ballsDock, setsDock, Qt::Vertical);
    splitDockWidget(paramsDock, octreeDock, Qt::Vertical);
    resizeDocks({ballsDock, paramsDock}, {430, 330}, Qt::Horizontal);
    resizeDocks({ballsDock, setsDock}, {620, 200}, Qt::Vertical);
    resizeDocks({paramsDock, octreeDock}, {260, 520}, Qt::Vertical);
    resizeDocks({plotDock}, {230}, Qt::Vertical);
    for (QDockWidget* d : {ballsDock, setsDock, matricesDock, paramsDock, octreeDock, plotDock})
        viewMenu_->addAction(d->toggleViewAction());

    connect(balls_, &BallsPanel::ballEdited, this, &MainWindow::onBallEdited);
    connect(balls_, &BallsPanel::ballSelected, this, &MainWindow::selectBall);
    connect(components_, &ComponentsPanel::ballSelected, this, &MainWindow::selectBall);
    connect(octree_, &OctreePanel::depthLimitChanged, this, [this](int level) {
        view_.setDepthLimit(level);
        redraw();
    });
    connect(paramsPanel_, &ParametersPanel::kernelEdited, this, [this](const QString& k) {
        Scene after = scene_;
        after.kernel = k.toStdString();
        editScene(after, "Kernel " + k);
    });
    connect(paramsPanel_, &ParametersPanel::thresholdEdited, this, [this](double t) {
        Scene after = scene_;
        after.threshold = t;
        editScene(after, "T0 " + human(t), kMergeThreshold);
    });
    connect(paramsPanel_, &ParametersPanel::preserveEdited, this, [this](const PreserveSettings& p) {
        Scene after = scene_;
        after.preserve = p;
        editScene(after, QString("Preservation: ") + toString(p.mode));
    });
    connect(paramsPanel_, &ParametersPanel::viewParametersChanged, this, [this](const ViewParameters& p) {
        const bool series = p.weights != parameters_.weights || p.control != parameters_.control;
        parameters_ = p;
        refresh();
        if (series) // the weights and the control change every preserved frame
            startSeries();
    });
}

void MainWindow::createTimeline()
{
    QToolBar* bar = new QToolBar("Timeline", this);
    bar->setObjectName("timeline");
    addToolBar(Qt::BottomToolBarArea, bar);
    playTimer_ = new QTimer(this);
    playTimer_->setInterval(kPlayIntervalMs);
    connect(playTimer_, &QTimer::timeout, this, [this] {
        const int frames = std::max(1, scene_.animation.frames);
        setFrame((frame_ + 1) % frames);
    });
    QAction* back = bar->addAction(style()->standardIcon(QStyle::SP_MediaSeekBackward), "Previous frame",
                                   this, [this] { setFrame(frame_ - 1); });
    back->setShortcut(QKeySequence(Qt::Key_Comma));
    playAction_ = bar->addAction(style()->standardIcon(QStyle::SP_MediaPlay), "Play");
    playAction_->setCheckable(true);
    playAction_->setShortcut(QKeySequence(Qt::Key_Space));
    connect(playAction_, &QAction::toggled, this, [this](bool on) {
        playAction_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
        playAction_->setText(on ? "Pause" : "Play");
        if (on)
            playTimer_->start();
        else
            playTimer_->stop();
    });
    QAction* next = bar->addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), "Next frame", this,
                                   [this] { setFrame(frame_ + 1); });
    next->setShortcut(QKeySequence(Qt::Key_Period));
    bar->addWidget(new QLabel(" frame ", this));
    frameBox_ = new QSpinBox(this);
    bar->addWidget(frameBox_);
    frameSlider_ = new QSlider(Qt::Horizontal, this);
    frameSlider_->setMinimumWidth(200);
    bar->addWidget(frameSlider_);
    connect(frameSlider_, &QSlider::valueChanged, this, &MainWindow::setFrame);
    connect(frameBox_, qOverload<int>(&QSpinBox::valueChanged), this, &MainWindow::setFrame);
}

void MainWindow::readSettings()
{
    QSettings settings;
    const QByteArray geometry = settings.value("window/geometry").toByteArray();
    if (!geometry.isEmpty())
        restoreGeometry(geometry);
    const QByteArray state = settings.value("window/state").toByteArray();
    if (!state.isEmpty())
        restoreState(state);
    fitToScreen(!geometry.isEmpty());
}

void MainWindow::fitToScreen(bool restored)
{
    ui::fitToScreen(*this, restored);
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
}

void MainWindow::updateRecentMenu()
{
    recentMenu_->clear();
    const QStringList files = QSettings().value("recentFiles").toStringList();
    for (const QString& f : files)
        recentMenu_->addAction(QFileInfo(f).fileName() + "   " + f, this, [this, f] {
            if (maybeSave())
                openScene(f);
        });
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::addRecent(const QString& path)
{
    if (batch_)
        return;
    QSettings settings;
    QStringList files = settings.value("recentFiles").toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecent)
        files.removeLast();
    settings.setValue("recentFiles", files);
    updateRecentMenu();
}

bool MainWindow::openScene(const QString& path)
{
    Scene loaded;
    try {
        loaded = readScene(path.toStdString());
        kernelByName(loaded.kernel);
    } catch (const std::exception& e) {
        reportError("Cannot open scene", QString::fromStdString(e.what()));
        return false;
    }
    scene_ = std::move(loaded);
    path_ = path;
    frame_ = 0;
    selectedBall_ = -1;
    selectedCell_ = -1;
    dragger_->detach();
    view_.setSelectedBall(-1);
    view_.setSelectedCell(-1);
    octree_->clearCell();
    undo_->clear();
    series_.reset();
    edit_.reset();
    plot_->clear();
    startSeries();
    paramsPanel_->setScene(scene_);
    {
        const QSignalBlocker a(frameSlider_), b(frameBox_);
        frameSlider_->setRange(0, std::max(0, scene_.animation.frames - 1));
        frameBox_->setRange(0, std::max(0, scene_.animation.frames - 1));
        frameSlider_->setValue(0);
        frameBox_->setValue(0);
    }
    refresh();
    view_.resetCamera();
    redraw();
    addRecent(path);
    updateTitle();
    statusBar()->showMessage("Opened " + path, 4000);
    return true;
}

bool MainWindow::saveSceneAs(const QString& path)
{
    try {
        writeScene(scene_, path.toStdString());
    } catch (const std::exception& e) {
        reportError("Cannot save scene", QString::fromStdString(e.what()));
        return false;
    }
    path_ = path;
    undo_->setClean();
    addRecent(path);
    updateTitle();
    statusBar()->showMessage("Saved " + path, 4000);
    return true;
}

void MainWindow::editScene(const Scene& after, const QString& text, int mergeKey)
{
    undo_->push(new SceneEditCommand(text, scene_, after, [this](const Scene& s) { applyScene(s); }, mergeKey));
}

void MainWindow::moveBall(int ball, const Vec3& centre)
{
    if (ball < 0 || size_t(ball) >= scene_.balls.size())
        return;
    Scene after = scene_;
    moveBallAtFrame(after, size_t(ball), frame_, centre);
    editScene(after, QString("Move ball %1").arg(ball), kMergeDragBase + (dragSerial_ & 0xfffff));
}

void MainWindow::applyScene(const Scene& scene)
{
    scene_ = scene;
    series_.reset(); // computed for the scene before the edit
    worker_->cancel();
    if (!dragging_) {
        edit_.reset();
        seriesTimer_->start();
    }
    paramsPanel_->setScene(scene_);
    refresh();
    updateTitle();
}

void MainWindow::setFrame(int frame)
{
    const int last = std::max(0, scene_.animation.frames - 1);
    frame = std::clamp(frame, 0, last);
    if (frame == frame_ && frame == frameSlider_->value() && frame == frameBox_->value())
        return;
    frame_ = frame;
    {
        const QSignalBlocker a(frameSlider_), b(frameBox_);
        frameSlider_->setValue(frame);
        frameBox_->setValue(frame);
    }
    refresh();
}

void MainWindow::setLayer(Layer layer, bool on)
{
    QAction* a = layerActions_[size_t(layer)];
    if (a->isChecked() != on) {
        a->setChecked(on); // comes back here through toggled
        return;
    }
    LayerSet layers = view_.layers();
    layers[layer] = on;
    view_.setLayers(layers);
    if (layer == Layer::Surface && parameters_.surface != on) {
        parameters_.surface = on; // extracted only while shown: it costs more than the rest of a frame
        refresh();
        view_.setLayers(layers);
    }
    redraw();
}

void MainWindow::selectBall(int ball)
{
    if (ball >= int(snapshot_.balls.size()))
        ball = -1;
    selectedBall_ = ball;
    view_.setSelectedBall(ball);
    balls_->selectBall(ball);
    if (ball >= 0)
        dragger_->attach(snapshot_.balls[size_t(ball)].center, 0.2 * snapshot_.balls[size_t(ball)].radius);
    else
        dragger_->detach();
    redraw();
}

void MainWindow::selectCell(int cell)
{
    if (cell >= int(snapshot_.octree.cells.size()))
        cell = -1;
    selectedCell_ = cell;
    view_.setSelectedCell(cell);
    if (cell < 0) {
        octree_->clearCell();
    } else {
        try {
            const Field field(snapshot_.balls, kernelByName(scene_.kernel), scene_.threshold);
            octree_->showCell(snapshot_, cell,
                              inspectCell(field, snapshot_.octree.cells[size_t(cell)].box,
                                          parameters_.subdivision.criterion));
        } catch (const std::exception& e) {
            reportError("Cannot inspect the cell", QString::fromStdString(e.what()));
        }
    }
    redraw();
}

void MainWindow::refresh()
{
    const auto start = std::chrono::steady_clock::now();
    shownResult_ = nullptr;
    std::vector<Ball> adjusted;
    try {
        if (preserve_ && dragging_ && dragBefore_.size() == scene_.balls.size()) {
            // Sect. 2 on a hand edit: the dragged ball moves, its set is re-solved to keep its volume.
            std::vector<Ball> after = dragBefore_;
            const std::vector<Ball> keyed = scene_.ballsAtFrame(frame_);
            for (size_t i = 0; i < after.size(); ++i)
                after[i].center = keyed[i].center;
            PreserveOptions options = preserveOptionsFor(scene_, parameters_);
            // While the mouse moves, a lattice four times as coarse (1/64 of the cells) and the linear rule keep
            // the drag interactive; the tolerance holds in that lattice's measure. The series computed when the drag
            // ends uses the full lattice.
            options.eps = kDragLatticeFactor * leafEdge_;
            options.measureLeaf = LeafRule::Linear;
            const auto solveStart = std::chrono::steady_clock::now();
            edit_ = preserveEdit(scene_, dragBefore_, after, options);
            lastResolveSeconds_ =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart).count();
            editFrame_ = frame_;
        }
        if (preserve_ && edit_ && editFrame_ == frame_)
            shownResult_ = &*edit_;
        else if (preserve_ && series_ && size_t(frame_) < series_->preserved.size())
            shownResult_ = &series_->preserved[size_t(frame_)];
        if (shownResult_)
            for (const BallResult& b : shownResult_->balls)
                adjusted.push_back(b.ball);
        snapshot_ = computeSnapshot(scene_, frame_, parameters_, shownResult_ ? &adjusted : nullptr);
    } catch (const std::exception& e) {
        reportError("Cannot compute the frame", QString::fromStdString(e.what()));
        return;
    }
    std::vector<double> weights;
    if (shownResult_)
        for (const BallResult& b : shownResult_->balls)
            weights.push_back(b.weight);
    view_.setSnapshot(scene_, snapshot_);
    applyLecture();
    balls_->setSnapshot(snapshot_, weights);
    components_->setSnapshot(snapshot_);
    plot_->setFrame(frame_);
    if (!dragging_) { // a table per matrix: rebuilt when the drag ends, not at every mouse move
        matrices_->setFrame(snapshot_, scene_.preserve.coefficients, shownResult_);
        if (criteria_)
            criteria_->setFrame(scene_, frame_, snapshot_.balls, parameters_, octree_->depthLimit());
    }
    octree_->setSnapshot(snapshot_);
    view_.setDepthLimit(octree_->depthLimit());
    if (selectedBall_ >= int(snapshot_.balls.size()))
        selectedBall_ = -1;
    view_.setSelectedBall(selectedBall_);
    if (selectedBall_ >= 0 && !dragging_)
        dragger_->place(snapshot_.balls[size_t(selectedBall_)].center);
    if (selectedCell_ >= int(snapshot_.octree.cells.size()))
        selectedCell_ = -1;
    redraw();
    lastFrameSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    updateStatus();
}

void MainWindow::redraw()
{
    // One render per event-loop turn, however many edits came in during it.
    if (renderPending_)
        return;
    renderPending_ = true;
    QTimer::singleShot(0, this, [this] {
        renderPending_ = false;
        view_.render();
    });
}

void MainWindow::updateStatus()
{
    const VolumeResult& v = snapshot_.volume;
    QString volume = QString("V = %1 (certified %2 to %3)").arg(human(v.volume), human(v.lower), human(v.upper));
    if (snapshot_.estimatedError >= 0 && v.volume > 0)
        volume += QString(" est. rel. error %1").arg(human(snapshot_.estimatedError / v.volume));
    else
        volume += QString(" depth %1").arg(v.depth);
    volumeLabel_->setText(volume);
    QString extra;
    if (snapshot_.hasSurface)
        extra = snapshot_.cgalVolume ? QString("mesh (CGAL) %1").arg(human(*snapshot_.cgalVolume))
                                     : QString("mesh not closed");
    if (shownResult_) {
        double worst = 0;
        for (const SetResult& set : shownResult_->sets)
            worst = std::max(worst, std::abs(set.relativeError()));
        extra += QString(extra.isEmpty() ? "" : "  ") +
                 QString("target %1, worst set error %2").arg(human(shownResult_->totalTarget), human(worst));
    }
    preserveLabel_->setText(extra);
    preserveLabel_->setVisible(!extra.isEmpty());
    setsLabel_->setText(QString("%1 set%2").arg(snapshot_.sets.size()).arg(snapshot_.sets.size() == 1 ? "" : "s"));
    timeLabel_->setText(QString("frame time %1 ms").arg(lastFrameSeconds_ * 1e3, 0, 'f', 1));
}

void MainWindow::updateTitle()
{
    const QString name = path_.isEmpty() ? QString("untitled") : QFileInfo(path_).fileName();
    setWindowTitle(name + "[*] - MetaVol");
    setWindowModified(!undo_->isClean());
}

bool MainWindow::maybeSave()
{
    if (undo_->isClean() || quietErrors_)
        return true;
    const auto answer =
        QMessageBox::warning(this, "MetaVol", "The scene has unsaved changes. Save them?",
                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString dir = path_.isEmpty() ? QString() : QFileInfo(path_).absolutePath();
    const QString path =
        QFileDialog::getOpenFileName(this, "Open scene", dir, "MetaVol scenes (*.json);;All files (*)");
    if (!path.isEmpty())
        openScene(path);
}

bool MainWindow::save()
{
    if (path_.isEmpty())
        return saveAs();
    return saveSceneAs(path_);
}

bool MainWindow::saveAs()
{
    const QString path = QFileDialog::getSaveFileName(this, "Save scene", path_.isEmpty() ? "scene.json" : path_,
                                                      "MetaVol scenes (*.json)");
    return !path.isEmpty() && saveSceneAs(path);
}

bool MainWindow::saveViewScreenshot(const QString& path)
{
    try {
        view_.render();
        writeRenderWindowPng(renderWindow_, path.toStdString());
    } catch (const std::exception& e) {
        reportError("Cannot save the screenshot", QString::fromStdString(e.what()));
        return false;
    }
    statusBar()->showMessage("Wrote " + path, 4000);
    return true;
}

bool MainWindow::saveWindowScreenshot(const QString& path) { return saveWidgetScreenshot(this, path); }

bool MainWindow::saveWidgetScreenshot(QWidget* widget, const QString& path)
{
    view_.render();
    QApplication::processEvents();
    const QImage image = widget->grab().toImage();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) {
        reportError("Cannot save the screenshot", path + ": PNG encoding failed");
        return false;
    }
    try {
        writeFileAtomically(path.toStdString(), bytes.toStdString());
    } catch (const std::exception& e) {
        reportError("Cannot save the screenshot", QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

void MainWindow::exportScreenshot()
{
    const QString path =
        QFileDialog::getSaveFileName(this, "View screenshot", "metavol-view.png", "PNG images (*.png)");
    if (!path.isEmpty())
        saveViewScreenshot(path);
}

void MainWindow::exportMesh()
{
    const QString path = QFileDialog::getSaveFileName(this, "Export the frame's mesh", "metavol-frame.vtp",
                                                      "Meshes (*.vtp *.ply *.obj *.stl)");
    if (!path.isEmpty())
        exportMeshTo(path);
}

void MainWindow::exportSeries()
{
    const QString dir = QFileDialog::getExistingDirectory(this, "Export the time series into a folder");
    if (!dir.isEmpty())
        exportSeriesTo(dir);
}

void MainWindow::exportCsv()
{
    const QString path = QFileDialog::getSaveFileName(this, "Export the volumes per frame and set", "metavol-sets.csv",
                                                      "CSV (*.csv)");
    if (path.isEmpty())
        return;
    QString balls = path;
    balls.replace(QRegularExpression("\\.csv$"), "");
    exportCsvTo(path, balls + "-balls.csv");
}

bool MainWindow::exportMeshTo(const QString& path)
{
#ifdef METAVOL_WITH_MESH
    try {
        const Field field(snapshot_.balls, kernelByName(scene_.kernel), scene_.threshold);
        IsosurfaceOptions options;
        options.grid.resolution = 128;
        options.normals = true;
        writeMesh(extractIsosurface(field, options).mesh, path.toStdString());
        statusBar()->showMessage("mesh of frame " + QString::number(frame_) + " written to " + path, 8000);
        return true;
    } catch (const std::exception& e) {
        reportError("Cannot export the mesh", QString::fromStdString(e.what()));
        return false;
    }
#else
    reportError("Cannot export the mesh", "this build has no mesh module (VTK and CGAL)");
    return false;
#endif
}

bool MainWindow::exportSeriesTo(const QString& directory)
{
#ifdef METAVOL_WITH_MESH
    if (!series_ || series_->preserved.empty()) {
        reportError("Cannot export the time series", "the animation is still being computed; try again when it is done");
        return false;
    }
    const auto& frames = series_->preserved;
    QProgressDialog progress("Writing the time series...", "Cancel", 0, int(frames.size()), this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    try {
        FrameSeriesExporter exporter(directory.toStdString(), scene_);
        for (size_t k = 0; k < frames.size(); ++k) {
            progress.setValue(int(k));
            QApplication::processEvents();
            if (progress.wasCanceled()) {
                statusBar()->showMessage("time series cancelled after " + QString::number(k) + " frame(s)", 8000);
                return false;
            }
            exporter.addPreservedFrame(frames[k], series_->leafEdge, 0.0);
        }
        progress.setValue(int(frames.size()));
        statusBar()->showMessage(QString::number(frames.size()) + " frames written; open " +
                                     QString::fromStdString(exporter.seriesPath()) + " in ParaView",
                                 10000);
        return true;
    } catch (const std::exception& e) {
        reportError("Cannot export the time series", QString::fromStdString(e.what()));
        return false;
    }
#else
    reportError("Cannot export the time series", "this build has no mesh module (VTK and CGAL)");
    return false;
#endif
}

bool MainWindow::exportCsvTo(const QString& setsPath, const QString& ballsPath)
{
    if (!series_ || series_->preserved.empty()) {
        reportError("Cannot export the CSV", "the animation is still being computed; try again when it is done");
        return false;
    }
    std::string sets = setsCsvHeader(), balls = ballsCsvHeader();
    for (const FrameResult& f : series_->preserved) {
        appendSetRows(sets, f);
        appendBallRows(balls, f);
    }
    try {
        writeFileAtomically(setsPath.toStdString(), sets);
        writeFileAtomically(ballsPath.toStdString(), balls);
        statusBar()->showMessage("volumes written to " + setsPath + ", parameters to " + ballsPath, 8000);
        return true;
    } catch (const std::exception& e) {
        reportError("Cannot export the CSV", QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::reportError(const QString& title, const QString& text)
{
    lastError_ = text;
    statusBar()->showMessage(title + ": " + text, 10000);
    if (!quietErrors_)
        QMessageBox::warning(this, title, text);
}

void MainWindow::onBallEdited(int ball, int column, double value)
{
    if (ball < 0 || size_t(ball) >= scene_.balls.size())
        return;
    const bool positive = column == BallsPanel::Radius || column == BallsPanel::Density;
    if (!std::isfinite(value) || (positive && value <= 0)) {
        statusBar()->showMessage(QString("ball %1: %2 must be a finite number%3")
                                     .arg(ball)
                                     .arg(column == BallsPanel::Radius    ? "R"
                                          : column == BallsPanel::Density ? "q"
                                                                          : "a coordinate")
                                     .arg(positive ? " > 0" : ""),
                                 8000);
        balls_->setSnapshot(snapshot_); // back to the value in force
        return;
    }
    Scene after = scene_;
    QString what;
    if (column == BallsPanel::Radius) {
        after.balls[size_t(ball)].radius = value;
        what = "R";
    } else if (column == BallsPanel::Density) {
        after.balls[size_t(ball)].density = value;
        what = "q";
    } else {
        Vec3 c = snapshot_.balls[size_t(ball)].center;
        c[column - BallsPanel::X] = value;
        moveBallAtFrame(after, size_t(ball), frame_, c);
        what = QString("xyz").at(column - BallsPanel::X);
    }
    editScene(after, QString("Ball %1: %2 = %3").arg(ball).arg(what, human(value)));
}

void MainWindow::handleClick(int x, int y, bool cellPick)
{
    const double ratio = vtkWidget_->devicePixelRatioF();
    const int px = int(std::lround(x * ratio));
    const int py = int(std::lround((vtkWidget_->height() - 1 - y) * ratio));
    const bool octreeShown = view_.layers()[Layer::Octree] || view_.layers()[Layer::OutsideCells];
    if (cellPick && octreeShown) {
        selectCell(view_.pickCell(px, py));
        return;
    }
    const int ball = view_.pickBall(px, py);
    if (ball >= 0 || !octreeShown)
        selectBall(ball);
    else
        selectCell(view_.pickCell(px, py));
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == vtkWidget_) {
        if (event->type() == QEvent::MouseButtonPress) {
            auto* e = static_cast<QMouseEvent*>(event);
            if (e->button() == Qt::LeftButton)
                pressPos_ = e->pos();
        } else if (event->type() == QEvent::MouseButtonRelease) {
            auto* e = static_cast<QMouseEvent*>(event);
            // A click, not the end of a rotation or a drag.
            if (e->button() == Qt::LeftButton && (e->pos() - pressPos_).manhattanLength() < 4 && !dragging_)
                handleClick(e->pos().x(), e->pos().y(), e->modifiers() & Qt::ControlModifier);
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::setPreserve(bool on)
{
    if (preserveAction_->isChecked() != on) {
        preserveAction_->setChecked(on);
        return;
    }
    preserve_ = on;
    refresh();
}

CriteriaView* MainWindow::showCriteria()
{
    if (!criteria_) {
        criteria_ = new CriteriaView(this);
        criteria_->setWindowFlag(Qt::Window);
        criteria_->setAttribute(Qt::WA_DeleteOnClose);
        connect(criteria_, &QObject::destroyed, this, [this] { criteria_ = nullptr; });
    }
    criteria_->show();
    criteria_->raise();
    try {
        criteria_->setFrame(scene_, frame_, snapshot_.balls, parameters_, octree_->depthLimit());
    } catch (const std::exception& e) {
        reportError("Cannot compare the criteria", QString::fromStdString(e.what()));
    }
    return criteria_;
}

void MainWindow::startSeries()
{
    if (scene_.balls.empty())
        return;
    progress_->setRange(0, std::max(1, scene_.animation.frames));
    progress_->setValue(0);
    progress_->show();
    cancelButton_->show();
    worker_->start(scene_, preserveOptionsFor(scene_, parameters_));
}

void MainWindow::beginDrag()
{
    dragging_ = true;
    dragBefore_ = snapshot_.balls;
}

void MainWindow::endDrag()
{
    dragging_ = false;
    ++dragSerial_;
    dragBefore_.clear();
    seriesTimer_->start();
}

double MainWindow::measureDragRate(int ball, int steps)
{
    if (ball < 0 || size_t(ball) >= snapshot_.balls.size() || steps <= 0)
        return 0;
    selectBall(ball);
    const Vec3 start = snapshot_.balls[size_t(ball)].center;
    const double r = 0.5 * snapshot_.balls[size_t(ball)].radius;
    QApplication::processEvents();
    QElapsedTimer timer;
    timer.start();
    beginDrag();
    for (int k = 1; k <= steps; ++k) {
        const double a = 2 * M_PI * k / steps;
        moveBall(ball, start + Vec3(r * std::sin(a), 0, r * (1 - std::cos(a))));
        QApplication::processEvents();
    }
    const double seconds = timer.nsecsElapsed() * 1e-9;
    endDrag();
    return seconds > 0 ? steps / seconds : 0;
}


void MainWindow::closeEvent(QCloseEvent* event)
{
    if (maybeSave()) {
        if (!batch_)
            writeSettings();
        event->accept();
    } else {
        event->ignore();
    }
}

} // namespace mv::ui
