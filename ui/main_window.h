#pragma once
#include "scene/scene.h"
#include "ui/frame_snapshot.h"
#include "ui/scene_view.h"
#include "ui/view_parameters.h"
#include "preserve/animation.h"

#include <QMainWindow>

#include <array>
#include <memory>
#include <optional>

class QAction;
class QLabel;
class QProgressBar;
class QToolButton;
class QMenu;
class QSlider;
class QSpinBox;
class QTimer;
class QUndoStack;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;

namespace mv::ui {

class BallDragger;
class SeriesWorker;
class VolumePlot;
struct FrameSeries;
class BallsPanel;
class ComponentsPanel;
class MatricesPanel;
class CriteriaView;
class OctreePanel;
class ParametersPanel;

// The MetaVol window: the 3D view with its layers, the panels, the timeline and the scene file.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a scene file; a bad file is reported and leaves the current scene untouched (returns false).
    bool openScene(const QString& path);
    // Saves atomically; false (and reported) when it cannot.
    bool saveSceneAs(const QString& path);
    // Replaces the scene as an undoable edit; mergeKey >= 0 merges consecutive edits with that key.
    void editScene(const Scene& after, const QString& text, int mergeKey = -1);
    // Moves a ball's centre at the current frame, as a drag step does (merges into one undo step per ball).
    void moveBall(int ball, const Vec3& centre);
    void setFrame(int frame);
    void setLayer(Layer layer, bool on);
    void selectBall(int ball);
    void selectCell(int cell);

    // Preservation on: frames come from the preserved series and drags are re-solved (Sect. 2).
    void setPreserve(bool on);
    bool preserve() const { return preserve_; }
    // The preserved series of the current scene, or null while it is computed.
    const FrameSeries* series() const { return series_.get(); }
    SeriesWorker* seriesWorker() const { return worker_; }
    VolumePlot* volumePlot() const { return plot_; }
    MatricesPanel* matricesPanel() const { return matrices_; }
    // Opens (or brings up) the window with the three criteria side by side.
    CriteriaView* showCriteria();
    // The frame result shown: the series' frame, the last drag's re-solve, or null (keyframed balls).
    const FrameResult* shownResult() const { return shownResult_; }
    // Wall time of the last drag step's re-solve (preserveEdit).
    double lastResolveSeconds() const { return lastResolveSeconds_; }
    // A drag as the handle does it: beginDrag, moveBall for each mouse move, endDrag (one undo step; the
    // series is then computed again for the edited scene).
    void beginDrag();
    void endDrag();

    // Lecture mode (Sect. 2, one frame): step 0 off, 1..kLectureSteps the paper's steps; returns the caption.
    static constexpr int kLectureSteps = 6;
    QString setLectureStep(int step);
    int lectureStep() const { return lectureStep_; }

    // Errors go to a message box unless quiet (tests); the last one is kept either way.
    void setQuietErrors(bool quiet) { quietErrors_ = quiet; }
    // A batch run (a screenshot, a drag measurement) reads the user's settings but never writes them: no
    // window state, no recent files.
    void setBatch(bool batch) { batch_ = batch; }
    // Keeps the window within the screen's available geometry; on a first start it fills it.
    void fitToScreen(bool restored);
    const QString& lastError() const { return lastError_; }

    const Scene& scene() const { return scene_; }
    const FrameSnapshot& snapshot() const { return snapshot_; }
    // The Export menu's work without its dialogs; each reports an error in a message box and returns false.
    bool exportMeshTo(const QString& path);          // the shown frame's isosurface (.vtp, .ply, .obj, .stl)
    bool exportSeriesTo(const QString& directory);   // every preserved frame: .vtp each, metavol.pvd, volumes.csv
    bool exportCsvTo(const QString& setsPath, const QString& ballsPath); // animate's --csv and --params tables
    const QString& scenePath() const { return path_; }
    int frame() const { return frame_; }
    SceneView& view() { return view_; }
    QAction* layerAction(Layer layer) const { return layerActions_[size_t(layer)]; }
    QUndoStack* undoStack() const { return undo_; }
    QVTKOpenGLNativeWidget* vtkWidget() const { return vtkWidget_; }
    BallsPanel* ballsPanel() const { return balls_; }
    OctreePanel* octreePanel() const { return octree_; }
    ParametersPanel* parametersPanel() const { return paramsPanel_; }

