#pragma once
#include "preserve/animation.h"
#include "scene/scene.h"
#include "ui/frame/frame_job.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/frame/volume_worker.h"
#include "ui/view/layer.h"
#include "ui/view/scene_view.h"
#include "ui/window/drag_session.h"
#include "ui/window/error_report.h"
#include "ui/window/panel_docks.h"

#include <QMainWindow>
#include <QPointer>

#include <memory>
#include <optional>

class QTimer;
class QUndoStack;

namespace mv::ui {

class CriteriaView;
class ExportController;
class FrameStatus;
class LectureMode;
class RecentFiles;
class SeriesProgress;
class SeriesWorker;
class Timeline;
class WindowMenus;
class ViewWidget;
struct FrameSeries;

// The MetaVol window: the 3D view with the timeline under it, the panels in docks around it, and the scene
// file with its undoable edits. The parts with a job of their own (exports, recent files, lecture mode, the
// drag, the status bar) are classes of their own; this one holds the scene and the frame they show.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a scene file; a bad file is reported and leaves the current scene untouched (returns false).
    bool openScene(const QString& path);
    // File > New and File > Close: an untitled scene without balls, after asking to save the changes.
    void newScene();
    // Saves atomically; false (and reported) when it cannot.
    bool saveSceneAs(const QString& path);
    // Replaces the scene as an undoable edit; mergeKey >= 0 merges consecutive edits with that key.
    void editScene(const Scene& after, const QString& text, int mergeKey = -1);
    // Moves a ball's centre at the current frame, as a drag step does (merges into one undo step per drag).
    void moveBall(int ball, const Vec3& centre);
    void setFrame(int frame);
    void setLayer(Layer layer, bool on);
    void selectBall(int ball);
    void selectCell(int cell);
    // A drag as the handle does it: beginDrag, moveBall for each mouse move, endDrag (one undo step; the
    // series is then computed again for the edited scene).
    void beginDrag() { drag_.begin(snapshot_.balls); }
    void endDrag();

    // Preservation on: frames come from the preserved series and drags are re-solved (Sect. 2).
    void setPreserve(bool on);
    // Opens (or brings up) the window with the three criteria side by side.
    CriteriaView* showCriteria();
    // Lecture mode: 0 off, 1..LectureMode::kSteps the paper's steps; returns the step's caption.
    QString setLectureStep(int step);
    int lectureStep() const;

    // Errors go to a message box unless quiet (tests, batch runs); the last one is kept either way.
    void setQuietErrors(bool quiet) { errors_.setQuiet(quiet); }
    // The folder of the bundled scenes: Save As and the exports never suggest writing there.
    void setBundledFolder(const QString& folder) { bundledFolder_ = folder; }
    // Where Save As and the exports suggest their files (scene_file_dialogs.h's workFolder).
    QString workFolder() const;
    const QString& lastError() const { return errors_.last(); }
    // A batch run (a screenshot, a drag measurement) reads the user's settings but never writes them: no
    // window state, no recent files.
    void setBatch(bool batch);

    const Scene& scene() const { return scene_; }
    const QString& scenePath() const { return path_; }
    int frame() const { return frame_; }
    const FrameSnapshot& snapshot() const { return snapshot_; }
    // The certified volume of the frame shown, as far as it has come (done once the last pass is in).
    const CertifiedVolume& certifiedVolume() const { return volume_; }
    VolumeWorker* volumeWorker() const { return volumeWorker_; }
    // The series or the certified volume is being computed, or the series is due to start.
    bool backgroundWorkRunning() const;
    // The preserved series of the current scene, or null while it is computed.
    const FrameSeries* series() const { return series_.get(); }
    SeriesWorker* seriesWorker() const { return worker_; }
    // The frame result shown: the series' frame, the last drag's re-solve, or null (keyframed balls).
    const FrameResult* shownResult() const { return shownResult_; }
    double lastResolveSeconds() const { return drag_.lastResolveSeconds(); }
    SceneView& view() { return view_; }
    const ViewParameters& viewParameters() const { return parameters_; }
    QUndoStack* undoStack() const { return undo_; }
    ExportController& exports() const { return *exports_; }

    // The File and View menus' work, with their dialogs.
    void open();
    bool save() { return path_.isEmpty() ? saveAs() : saveSceneAs(path_); }
    bool saveAs();
    void toggleFullScreen() { isFullScreen() ? showNormal() : showFullScreen(); }
    // Renders the view on the next event-loop turn (once, however many changes came in).
    void redraw();

protected:
    void closeEvent(QCloseEvent* event) override;
    // A scene file dropped on the window opens, after asking to save the changes.
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // Makes scene the window's, from path (empty: untitled): frame 0, no selection, history or section.
    void adoptScene(Scene scene, const QString& path);
    void connectView();
    void connectPanels();
    void connectSeries();

    void applyScene(const Scene& scene); // the undo stack's entry point: no new command
    void refresh();                      // recompute the frame, then every view follows
    void computeFrame();
    void showFrame();
    void updateTitle();
    bool maybeSave();
    void onBallEdited(int ball, int column, double value);
    void startSeries();
    // The frame's V, certified off this thread; the same balls and settings as the last start keep its result.
    void certifyVolume();
    void stopVolume();       // no measurement wanted now; the series waiting for one starts
    bool previewing() const; // a drag or playback: the cheaper picture (previewParameters)
    void updateCriteria();   // the criteria window, while open, follows the frame and the section

    Scene scene_;
    QString path_;
    QString bundledFolder_;
    int frame_ = 0;
    ViewParameters parameters_;
    FrameSnapshot snapshot_;
    SceneView view_;
    int selectedBall_ = -1;
    int selectedCell_ = -1;
    bool batch_ = false;
    bool preserve_ = true;
    double lastFrameSeconds_ = 0;

    ErrorReport errors_{*this};
    FrameJob frameJob_{this};
    bool refreshWaiting_ = false; // a refresh came while frameJob_ ran: it runs when the job is done
    DragSession drag_;
    ViewWidget* viewWidget_ = nullptr;
    Timeline* timeline_ = nullptr;
    QUndoStack* undo_ = nullptr;
    WindowMenus* menus_ = nullptr;
    RecentFiles* recent_ = nullptr;
    PanelDocks panels_;
    std::unique_ptr<FrameStatus> status_;
    SeriesProgress* progress_ = nullptr;
    ExportController* exports_ = nullptr;
    LectureMode* lecture_ = nullptr;
    QPointer<CriteriaView> criteria_; // a window of its own, while open

    VolumeWorker* volumeWorker_ = nullptr;
    CertifiedVolume volume_;
    struct VolumeInputs {
        std::vector<Ball> balls;
        std::string kernel;
        double threshold = 0;
        Criterion criterion = Criterion::Tight;
        double relError = 0;
        bool operator==(const VolumeInputs&) const;
    };
    std::optional<VolumeInputs> volumeInputs_; // of the measurement wanted, until its last report or its stop
    // The last measurement that finished: a frame shown again (a step back and forth) is not measured again.
    std::optional<std::pair<VolumeInputs, CertifiedVolume>> lastCertified_;
    bool seriesAfterVolume_ = false; // the series waits for the certified volume: both use every core

    SeriesWorker* worker_ = nullptr;
    QTimer* seriesTimer_ = nullptr;
    std::shared_ptr<const FrameSeries> series_;
    double leafEdge_ = 0; // the series' lattice, kept for drags while the next series is computed
    const FrameResult* shownResult_ = nullptr;
};

} // namespace mv::ui
