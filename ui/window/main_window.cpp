#include "ui/window/main_window.h"

#include "field/field.h"
#include "field/kernel.h"
#include "scene/scene_edit.h"
#include "scene/scene_io.h"
#include "ui/frame/number_format.h"
#include "ui/frame/series_worker.h"
#include "ui/frame/view_parameters.h"
#include "ui/panels/balls_panel.h"
#include "ui/panels/criteria_view.h"
#include "ui/panels/matrices_panel.h"
#include "ui/panels/octree_panel.h"
#include "ui/panels/parameters_panel.h"
#include "ui/panels/sets_panel.h"
#include "ui/panels/timeline.h"
#include "ui/panels/view_widget.h"
#include "ui/panels/volume_plot.h"
#include "ui/view/layer.h"
#include "ui/window/export_controller.h"
#include "ui/window/frame_status.h"
#include "ui/window/lecture_mode.h"
#include "ui/window/recent_files.h"
#include "ui/window/scene_edit_command.h"
#include "ui/window/scene_file_dialogs.h"
#include "ui/window/screen_fit.h"
#include "ui/window/series_progress.h"
#include "ui/window/window_menus.h"
#include "ui/window/window_state.h"
#include "wall_clock.h"

#include <QAction>
#include <QCloseEvent>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <chrono>
#include <utility>

namespace mv::ui {

namespace {

constexpr int kMergeThreshold = 1;

// Whether two scenes differ in their window settings alone (the file's text without them is the same).
bool onlyWindowDiffers(const Scene& a, Scene b)
{
    b.window = a.window;
    // Positions held in memory are written as the file named here: the same name for both.
    const std::string positions = "positions.npy";
    return sceneToJson(a, positions) == sceneToJson(b, positions);
}
// An edit burst (typing, a spin box) starts one series run, not one per step.
constexpr int kSeriesDelayMs = 250;

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    viewWidget_ = new ViewWidget(view_, this);
    timeline_ = viewWidget_->timeline();
    setCentralWidget(viewWidget_);
    setAcceptDrops(true);
    connectView();