    // Moves `ball` around a small circle `steps` times through the same path as a mouse drag (edit,
    // recompute, redraw) and returns the updates per second.
    double measureDragRate(int ball, int steps);
    // Writes the view (only the 3D picture) or the whole window as PNG.
    bool saveViewScreenshot(const QString& path);
    bool saveWindowScreenshot(const QString& path);
    bool saveWidgetScreenshot(QWidget* widget, const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void createActions();
    void createDocks();
    void createTimeline();
    void readSettings();
    void writeSettings();
    void updateRecentMenu();
    void addRecent(const QString& path);

    void applyScene(const Scene& scene); // the undo stack's entry point: no new command
    void refresh();                      // recompute the snapshot, then every view follows
    void redraw();
    void updateStatus();
    void updateTitle();
    bool maybeSave();
    void open();
    bool save();
    bool saveAs();
    void exportScreenshot();
    void exportMesh();
    void exportSeries();
    void exportCsv();
    void reportError(const QString& title, const QString& text);
    void onBallEdited(int ball, int column, double value);
    void handleClick(int x, int y, bool cellPick);

    Scene scene_;
    QString path_;
    int frame_ = 0;
    ViewParameters parameters_;
    FrameSnapshot snapshot_;
    SceneView view_;
    int selectedBall_ = -1;
    int selectedCell_ = -1;
    bool quietErrors_ = false;
    bool batch_ = false;
    QString lastError_;
    bool dragging_ = false;
    bool renderPending_ = false;
    int dragSerial_ = 0; // one undo step per drag
    QPoint pressPos_;

    QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
    vtkGenericOpenGLRenderWindow* renderWindow_ = nullptr;
    std::unique_ptr<BallDragger> dragger_;
    QUndoStack* undo_ = nullptr;
    std::array<QAction*, kLayerCount> layerActions_{};
    QAction* wireframeAction_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    BallsPanel* balls_ = nullptr;
    ComponentsPanel* components_ = nullptr;
    OctreePanel* octree_ = nullptr;
    ParametersPanel* paramsPanel_ = nullptr;
    QSlider* frameSlider_ = nullptr;
    QSpinBox* frameBox_ = nullptr;
    QAction* playAction_ = nullptr;
    QTimer* playTimer_ = nullptr;
    QLabel* volumeLabel_ = nullptr;
    QLabel* setsLabel_ = nullptr;
    QLabel* preserveLabel_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    double lastFrameSeconds_ = 0;

    bool preserve_ = true;
    SeriesWorker* worker_ = nullptr;
    std::shared_ptr<const FrameSeries> series_;
    std::optional<FrameResult> edit_;   // the last drag's preserved step, shown until the series catches up
    std::vector<Ball> dragBefore_;      // the shown balls when the drag began
    const FrameResult* shownResult_ = nullptr;
    QAction* preserveAction_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QToolButton* cancelButton_ = nullptr;
    QTimer* seriesTimer_ = nullptr;
    VolumePlot* plot_ = nullptr;
    MatricesPanel* matrices_ = nullptr;
    CriteriaView* criteria_ = nullptr; // a window of its own, while open
    double leafEdge_ = 0;
    int lectureStep_ = 0;
    LayerSet layersBeforeLecture_;
    void applyLecture();
    double lastResolveSeconds_ = 0;
    int editFrame_ = -1;
    void startSeries();
};

} // namespace mv::ui