    worker_ = new SeriesWorker(this);
    volumeWorker_ = new VolumeWorker(this);
    undo_ = new QUndoStack(this);
    connect(undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
    exports_ = new ExportController(*this, *viewWidget_, errors_);
    lecture_ = new LectureMode(*this);

    view_.setLayers(firstLayers());
    parameters_.surface = view_.layers()[Layer::Surface];
    menus_ = new WindowMenus(*this, *lecture_, *exports_);
    recent_ = new RecentFiles(menus_->recentMenu(), this);
    connect(recent_, &RecentFiles::openRequested, this, [this](const QString& path) {
        if (maybeSave())
            openScene(path);
    });
    panels_ = createPanelDocks(*this);
    panels_.parameters->setViewParameters(parameters_);
    menus_->addPanelToggles(panels_.docks);
    connectPanels();
    status_ = std::make_unique<FrameStatus>(statusBar());
    progress_ = new SeriesProgress(worker_, statusBar());
    connectSeries();

    if (!restoreWindowState(*this))
        sizePanelDocks(*this);
    refresh();
    view_.resetCamera();
    updateTitle();
}

MainWindow::~MainWindow()
{
    volumeWorker_->cancel();
    volumeWorker_->wait();
    worker_->cancel();
    worker_->wait();
}

void MainWindow::connectView()
{
    connect(timeline_, &Timeline::frameRequested, this, &MainWindow::setFrame);
    connect(timeline_, &Timeline::playingChanged, this, [this](bool playing) {
        if (!playing)
            refresh(); // the full frame after playback's preview
    });
    connect(viewWidget_, &ViewWidget::ballPicked, this, &MainWindow::selectBall);
    connect(viewWidget_, &ViewWidget::cellPicked, this, &MainWindow::selectCell);
    connect(viewWidget_, &ViewWidget::handleMoved, this, [this](const Vec3& p) {
        if (selectedBall_ < 0)
            return;
        if (!drag_.active())
            beginDrag();
        moveBall(selectedBall_, p);
    });
    connect(viewWidget_, &ViewWidget::handleReleased, this, [this] {
        if (drag_.active())
            endDrag();
    });
}

void MainWindow::connectPanels()
{
    connect(panels_.balls, &BallsPanel::ballEdited, this, &MainWindow::onBallEdited);
    connect(panels_.balls, &BallsPanel::ballSelected, this, &MainWindow::selectBall);
    connect(panels_.sets, &SetsPanel::ballSelected, this, &MainWindow::selectBall);
    connect(panels_.octree, &OctreePanel::sectionChanged, this, [this](const SectionPlane& section) {
        view_.setSection(section);
        updateCriteria();
        redraw();
    });
    connect(panels_.octree, &OctreePanel::depthLimitChanged, this, [this](int level) {
        view_.setDepthLimit(level);
        redraw();
    });
    ParametersPanel* parameters = panels_.parameters;
    const auto edited = [this](auto change) {
        Scene after = scene_;
        change(after);
        return after;
    };
    connect(parameters, &ParametersPanel::kernelEdited, this, [this, edited](const QString& k) {
        editScene(edited([&](Scene& s) { s.kernel = k.toStdString(); }), "Kernel " + k);
    });
    connect(parameters, &ParametersPanel::thresholdEdited, this, [this, edited](double t) {
        editScene(edited([&](Scene& s) { s.threshold = t; }), "T0 " + humanText(t), kMergeThreshold);
    });
    connect(parameters, &ParametersPanel::preserveEdited, this, [this, edited](const PreserveSettings& p) {
        editScene(edited([&](Scene& s) { s.preserve = p; }), QString("Preservation: ") + toString(p.mode));
    });
    connect(parameters, &ParametersPanel::viewParametersChanged, this, [this](const ViewParameters& p) {
        const bool series = p.weights != parameters_.weights || p.control != parameters_.control;
        parameters_ = p;
        const WindowSettings settings = windowSettingsOf(p);
        if (scene_.window.value_or(WindowSettings{}) != settings) { // kept in the scene file: an undoable edit
            Scene after = scene_;
            after.window = settings;
            editScene(after, "Subdivision settings");
        } else {
            refresh();
        }
        if (series) // the weights and the control change every preserved frame
            startSeries();
    });
}

void MainWindow::connectSeries()
{
    seriesTimer_ = new QTimer(this);
    seriesTimer_->setSingleShot(true);
    seriesTimer_->setInterval(kSeriesDelayMs);
    connect(seriesTimer_, &QTimer::timeout, this, &MainWindow::startSeries);
    connect(worker_, &SeriesWorker::finished, this, [this](std::shared_ptr<const FrameSeries> series) {
        series_ = std::move(series);
        leafEdge_ = series_->leafEdge;
        drag_.forget();
        panels_.plot->setSeries(series_);
        refresh();
    });
    connect(worker_, &SeriesWorker::failed, this,
            [this](const QString& message) { statusBar()->showMessage("Preservation failed: " + message); });
    connect(worker_, &SeriesWorker::progress, panels_.plot, &VolumePlot::computing);
    connect(volumeWorker_, &VolumeWorker::refined, this, [this](const CertifiedVolume& v) {
        volume_ = v;
        status_->showVolume(v);
        if (v.done && volumeInputs_) {
            lastCertified_.emplace(*volumeInputs_, v);
            volumeInputs_.reset();
        }
        if (v.done && std::exchange(seriesAfterVolume_, false))
            startSeries();
    });
    connect(volumeWorker_, &VolumeWorker::failed, this, [this](const QString& message) {
        volumeInputs_.reset();
        status_->volumeFailed(message);
        if (std::exchange(seriesAfterVolume_, false))
            startSeries();
    });
}

void MainWindow::setBatch(bool batch)
{
    batch_ = batch;
    recent_->setReadOnly(batch);
}

void MainWindow::editScene(const Scene& after, const QString& text, int mergeKey)
{
    undo_->push(new SceneEditCommand(
        text, scene_, after, [this](const Scene& s) { applyScene(s); }, mergeKey));
}

void MainWindow::moveBall(int ball, const Vec3& centre)
{
    if (ball < 0 || size_t(ball) >= scene_.balls.size())
        return;
    Scene after = scene_;
    moveBallAtFrame(after, size_t(ball), frame_, centre);
    editScene(after, QString("Move ball %1").arg(ball), drag_.undoKey());
}

void MainWindow::applyScene(const Scene& scene)
{
    if (scene.window != scene_.window && onlyWindowDiffers(scene_, scene)) {
        // How the window shows the scene: the frames stay as they are.
        scene_ = scene;
        parameters_ = withWindowSettings(parameters_, scene_.window);
        panels_.parameters->setViewParameters(parameters_);
        refresh();
        updateTitle();
        return;
    }
    scene_ = scene;
    series_.reset(); // computed for the scene before the edit
    worker_->cancel();
    panels_.plot->computing(0, scene_.animation.frames);
    if (!drag_.active()) {
        drag_.forget();
        seriesTimer_->start();
    }
    panels_.parameters->setScene(scene_);
    refresh();
    updateTitle();
}

void MainWindow::setFrame(int frame)
{
    frame = std::clamp(frame, 0, std::max(0, scene_.animation.frames - 1));
    timeline_->showFrame(frame);
    if (frame == frame_)
        return;
    frame_ = frame;
    refresh();
}

void MainWindow::setLayer(Layer layer, bool on)
{
    QAction* a = menus_->layer(layer);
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
    }
    redraw();
}

void MainWindow::selectBall(int ball)
{
    if (ball >= int(snapshot_.balls.size()))
        ball = -1;
    selectedBall_ = ball;
    view_.setSelectedBall(ball);
    panels_.balls->selectBall(ball);
    if (ball >= 0)
        viewWidget_->attachHandle(snapshot_.balls[size_t(ball)].center, 0.2 * snapshot_.balls[size_t(ball)].radius);
    else
        viewWidget_->detachHandle();
    redraw();
}

void MainWindow::selectCell(int cell)
{
    if (cell >= int(snapshot_.octree.cells.size()))
        cell = -1;
    selectedCell_ = cell;
    view_.setSelectedCell(cell);
    if (cell < 0) {
        panels_.octree->clearCell();
    } else {
        try {
            const Field field(snapshot_.balls, kernelByName(scene_.kernel), scene_.threshold);
            panels_.octree->showCell(
                snapshot_, cell,
                inspectCell(field, snapshot_.octree.cells[size_t(cell)].box, parameters_.subdivision.criterion));
        } catch (const std::exception& e) {
            errors_.report("Cannot inspect the cell", QString::fromStdString(e.what()));
        }
    }
    redraw();
}

void MainWindow::refresh()
{
    if (frameJob_.running()) {
        refreshWaiting_ = true;
        return;
    }
    const auto start = Clock::now();
    try {
        computeFrame();
    } catch (const std::exception& e) {
        errors_.report("Cannot compute the frame", QString::fromStdString(e.what()));
        return;
    }
    if (std::exchange(refreshWaiting_, false))
        QTimer::singleShot(0, this, &MainWindow::refresh);
    showFrame();
    lastFrameSeconds_ = secondsSince(start);
    status_->show(snapshot_, shownResult_, lastFrameSeconds_, previewing());
    if (previewing())
        stopVolume(); // the preview's figure stands until the drag or playback stops
    else
        certifyVolume();
}

void MainWindow::computeFrame()
{
    shownResult_ = nullptr;
    if (preserve_ && drag_.active())
        drag_.resolve(scene_, frame_, preserveOptionsFor(scene_, parameters_), leafEdge_);
    if (preserve_)
        shownResult_ = drag_.resultAt(frame_);
    if (preserve_ && !shownResult_ && series_ && size_t(frame_) < series_->preserved.size())
        shownResult_ = &series_->preserved[size_t(frame_)];
    const std::vector<Ball> adjusted = shownResult_ ? adjustedBalls(*shownResult_) : std::vector<Ball>{};
    const bool preview = previewing();
    snapshot_ = frameJob_.run(scene_, frame_,
                              preview ? previewParameters(parameters_, view_.layers().octree(), shownResult_)
                                      : fullFrameParameters(parameters_),
                              shownResult_ ? &adjusted : nullptr, preview);
}

void MainWindow::showFrame()
{
    const std::vector<double> weights = ballWeights(shownResult_);
    view_.setSnapshot(scene_, snapshot_);
    lecture_->decorate(view_, scene_, snapshot_, shownResult_);
    panels_.balls->setSnapshot(snapshot_, weights);
    panels_.sets->setSnapshot(snapshot_);
    panels_.plot->setFrame(frame_, snapshot_.setOf);
    if (!previewing()) { // a table per matrix: rebuilt when the drag or playback stops, not at every step
        panels_.matrices->setFrame(snapshot_, scene_.preserve.coefficients, shownResult_);
        updateCriteria();
        panels_.octree->setSnapshot(snapshot_); // the preview may not record the cells
    }
    view_.setDepthLimit(panels_.octree->depthLimit());
    if (selectedBall_ >= int(snapshot_.balls.size()))
        selectedBall_ = -1;
    view_.setSelectedBall(selectedBall_);
    if (selectedBall_ >= 0 && !drag_.active())
        viewWidget_->placeHandle(snapshot_.balls[size_t(selectedBall_)].center);
    if (selectedCell_ >= int(snapshot_.octree.cells.size()))
        selectedCell_ = -1;
    redraw();
}

void MainWindow::redraw()
{
    viewWidget_->redraw();
}

void MainWindow::onBallEdited(int ball, int column, double value)
{
    static_assert(BallsPanel::Density - BallsPanel::X == int(BallValue::Density),
                  "the table's columns in BallValue order");
    const auto which = BallValue(column - BallsPanel::X);
    Scene after = scene_;
    try {
        setBallValue(after, size_t(ball), frame_, which, value);
    } catch (const std::exception& e) {
        statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
        panels_.balls->setSnapshot(snapshot_); // back to the value in force
        return;
    }
    editScene(after, QString("Ball %1: %2 = %3").arg(ball).arg(ballValueName(which), humanText(value)));
}

void MainWindow::setPreserve(bool on)
{
    if (menus_->preserve()->isChecked() != on) {
        menus_->preserve()->setChecked(on);
        return;
    }
    preserve_ = on;
    refresh();
}

CriteriaView* MainWindow::showCriteria()
{
    raiseCriteriaWindow(this, criteria_);
    fitToScreen(*criteria_, true); // its width of three views is shrunk to a laptop's screen
    updateCriteria();
    return criteria_;
}

void MainWindow::updateCriteria()
{
    if (!criteria_)
        return;
    try {
        criteria_->setFrame(scene_, frame_, snapshot_.balls, parameters_, panels_.octree->depthLimit(),
                            view_.section());
    } catch (const std::exception& e) {
        errors_.report("Cannot compare the criteria", QString::fromStdString(e.what()));
    }
}

QString MainWindow::setLectureStep(int step)
{
    QString caption = lecture_->setStep(step);
    refresh();
    return caption;
}

int MainWindow::lectureStep() const
{
    return lecture_->step();
}

void MainWindow::startSeries()
{
    if (scene_.balls.empty())
        return;
    if (volumeInputs_) {
        seriesAfterVolume_ = true;
        return;
    }
    progress_->started(scene_.animation.frames);
    panels_.plot->computing(0, scene_.animation.frames);
    worker_->start(scene_, preserveOptionsFor(scene_, parameters_));
}

bool MainWindow::previewing() const
{
    return drag_.active() || timeline_->playing();
}

void MainWindow::endDrag()
{
    if (preserve_)
        drag_.settle(scene_, frame_, preserveOptionsFor(scene_, parameters_), leafEdge_);
    drag_.end();
    refresh(); // the full frame after the drag's preview
    seriesTimer_->start();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (!batch_)
        saveWindowState(*this);
    event->accept();
}

} // namespace mv::ui
